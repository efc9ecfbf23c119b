#include "report/report_html.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "report/report_bundle.hpp"
#include "report/rule_checks.hpp"

namespace seatsim {

std::string encode_base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t(std::uint8_t(bytes[i])) << 16) |
                            (std::uint32_t(std::uint8_t(bytes[i + 1])) << 8) | std::uint8_t(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 1) {
    const std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (rest == 2) {
    const std::uint32_t v = (std::uint32_t(std::uint8_t(bytes[i])) << 16) | (std::uint32_t(std::uint8_t(bytes[i + 1])) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string json_for_script(const nlohmann::ordered_json& value) {
  const std::string text = value.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string pack_channels_json(const ChannelColumns& table) {
  const std::size_t rows = table.rows();
  std::string out = "{\"rows\":" + std::to_string(rows) + ",\"columns\":[";
  std::string bytes(rows * 4, '\0');
  for (std::size_t c = 0; c < table.names.size(); ++c) {
    const auto& col = table.columns[c];
    if (c) out += ',';
    out += "{\"name\":" + nlohmann::json(table.names[c]).dump() + ',';
    // A column constant (and finite) over the run is sent as one number.
    const float first = static_cast<float>(col.front());
    bool constant = std::isfinite(first);
    for (std::size_t r = 1; constant && r < rows; ++r) constant = static_cast<float>(col[r]) == first;
    if (constant) {
      out += "\"const\":" + nlohmann::json(static_cast<double>(first)).dump() + '}';
      continue;
    }
    for (std::size_t r = 0; r < rows; ++r) {
      const auto u = std::bit_cast<std::uint32_t>(static_cast<float>(col[r]));
      bytes[4 * r + 0] = static_cast<char>(u & 0xff);  // little-endian, as Float32Array reads it
      bytes[4 * r + 1] = static_cast<char>((u >> 8) & 0xff);
      bytes[4 * r + 2] = static_cast<char>((u >> 16) & 0xff);
      bytes[4 * r + 3] = static_cast<char>((u >> 24) & 0xff);
    }
    out += "\"f32\":\"" + encode_base64(bytes) + "\"}";
  }
  out += "]}";
  return out;
}

namespace {
std::string escape_html_text(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}
}  // namespace

std::string assemble_report_html(const ReportInputs& in) {
  std::string name = "report";
  if (in.summary.contains("case") && in.summary.at("case").contains("name") && in.summary.at("case").at("name").is_string()) {
    name = in.summary.at("case").at("name").get<std::string>();
  }
  const std::string& js = report_bundle_js();
  const std::string& css = report_bundle_css();
  const std::string channels = pack_channels_json(in.channels);
  std::string html;
  html.reserve(js.size() + css.size() + channels.size() + 65536);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"seatsim report\">\n";
  html += "<title>seatsim &#8212; " + escape_html_text(name) + "</title>\n";
  html += "<style>\n" + css + "\n</style>\n</head>\n<body>\n";
  html += "<div id=\"app\"><p>Loading the seatsim report&#8230;</p>"
          "<noscript><p>This report draws its tables, plots and 3D view with JavaScript; "
          "please allow scripts for this file.</p></noscript></div>\n";
  html += "<script type=\"application/json\" id=\"seatsim-summary\">" + json_for_script(in.summary) + "</script>\n";
  html += "<script type=\"application/json\" id=\"seatsim-model\">" + json_for_script(in.model) + "</script>\n";
  html += "<script type=\"application/json\" id=\"seatsim-channels\">" + channels + "</script>\n";
  // Limits the plots draw, from summary.json checks or seatsim's certification table
  // (report/rule_checks.hpp), so the page and the PNG plots show the same line.
  html += "<script type=\"application/json\" id=\"seatsim-limits\">" + json_for_script(plot_limits_json(in.summary)) +
          "</script>\n";
  html += "<script>\n" + js + "\n</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace seatsim
