// seatsim: the command-line front end. Every subcommand lives in its own file.
#include <fmt/format.h>

#include <exception>

#include "sim/process_memory.hpp"
#include "cli/commands.hpp"
#include "version.hpp"

int main(int argc, char** argv) {
  seatsim::keep_freed_memory_for_reuse();  // runs and sweeps reuse pages instead of faulting them in
  CLI::App app{"seatsim: aircraft seat, occupant and restraint crash simulation (after Laananen's SOM-LA)"};
  app.set_version_flag("--version", std::string("seatsim ") + seatsim::kVersion + " (" + seatsim::kInstructionSet + " build)");
  app.require_subcommand(1);
  seatsim::cli::add_run_command(app);
  seatsim::cli::add_show_command(app);
  seatsim::cli::add_cases_command(app);
  seatsim::cli::add_schema_command(app);
  seatsim::cli::add_sweep_command(app);
  seatsim::cli::add_static_command(app);
  seatsim::add_report_command(app);
  seatsim::add_injury_command(app);
  seatsim::add_check_command(app);
  seatsim::add_compare_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // Usage errors are bad input.
    return code == 0 ? 0 : seatsim::cli::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "seatsim: internal error: {}\n", e.what());
    return seatsim::cli::kExitInternal;
  }
  return 0;
}
