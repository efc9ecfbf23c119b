#include "report/write_report.hpp"

#include <cmath>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "report/channels_csv.hpp"
#include "report/report_error.hpp"
#include "report/report_html.hpp"
#include "report/rule_checks.hpp"
#include "report/run_files.hpp"

namespace seatsim {

ReportInputs read_report_inputs(const std::filesystem::path& dir) {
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
  return in;
}

ReportInputs report_inputs_from_run(const std::filesystem::path& dir, const ChannelTable& channels,
                                    std::string_view summary_json, std::string_view model_json) {
  ReportInputs in;
  in.channels = channel_columns(channels, (dir / "channels.csv").string());
  const auto summary_path = dir / "summary.json";
  in.summary = parse_json_text(summary_json, summary_path.string());
  check_summary(in.summary, summary_path.string());
  const auto model_path = dir / "model.json";
  in.model = parse_json_text(model_json, model_path.string());
  check_model(in.model, model_path.string());
  return in;
}

namespace write_report_detail {

// A float that is not finite: dump() writes it as null, so the file reads back otherwise.
bool has_non_finite(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::number_float: return !std::isfinite(j.get<double>());
    case nlohmann::ordered_json::value_t::object:
    case nlohmann::ordered_json::value_t::array:
      for (const auto& v : j)
        if (has_non_finite(v)) return true;
      return false;
    default: return false;
  }
}

// Notes on inputs the page shows in part (the same for both ways of making the page).
std::vector<std::string> report_notes(const std::vector<std::string>& names, const nlohmann::ordered_json& model) {
  std::vector<std::string> notes;
  for (const auto& name : names) {
    if (channel_unit_suffix(name).empty()) {
      notes.push_back(fmt::format("channels.csv: '{}' ends in no known unit; plotted without one", name));
    }
  }
  for (const auto& seg : model.at("segments")) {
    const std::string name = seg.at("name").get<std::string>();
    bool has_pose = false;
    for (const auto& c : names) has_pose = has_pose || c == name + "_x_m";
    if (!has_pose) notes.push_back(fmt::format("segment '{}' has no pose channels; not shown in 3D", name));
  }
  return notes;
}

}  // namespace write_report_detail

ReportResult write_run_report(const std::filesystem::path& dir, const ChannelTable& channels,
                              const nlohmann::ordered_json& summary, std::string_view summary_json,
                              const nlohmann::ordered_json& model, std::string_view model_json, FileSync sync) {
  using write_report_detail::has_non_finite;
  check_channel_table(channels, (dir / "channels.csv").string());
  // The objects are what their text reads back as, unless a float is not finite (written as
  // null): then the text is read back, as report_inputs_from_run does.
  const auto summary_path = dir / "summary.json";
  nlohmann::ordered_json summary_read, model_read;
  const bool reread = has_non_finite(summary) || has_non_finite(model);
  if (reread) summary_read = parse_json_text(summary_json, summary_path.string());
  const nlohmann::ordered_json& s = reread ? summary_read : summary;
  check_summary(s, summary_path.string());
  const auto model_path = dir / "model.json";
  if (reread) model_read = parse_json_text(model_json, model_path.string());
  const nlohmann::ordered_json& m = reread ? model_read : model;
  check_model(m, model_path.string());

  ReportResult result;
  result.notes = write_report_detail::report_notes(channels.names, m);
  const std::string name = report_case_name(s);
  const std::string pack = pack_channels_json(channels);
  const std::string summary_script = json_text_for_script(summary_json);
  const std::string model_script = json_text_for_script(model_json);
  const std::string limits_script = json_for_script(plot_limits_json(s));
  result.path = dir / "report.html";
  try {
    write_file_atomic_pieces(
        result.path,
        [&](const PieceSink& sink) {
          report_html_pieces({name, summary_script, model_script, pack, limits_script}, [&](std::string_view piece) {
            result.bytes += piece.size();
            sink(piece);
          });
        },
        sync);
  } catch (const std::runtime_error& e) {
    throw ReportError(e.what());
  }
  return result;
}

ReportResult write_report(const std::filesystem::path& dir) { return write_report(dir, read_report_inputs(dir)); }

ReportResult write_report(const std::filesystem::path& dir, const ReportInputs& in, FileSync sync) {
  ReportResult result;
  result.notes = write_report_detail::report_notes(in.channels.names, in.model);
  const std::string html = assemble_report_html(in);
  result.path = dir / "report.html";
  try {
    write_file_atomic(result.path, html, sync);  // the same atomic writer as every other output
  } catch (const std::runtime_error& e) {
    throw ReportError(e.what());
  }
  result.bytes = html.size();
  return result;
}

}  // namespace seatsim
