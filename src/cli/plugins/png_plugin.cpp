// Entry point of the seatsim_png module (PLplot): loaded by the CLI only for `--plots png`
// (cli/plugins.cpp), so that every other command starts without PLplot's dozen shared libraries.
#include "report/png_plots.hpp"

extern "C" void seatsim_png_write_plots(const std::filesystem::path* dir, seatsim::PngPlotsResult* out) {
  *out = seatsim::write_png_plots(*dir);
}
