#include "report/report_html.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "report/report_bundle.hpp"
#include "report/rule_checks.hpp"

namespace seatsim {

namespace report_html {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The two characters of every 12-bit value: a 3-byte group is two look-ups and two stores.
struct Base64Pairs {
  char c[4096][2];
};
constexpr Base64Pairs make_base64_pairs() {
  Base64Pairs t{};
  for (int v = 0; v < 4096; ++v) {
    t.c[v][0] = kAlphabet[v >> 6];
    t.c[v][1] = kAlphabet[v & 63];
  }
  return t;
}
constexpr Base64Pairs kBase64Pairs = make_base64_pairs();

// Appends the base64 of `bytes` to `out`: the text sized once, then four characters per three
// bytes written through a pointer (no per-character capacity check).
void append_base64(std::string& out, std::string_view bytes) {
  const std::size_t at = out.size();
  out.resize(at + (bytes.size() + 2) / 3 * 4);
  char* p = out.data() + at;
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t whole = bytes.size() / 3 * 3;
  for (std::size_t i = 0; i < whole; i += 3, p += 4) {
    const std::uint32_t v = (std::uint32_t{b[i]} << 16) | (std::uint32_t{b[i + 1]} << 8) | b[i + 2];
    std::memcpy(p, kBase64Pairs.c[v >> 12], 2);
    std::memcpy(p + 2, kBase64Pairs.c[v & 0xfff], 2);
  }
  const std::size_t rest = bytes.size() - whole;
  if (rest == 0) return;
  const std::uint32_t v = (std::uint32_t{b[whole]} << 16) | (rest == 2 ? std::uint32_t{b[whole + 1]} << 8 : 0u);
  p[0] = kAlphabet[v >> 18];
  p[1] = kAlphabet[(v >> 12) & 63];
  p[2] = rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
  p[3] = '=';
}

}  // namespace report_html

std::string encode_base64(std::string_view bytes) {
  std::string out;
  report_html::append_base64(out, bytes);
  return out;
}

std::string json_for_script(const nlohmann::ordered_json& value) {
  std::string text = value.dump();
  // Runs between the '<'s copied whole (the usual page has a handful, or none).
  std::size_t lt = text.find('<');
  if (lt == std::string::npos) return text;
  std::string out;
  out.reserve(text.size() + 64);
  std::size_t from = 0;
  for (; lt != std::string::npos; lt = text.find('<', from)) {
    out.append(text, from, lt - from);
    out += "\\u003c";
    from = lt + 1;
  }
  out.append(text, from, std::string::npos);
  return out;
}

std::string pack_channels_json(const ChannelColumns& table) {
  const std::size_t rows = table.rows();
  std::string out = "{\"rows\":" + std::to_string(rows) + ",\"columns\":[";
  // Every column's base64 (4/3 of its 4-byte floats) and its name, reserved at once.
  std::size_t names = 0;
  for (const std::string& name : table.names) names += name.size();
  out.reserve(out.size() + table.names.size() * ((rows * 4 + 2) / 3 * 4 + 48) + names);
  std::string bytes(rows * 4, '\0');
  for (std::size_t c = 0; c < table.names.size(); ++c) {
    const auto& col = table.columns[c];
    if (c) out += ',';
    out += "{\"name\":";
    out += nlohmann::json(table.names[c]).dump();
    out += ',';
    // A column constant (and finite) over the run is sent as one number.
    const float first = static_cast<float>(col.front());
    bool constant = std::isfinite(first);
    for (std::size_t r = 1; constant && r < rows; ++r) constant = static_cast<float>(col[r]) == first;
    if (constant) {
      out += "\"const\":";
      out += nlohmann::json(static_cast<double>(first)).dump();
      out += '}';
      continue;
    }
    for (std::size_t r = 0; r < rows; ++r) {
      const auto u = std::bit_cast<std::uint32_t>(static_cast<float>(col[r]));
      bytes[4 * r + 0] = static_cast<char>(u & 0xff);  // little-endian, as Float32Array reads it
      bytes[4 * r + 1] = static_cast<char>((u >> 8) & 0xff);
      bytes[4 * r + 2] = static_cast<char>((u >> 16) & 0xff);
      bytes[4 * r + 3] = static_cast<char>((u >> 24) & 0xff);
    }
    out += "\"f32\":\"";
    report_html::append_base64(out, bytes);
    out += "\"}";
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
  // Appended piece by piece: no temporary copy of the channel pack or the bundle.
  html += "<title>seatsim &#8212; ";
  html += escape_html_text(name);
  html += "</title>\n<style>\n";
  html += css;
  html += "\n</style>\n</head>\n<body>\n";
  html += "<div id=\"app\"><p>Loading the seatsim report&#8230;</p>"
          "<noscript><p>This report draws its tables, plots and 3D view with JavaScript; "
          "please allow scripts for this file.</p></noscript></div>\n";
  html += "<script type=\"application/json\" id=\"seatsim-summary\">";
  html += json_for_script(in.summary);
  html += "</script>\n<script type=\"application/json\" id=\"seatsim-model\">";
  html += json_for_script(in.model);
  html += "</script>\n<script type=\"application/json\" id=\"seatsim-channels\">";
  html += channels;
  // Limits the plots draw, from summary.json checks or seatsim's certification table
  // (report/rule_checks.hpp), so the page and the PNG plots show the same line.
  html += "</script>\n<script type=\"application/json\" id=\"seatsim-limits\">";
  html += json_for_script(plot_limits_json(in.summary));
  html += "</script>\n<script>\n";
  html += js;
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace seatsim
