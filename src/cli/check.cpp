// `seatsim check DIR --rule 14cfr25.562`: checks DIR/summary.json (`injury`, `restraint`,
// `seat`) against the occupant limits of the rule, prints the pass/fail table and stores the
// rows in summary.json `checks.<rule>` (atomic rewrite). Thin wrapper over src/injury/.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli/commands.hpp"
#include "injury/certification_limits.hpp"
#include "io/atomic_file.hpp"

namespace seatsim {

void add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "check", "Check a run's (or test's) summary.json against 14 CFR 23/25/27/29.562 limits");
  static std::string dir, rule;
  cmd->add_option("dir", dir, "run folder holding summary.json (or the summary.json itself)")
      ->required();
  std::string rules;
  for (std::string_view r : certification_rules()) rules += (rules.empty() ? "" : ", ") + std::string(r);
  cmd->add_option("--rule", rule, "regulation: " + rules)->required();
  cmd->callback([] {
    namespace fs = std::filesystem;
    fs::path path = dir;
    if (fs::is_directory(path)) path /= "summary.json";
    nlohmann::json summary;
    {
      std::ifstream in(path);
      if (!in) {
        fmt::print(stderr, "seatsim check: {}: cannot open (expected a run folder with "
                           "summary.json)\n", path.string());
        throw CLI::RuntimeError(cli::kExitBadInput);
      }
      summary = nlohmann::json::parse(in, nullptr, false);
    }
    if (summary.is_discarded() || !summary.is_object()) {
      fmt::print(stderr, "seatsim check: {}: not a JSON object\n", path.string());
      throw CLI::RuntimeError(cli::kExitBadInput);
    }
    if (!summary.contains("injury") || !summary["injury"].is_object()) {
      fmt::print(stderr, "seatsim check: {}: no `injury` object (expected the criteria written by "
                         "`seatsim run`)\n", path.string());
      throw CLI::RuntimeError(cli::kExitBadInput);
    }
    CheckReport report;
    try {
      report = check_certification(summary, rule);
    } catch (const std::invalid_argument& e) {
      fmt::print(stderr, "seatsim check: --rule: {}\n", e.what());
      throw CLI::RuntimeError(cli::kExitBadInput);
    }
    fmt::print("{}", format_check_table(report));
    if (!summary.contains("checks") || !summary["checks"].is_object())
      summary["checks"] = nlohmann::json::object();
    summary["checks"][rule] = to_json(report);
    try {
      write_file_atomic(path, summary.dump(2) + "\n");
    } catch (const std::exception& e) {
      fmt::print(stderr, "seatsim check: cannot rewrite {}: {}\n", path.string(), e.what());
      throw CLI::RuntimeError(cli::kExitInternal);
    }
  });
}

}  // namespace seatsim
