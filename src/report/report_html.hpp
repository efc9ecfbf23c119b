#pragma once
// Assembles report.html: one self-contained page holding the run's data and the bundled front
// end (web/src), so it opens offline in any browser. Layout of the page:
//   <style> the bundle CSS </style>
//   <script type="application/json" id="seatsim-summary"> summary.json </script>
//   <script type="application/json" id="seatsim-model">   model.json   </script>
//   <script type="application/json" id="seatsim-channels"> channels, packed per column </script>
//   <script type="application/json" id="seatsim-limits">   limit lines of the plots  </script>
//   <script> the bundle JS </script>
// Channels are packed as {"rows": N, "columns": [{"name", "f32": base64 of N little-endian
// IEEE-754 float32} | {"name", "const": v}]}: 5.33 characters per value (7 significant digits,
// float32 precision) where CSV text of the same precision takes about 14, and a column that
// never changes takes one number.
#include <functional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/channels.hpp"
#include "report/channels_csv.hpp"

namespace seatsim {

struct ReportInputs {
  ChannelColumns channels;   // channels.csv
  nlohmann::ordered_json summary;  // summary.json, key order kept (checked by check_summary)
  nlohmann::ordered_json model;    // model.json, key order kept (checked by check_model)
};

// Standard base64 (RFC 4648 §4, with '=' padding) of a byte string.
std::string encode_base64(std::string_view bytes);

// The channel pack described above, as JSON text.
std::string pack_channels_json(const ChannelColumns& table);
// The same pack from a run's row-major table, without its columns copied out: the text
// pack_channels_json(channel_columns(table, ...)) gives.
std::string pack_channels_json(const ChannelTable& table);

// JSON text safe inside a <script> element: every '<' written as \u003c (still the same JSON),
// so no "</script" or "<!--" can appear.
std::string json_for_script(const nlohmann::ordered_json& value);

// json_for_script(j) from the text of j.dump(2) (what summary.json and model.json hold; a final
// line end is allowed): the compact text is the indented one without the spaces and line ends
// outside strings, so the JSON need not be serialised again.
std::string json_text_for_script(std::string_view pretty_dump);

// The page title's case name: summary case.name, or "report".
std::string report_case_name(const nlohmann::ordered_json& summary);

// What the page holds besides the bundle, each as it is embedded.
struct ReportPageParts {
  std::string_view case_name;      // report_case_name(summary), HTML-escaped by the writer
  std::string_view summary_script;  // json_for_script(summary)
  std::string_view model_script;    // json_for_script(model)
  std::string_view channels_pack;   // pack_channels_json(...)
  std::string_view limits_script;   // json_for_script(plot_limits_json(summary))
};

// The page in pieces, in order, each handed to `sink` (the page is their concatenation): written
// straight into report.html, the ~1.2 MB page is never held whole.
void report_html_pieces(const ReportPageParts& page, const std::function<void(std::string_view)>& sink);

// The whole page. Pure function of its inputs and the compiled-in bundle.
std::string assemble_report_html(const ReportInputs& inputs);

}  // namespace seatsim
