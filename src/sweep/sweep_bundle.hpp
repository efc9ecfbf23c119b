#pragma once
// The sweep report's front end (web/src/sweep.js with uPlot), bundled by web/build.mjs at build
// time like the run report's; defined in the generated sweep_bundle.cpp (build folder).
#include <string>

namespace seatsim {

const std::string& sweep_bundle_js();   // pure ASCII, contains no "</script"
const std::string& sweep_bundle_css();  // safe inside <style>

}  // namespace seatsim
