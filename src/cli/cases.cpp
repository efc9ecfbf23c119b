// `seatsim cases`: the example cases shipped under cases/.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "cli/commands.hpp"
#include "io/case.hpp"
#include "sweep/sweep_spec.hpp"

namespace seatsim::cli {

void add_cases_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("cases", "List the example cases shipped with seatsim");
  static std::string dir_opt;
  cmd->add_option("--dir", dir_opt, "Folder of cases (default: $SEATSIM_CASES or the source tree's cases/)");
  cmd->callback([] {
    std::filesystem::path dir = dir_opt;
    if (dir.empty()) {
      const char* env = std::getenv("SEATSIM_CASES");
      dir = env ? std::filesystem::path(env) : std::filesystem::path(SEATSIM_SOURCE_DIR) / "cases";
    }
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      fmt::print(stderr, "seatsim: {}: no such folder of cases\n", dir.string());
      throw CLI::RuntimeError(kExitBadInput);
    }
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::string desc;
      try {
        desc = load_case(f).text("description");
      } catch (const CaseError&) {
        // A sweep file (`seatsim sweep`, docs/sweep.md) is listed as one.
        try {
          desc = "sweep: " + load_sweep_spec(f).description;
        } catch (const CaseError&) {
          desc = "(not a valid case for this version)";
        }
      }
      const auto nl = desc.find('\n');
      fmt::print("{:<28} {}\n", f.stem().string(), desc.substr(0, nl));
    }
    fmt::print("({} in {})\n", files.size(), dir.string());
  });
}

}  // namespace seatsim::cli
