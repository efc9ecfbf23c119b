#pragma once
// `seatsim run --plots png` and `seatsim report DIR --plots png`: the main plots of a run as PNG
// files in DIR/plots/, drawn by PLplot from DIR/channels.csv, summary.json and model.json
// alone (as report.html is).
#include <filesystem>
#include <string>
#include <vector>

#include "report/png_plot.hpp"

namespace seatsim {

struct PngPlotsResult {
  std::filesystem::path dir;                 // DIR/plots
  std::vector<std::filesystem::path> files;  // written, in page order
  std::vector<std::string> not_in_run;       // plot groups without a channel in this run
};

// Reads and checks the three files (ReportError as write_report), draws every plot of
// main_plot_specs to a temporary name in DIR/plots, then renames them all into place and removes
// plots of an earlier run whose group this run no longer has. Throws ReportError on an invalid
// input, a missing PNG device or a failed write (temporaries removed, earlier plots kept).
PngPlotsResult write_png_plots(const std::filesystem::path& dir, const PngSize& size = {});

}  // namespace seatsim
