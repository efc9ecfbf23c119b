// `seatsim report DIR`: rebuilds DIR/report.html from DIR/channels.csv, DIR/summary.json and
// DIR/model.json alone (docs/report.md); with --plots png also DIR/plots/*.png.
// Declared in cli/commands.hpp; main.cpp calls it.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/plugins.hpp"
#include "report/report_error.hpp"
#include "report/write_report.hpp"

namespace seatsim {

void add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Rebuild DIR/report.html (plots, 3D view, injury table) from the run's channels.csv, "
                "summary.json and model.json");
  auto plots = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "Run output folder")->required();
  cmd->add_option("--plots", *plots, "Also write the main plots as image files into DIR/plots/ (png)")
      ->check(CLI::IsMember({"png"}));
  cmd->callback([dir, plots]() {
    try {
      const ReportResult r = write_report(*dir);
      for (const auto& n : r.notes) std::cerr << "seatsim report: note: " << n << '\n';
      std::cout << fmt::format("seatsim report: wrote {} ({:.2f} MB)\n", r.path.string(),
                               static_cast<double>(r.bytes) / 1.0e6);
      if (*plots == "png") {
        const PngPlotsResult p = cli::write_png_plots_plugin(*dir);
        std::cout << fmt::format("seatsim report: wrote {} PNG plots in {}\n", p.files.size(), p.dir.string());
      }
    } catch (const ReportError& e) {
      // A missing or invalid run file (or an unwritable folder): exit code 2, bad input.
      std::cerr << "seatsim report: error: " << e.what() << '\n';
      throw CLI::RuntimeError(cli::kExitBadInput);
    }
  });
}

}  // namespace seatsim
