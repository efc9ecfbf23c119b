#include "report/write_report.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "report/channels_csv.hpp"
#include "report/report_error.hpp"
#include "report/report_html.hpp"
#include "report/run_files.hpp"

namespace seatsim {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  // Unique per process and call, in the target's folder so that rename stays on one file system.
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp =
      path.parent_path() / fmt::format(".{}.tmp-{}-{}", path.filename().string(), ::getpid(), counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ReportError(fmt::format("{}: cannot be created", tmp.string()));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::error_code ignore;
      std::filesystem::remove(tmp, ignore);
      throw ReportError(fmt::format("{}: write failed (disk full?)", tmp.string()));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignore;
    std::filesystem::remove(tmp, ignore);
    throw ReportError(fmt::format("{}: cannot replace it: {}", path.string(), ec.message()));
  }
}

ReportResult write_report(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw ReportError(fmt::format("{}: not a directory, expected a run folder with channels.csv, summary.json "
                                  "and model.json",
                                  dir.string()));
  }
  ReportInputs in;
  in.channels = read_channels_csv(dir / "channels.csv");
  const auto summary_path = dir / "summary.json";
  in.summary = read_json_file(summary_path);
  check_summary(in.summary, summary_path.string());
  const auto model_path = dir / "model.json";
  in.model = read_json_file(model_path);
  check_model(in.model, model_path.string());

  ReportResult result;
  for (const auto& name : in.channels.names) {
    if (channel_unit_suffix(name).empty()) {
      result.notes.push_back(fmt::format("channels.csv: '{}' ends in no known unit; plotted without one", name));
    }
  }
  for (const auto& seg : in.model.at("segments")) {
    const std::string name = seg.at("name").get<std::string>();
    bool has_pose = false;
    for (const auto& c : in.channels.names) has_pose = has_pose || c == name + "_x_m";
    if (!has_pose) result.notes.push_back(fmt::format("segment '{}' has no pose channels; not shown in 3D", name));
  }
  const std::string html = assemble_report_html(in);
  result.path = dir / "report.html";
  write_file_atomically(result.path, html);
  result.bytes = html.size();
  return result;
}

}  // namespace seatsim
