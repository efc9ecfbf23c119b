#pragma once
// The report front end (web/src: uPlot plots, three.js 3D view, page CSS), bundled and minified
// by esbuild at build time (web/build.mjs) and compiled into the binary, so report.html can be
// written with no file at run time. Defined in the generated report_bundle.cpp (build folder).
#include <string>
#include <string_view>

namespace seatsim {

// The minified JavaScript, pure ASCII, safe to inline in <script> (contains no "</script").
const std::string& report_bundle_js();
// The page CSS (uPlot's stylesheet and the report's own), safe to inline in <style>.
const std::string& report_bundle_css();
// The same texts where the binary holds them (read-only data): no copy, no heap pages.
std::string_view report_bundle_js_text();
std::string_view report_bundle_css_text();

}  // namespace seatsim
