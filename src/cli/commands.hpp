#pragma once
// One file per subcommand; each adds itself to the CLI11 app. A command ends with an exit code
// other than 0 by printing its message to stderr and throwing CLI::RuntimeError(code):
//   0 completed, 1 internal error, 2 bad input, 3 simulation failed, 130/143 interrupted.
#include <CLI/CLI.hpp>

namespace seatsim::cli {

inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitFailed = 3;

void add_run_command(CLI::App& app);
void add_show_command(CLI::App& app);
void add_cases_command(CLI::App& app);
void add_schema_command(CLI::App& app);
void add_sweep_command(CLI::App& app);  // sweep.cpp
void add_static_command(CLI::App& app);

}  // namespace seatsim::cli

namespace seatsim {
// Implemented in injury.cpp, check.cpp and report.cpp.
void add_injury_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_compare_command(CLI::App& app);  // compare.cpp
}  // namespace seatsim
