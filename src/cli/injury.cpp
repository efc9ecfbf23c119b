// `seatsim injury CHANNELS.csv [--map CH=COL[:UNIT],...] [--cfc default|none] [--json]
//  [--head-contact TA:TB ...] [--si-until T]`: every criterion a measured (or exported) record
// allows, by the same compute_injury that `run` uses. Thin wrapper: the logic is in src/injury/.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "injury/channel_csv.hpp"
#include "injury/compute_injury.hpp"

namespace seatsim {

namespace {

std::string format_results(const nlohmann::json& j) {
  std::string out;
  for (const auto& [key, value] : j.items()) {
    if (key == "not_computed" || key == "notes" || key == "cfc" || key == "brinkley") continue;
    if (value.is_number_float()) out += fmt::format("  {:<28} {:.4g}\n", key, value.get<double>());
    else out += fmt::format("  {:<28} {}\n", key, value.dump());
  }
  if (j.contains("brinkley"))
    for (const auto& [key, value] : j["brinkley"].items())
      out += fmt::format("  brinkley.{:<19} {}\n", key, value.dump());
  out += fmt::format("  {:<28} {}\n", "cfc", j["cfc"].dump());
  for (const auto& [key, why] : j["not_computed"].items())
    out += fmt::format("  not computed: {} ({})\n", key, why.get<std::string>());
  for (const auto& n : j["notes"]) out += fmt::format("  note: {}\n", n.get<std::string>());
  return out;
}

}  // namespace

void add_injury_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "injury", "Injury criteria (HIC, SI, DRI, Nij, lumbar, femur, straps) of a channels CSV");
  static std::string csv_file, cfc_mode = "default";
  static std::vector<std::string> maps, contacts;
  static double si_until = -1.0;
  static bool as_json = false;
  cmd->add_option("channels", csv_file,
                  "CSV: first column time_s or time_ms, then channels named like head_ax_g "
                  "(units by suffix: _g _m_s2 _N _kN _lbf _N_m _lbf_ft _lbf_in)")
      ->required();
  cmd->add_option("--map", maps, "CHANNEL=COLUMN[:UNIT] for columns not named the seatsim way")
      ->delimiter(',');
  cmd->add_option("--cfc", cfc_mode, "SAE J211 filtering: default (per channel) or none")
      ->check(CLI::IsMember({"default", "none"}));
  cmd->add_option("--head-contact", contacts, "head-contact interval TA:TB in s (repeatable)");
  cmd->add_option("--si-until", si_until, "integrate the Severity Index up to this time, s");
  cmd->add_flag("--json", as_json, "print one JSON object (the keys of summary.json `injury`)");
  cmd->callback([] {
    InjuryOptions opt;
    opt.filter = cfc_mode != "none";
    if (si_until >= 0.0) opt.si_until_s = si_until;
    MeasuredChannels m;
    try {
      for (const std::string& c : contacts) {
        const std::size_t colon = c.find(':');
        std::size_t used_a = 0, used_b = 0;
        double ta = 0, tb = 0;
        bool ok = colon != std::string::npos;
        if (ok) {
          try {
            ta = std::stod(c.substr(0, colon), &used_a);
            tb = std::stod(c.substr(colon + 1), &used_b);
          } catch (const std::exception&) {
            ok = false;
          }
        }
        if (!ok || used_a != colon || used_b != c.size() - colon - 1 || !(tb > ta))
          throw ChannelCsvError(
              fmt::format("--head-contact '{}': expected TA:TB in seconds with TB > TA", c));
        opt.head_contact_intervals.emplace_back(ta, tb);
      }
      std::vector<ColumnMapping> mappings;
      for (const std::string& s : maps) mappings.push_back(parse_column_mapping(s));
      m = read_channel_csv(csv_file, mappings);
    } catch (const ChannelCsvError& e) {
      fmt::print(stderr, "seatsim injury: {}\n", e.what());
      throw CLI::RuntimeError(cli::kExitBadInput);
    }
    InjuryResults r;
    try {
      r = compute_injury(m.channels, opt);
    } catch (const std::invalid_argument& e) {
      fmt::print(stderr, "seatsim injury: {}: {}\n", csv_file, e.what());
      throw CLI::RuntimeError(cli::kExitBadInput);
    }
    for (const std::string& n : m.notes) r.notes.push_back(n);
    for (const std::string& c : m.ignored_columns)
      r.notes.push_back(fmt::format("column '{}' names no seatsim channel: ignored", c));
    const nlohmann::json j = to_json(r);
    if (as_json) {
      fmt::print("{}\n", j.dump(2));
    } else {
      fmt::print("{} ({:.0f} Hz source, criteria at 20 kHz)\n", csv_file, m.source_rate_hz);
      fmt::print("{}", format_results(j));
    }
  });
}

}  // namespace seatsim
