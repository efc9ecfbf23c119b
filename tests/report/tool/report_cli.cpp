// `report DIR` alone: the same add_report_command as `seatsim report`, behind a main that links
// only seatsim_report, for the browser test when the full CLI is not built
// (SEATSIM_REPORT_TEST_WITH_SEATSIM=OFF, see web/CMakeLists.txt).
#include <CLI/CLI.hpp>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"seatsim report (report subcommand only)"};
  app.require_subcommand(1);
  seatsim::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
