#include "report/png_plots.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <system_error>

#include "report/report_error.hpp"
#include "report/write_report.hpp"

namespace seatsim {
namespace {

namespace fs = std::filesystem;

// Removes the temporaries of an unfinished write.
struct Temporaries {
  std::vector<fs::path> paths;
  bool keep = false;
  ~Temporaries() {
    if (keep) return;
    std::error_code ec;
    for (const auto& p : paths) fs::remove(p, ec);
  }
};

// A plot file this command writes: <group id>[_<unit>].png for one of the report's groups.
bool is_plot_of_a_group(const fs::path& file, const std::vector<std::string>& ids) {
  if (file.extension() != ".png") return false;
  const std::string stem = file.stem().string();
  for (const auto& id : ids) {
    if (stem == id || stem.rfind(id + "_", 0) == 0) return true;
  }
  return false;
}

}  // namespace

PngPlotsResult write_png_plots(const fs::path& dir, const PngSize& size) {
  const ReportInputs in = read_report_inputs(dir);
  const PlotSet set = main_plot_specs(in);
  if (!png_device_available()) {
    throw ReportError("PLplot has no 'pngcairo' device: install the Debian package plplot-driver-cairo "
                      "(tools/debian-packages.txt)");
  }
  PngPlotsResult result;
  result.dir = dir / "plots";
  result.not_in_run = set.not_in_run;
  std::error_code ec;
  fs::create_directories(result.dir, ec);
  if (ec) throw ReportError(fmt::format("{}: cannot create the folder ({})", result.dir.string(), ec.message()));
  const std::string heading = in.summary.at("case").at("name").get<std::string>();
  Temporaries tmp;
  static int counter = 0;
  for (const PlotSpec& p : set.plots) {
    const fs::path final_path = result.dir / (p.id + ".png");
    const fs::path t = result.dir / fmt::format(".{}.png.tmp-{}-{}", p.id, ::getpid(), counter++);
    // Created here first: PLplot exits the process when it cannot open its output file.
    if (!std::ofstream(t, std::ios::binary)) throw ReportError(fmt::format("{}: cannot be written", t.string()));
    tmp.paths.push_back(t);
    draw_png_plot(p, set.time, heading, t, size);
    if (fs::file_size(t, ec) == 0 || ec) throw ReportError(fmt::format("{}: PLplot wrote no image", final_path.string()));
    result.files.push_back(final_path);
  }
  for (std::size_t k = 0; k < result.files.size(); ++k) {
    fs::rename(tmp.paths[k], result.files[k], ec);
    if (ec) throw ReportError(fmt::format("{}: cannot be written ({})", result.files[k].string(), ec.message()));
  }
  tmp.keep = true;
  // Plots of an earlier run of this folder that this run has no channel for.
  for (const auto& e : fs::directory_iterator(result.dir, ec)) {
    const bool written = std::find(result.files.begin(), result.files.end(), e.path()) != result.files.end();
    if (!written && is_plot_of_a_group(e.path(), plot_group_ids())) fs::remove(e.path(), ec);
  }
  return result;
}

}  // namespace seatsim
