#pragma once
// Draws one PlotSpec as a PNG file with PLplot's cairo driver (Debian libplplot-dev +
// plplot-driver-cairo): time on x, the spec's unit on y, axes from the data range
// (report/plot_axis.hpp), the HIC window shaded, the limit line dashed, a legend on the right.
// PLplot keeps global state: call from one thread at a time.
#include <filesystem>
#include <string>
#include <vector>

#include "report/plot_specs.hpp"

namespace seatsim {

struct PngSize {
  int width = 1200, height = 750;  // pixels: 16:10, legible on a slide and a printed page
};

// Whether PLplot can write PNG here (its "pngcairo" device is installed).
bool png_device_available();

// Writes `file` (which must be creatable). `heading` is printed above the title (the case name).
void draw_png_plot(const PlotSpec& spec, const std::vector<double>& time, const std::string& heading,
                   const std::filesystem::path& file, const PngSize& size = {});

}  // namespace seatsim
