#pragma once
// The report front end (web/src: uPlot plots, three.js 3D view, page CSS), bundled and minified
// by esbuild at build time (web/build.mjs) and compiled into the binary, so report.html can be
// written with no file at run time. Defined in the generated report_bundle.cpp (build folder).
#include <string>

namespace seatsim {

// The minified JavaScript, pure ASCII, safe to inline in <script> (contains no "</script").
const std::string& report_bundle_js();
// The page CSS (uPlot's stylesheet and the report's own), safe to inline in <style>.
const std::string& report_bundle_css();

}  // namespace seatsim
