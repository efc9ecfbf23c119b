#pragma once
// `seatsim report DIR` and the end of `seatsim run`: DIR/channels.csv, DIR/summary.json and
// DIR/model.json in, DIR/report.html out.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "report/report_html.hpp"

namespace seatsim {

struct ReportResult {
  std::filesystem::path path;      // DIR/report.html
  std::size_t bytes = 0;           // its size
  std::vector<std::string> notes;  // inputs the page shows in part (e.g. a channel with no unit suffix)
};

// Reads DIR/channels.csv, DIR/summary.json and DIR/model.json and checks them against the
// output contract (run_files.hpp); throws ReportError naming the file and the fault.
ReportInputs read_report_inputs(const std::filesystem::path& dir);

// Reads and checks the three files, assembles the page and writes DIR/report.html atomically
// (a temporary file in DIR, then rename over the old one: a reader sees the old page or the
// new, never half of one, and a failed run leaves the old page). Throws ReportError (what():
// file, line/key, what was found and what was expected) on a missing or invalid input or a
// failed write; nothing is written then.
ReportResult write_report(const std::filesystem::path& dir);

// The same page from inputs already in memory (the end of `seatsim run`: the run's table and the
// text of the summary.json and model.json it wrote into dir), checked as read_report_inputs
// checks the files, without reading them back.
ReportInputs report_inputs_from_run(const std::filesystem::path& dir, const ChannelTable& channels,
                                    std::string_view summary_json, std::string_view model_json);
ReportResult write_report(const std::filesystem::path& dir, const ReportInputs& in, FileSync sync = FileSync::durable);

// The end of `seatsim run`: the page write_report(dir, report_inputs_from_run(dir, channels,
// summary_json, model_json), sync) writes, byte for byte, with the same checks and messages, from
// the run's objects and the text written from them (summary_json == summary.dump(2) + "\n", and
// model_json likewise): the JSON is read back only when it holds a float that is not finite
// (written as null), the channels are packed from the table without a column copy, and the page
// is streamed into the file, never held whole.
ReportResult write_run_report(const std::filesystem::path& dir, const ChannelTable& channels,
                              const nlohmann::ordered_json& summary, std::string_view summary_json,
                              const nlohmann::ordered_json& model, std::string_view model_json,
                              FileSync sync = FileSync::durable);

}  // namespace seatsim
