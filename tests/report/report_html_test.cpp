// The page assembler: base64 against the RFC 4648 test vectors, the channel pack against an
// independent decoder, and the script-embedding rules of the HTML standard.
#include "report/report_html.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "report/report_bundle.hpp"

namespace seatsim {
namespace report_html_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace report_html_test;
namespace report_html_test {

// A decoder written from RFC 4648 §4 independently of the encoder under test.
std::string decode_base64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  unsigned bits = 0;
  int nbits = 0;
  for (char c : s) {
    const int v = value(c);
    if (v < 0) break;  // padding
    bits = (bits << 6) | unsigned(v);
    nbits += 6;
    if (nbits >= 8) {
      nbits -= 8;
      out += static_cast<char>((bits >> nbits) & 0xff);
    }
  }
  return out;
}

std::string column_field(const std::string& pack, const std::string& name, const std::string& field) {
  const std::string key = "{\"name\":\"" + name + "\",\"" + field + "\":";
  const auto at = pack.find(key);
  if (at == std::string::npos) return "";
  const auto start = at + key.size();
  return pack.substr(start, pack.find('}', start) - start);
}

TEST(ReportHtml, Base64MatchesRfc4648TestVectors) {
  // RFC 4648 §10.
  EXPECT_EQ(encode_base64(""), "");
  EXPECT_EQ(encode_base64("f"), "Zg==");
  EXPECT_EQ(encode_base64("fo"), "Zm8=");
  EXPECT_EQ(encode_base64("foo"), "Zm9v");
  EXPECT_EQ(encode_base64("foob"), "Zm9vYg==");
  EXPECT_EQ(encode_base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(encode_base64("foobar"), "Zm9vYmFy");
  const std::string all = [] { std::string s; for (int i = 0; i < 256; ++i) s += static_cast<char>(i); return s; }();
  EXPECT_EQ(decode_base64(encode_base64(all)), all);
  // Every 12-bit half of a group (the encoder's pair table) in 300 kB of random bytes, and the
  // padded tails after a long body.
  std::mt19937 rng(4648);
  std::string random(300'000, '\0');
  for (char& c : random) c = static_cast<char>(rng() & 0xff);
  for (std::size_t cut : {random.size(), random.size() - 1, random.size() - 2})
    EXPECT_EQ(decode_base64(encode_base64(random.substr(0, cut))), random.substr(0, cut));
}

// A character at a time from RFC 4648 §4, independently of the encoder's tables and vector loop.
std::string reference_base64(const std::string& s) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < s.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, s.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(s[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? alphabet[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

TEST(ReportHtml, Base64EqualsACharacterAtATimeEncoderAtEveryLength) {
  // Every length across the 12-byte vector steps, the 6-byte steps and the padded tails, at
  // every alignment of a 64-byte window; the random bytes give each 6-bit field in each lane.
  std::mt19937 rng(12);
  std::string random(4096, '\0');
  for (char& c : random) c = static_cast<char>(rng() & 0xff);
  for (std::size_t start = 0; start < 16; ++start)
    for (std::size_t len = 0; len <= 64; ++len) {
      const std::string part = random.substr(start, len);
      ASSERT_EQ(encode_base64(part), reference_base64(part)) << start << " " << len;
    }
  EXPECT_EQ(encode_base64(random), reference_base64(random));
  std::string all;
  for (int i = 0; i < 256 * 3; ++i) all += static_cast<char>((i * 37) & 0xff);
  EXPECT_EQ(encode_base64(all), reference_base64(all));
}

TEST(ReportHtml, ChannelPackRoundTripsFloat32LittleEndian) {
  ChannelColumns t;
  t.names = {"time_s", "head_ax_g", "seat_ea_stroke_m"};
  t.columns = {{0.0, 0.001, 0.002}, {1.0 / 3.0, -21.123456789, NAN}, {0.25, 0.25, 0.25}};
  const std::string pack = pack_channels_json(t);
  EXPECT_EQ(pack.rfind("{\"rows\":3,", 0), 0u);
  const std::string b64 = column_field(pack, "head_ax_g", "f32");
  ASSERT_GE(b64.size(), 2u);
  const std::string bytes = decode_base64(b64.substr(1, b64.size() - 2));
  ASSERT_EQ(bytes.size(), 12u);
  for (std::size_t r = 0; r < 3; ++r) {
    std::uint32_t u = 0;
    for (int k = 3; k >= 0; --k) u = (u << 8) | std::uint8_t(bytes[4 * r + std::size_t(k)]);
    const float f = std::bit_cast<float>(u);
    const float expected = static_cast<float>(t.columns[1][r]);
    if (std::isnan(expected)) EXPECT_TRUE(std::isnan(f));
    else EXPECT_EQ(f, expected);
  }
  // A column that never changes is sent as one number.
  EXPECT_EQ(column_field(pack, "seat_ea_stroke_m", "const"), "0.25");
  EXPECT_EQ(column_field(pack, "seat_ea_stroke_m", "f32"), "");
}

TEST(ReportHtml, JsonInScriptCannotCloseTheElement) {
  const nlohmann::ordered_json j = {{"name", "</script><script>alert(1)</script><!--"}};
  const std::string s = json_for_script(j);
  EXPECT_EQ(s.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::ordered_json::parse(s), j);  // same JSON after the escaping
}

TEST(ReportHtml, PageHoldsBundleAndDataAndNoStrayScriptEnd) {
  ReportInputs in;
  in.channels.names = {"time_s", "head_ar_g"};
  in.channels.columns = {{0.0, 0.1}, {0.0, 30.0}};
  in.summary = {{"case", {{"name", "a </script> case & <b>"}}}, {"status", "completed"}, {"injury", {{"hic", 414.646}}}};
  in.model = {{"segments", nlohmann::ordered_json::array()}};
  const std::string html = assemble_report_html(in);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find(report_bundle_js()), std::string::npos);
  EXPECT_NE(html.find(report_bundle_css()), std::string::npos);
  EXPECT_NE(html.find("\"hic\":414.646"), std::string::npos);
  EXPECT_NE(html.find("<title>seatsim &#8212; a &lt;/script&gt; case &amp; &lt;b&gt;</title>"), std::string::npos);
  // Exactly the five script elements of the page close: four data blocks and the bundle.
  std::size_t closes = 0;
  for (auto at = html.find("</script"); at != std::string::npos; at = html.find("</script", at + 1)) ++closes;
  EXPECT_EQ(closes, 5u);
}

TEST(ReportHtml, SummaryKeepsTheWritersKeyOrder) {
  // The page lists injury figures in the order summary.json gives them (hic before dri).
  ReportInputs in;
  in.channels.names = {"time_s"};
  in.channels.columns = {{0.0}};
  in.summary = nlohmann::ordered_json::parse(R"({"status":"completed","case":{"name":"n"},"injury":{"hic":1,"dri":2}})");
  in.model = {{"segments", nlohmann::ordered_json::array()}};
  const std::string html = assemble_report_html(in);
  EXPECT_NE(html.find(R"("injury":{"hic":1,"dri":2})"), std::string::npos);
}

// The page is written from the texts in read-only data (one literal each, made of the generated
// chunks); the std::string forms are the same bytes.
TEST(ReportHtml, BundleTextViewsAreTheStrings) {
  EXPECT_EQ(report_bundle_js_text(), std::string_view(report_bundle_js()));
  EXPECT_EQ(report_bundle_css_text(), std::string_view(report_bundle_css()));
  EXPECT_EQ(report_bundle_js_text().find('\0'), std::string_view::npos);
  EXPECT_EQ(report_bundle_js_text().back(), '\n');  // the licences' comment ends the text
}

TEST(ReportHtml, BundleIsPrintableAsciiAndCarriesLicences) {
  const std::string& js = report_bundle_js();
  ASSERT_GT(js.size(), 100000u);  // three.js and uPlot are in it
  for (char c : js) ASSERT_TRUE((c >= 0x20 && c <= 0x7e) || c == '\n' || c == '\t');
  EXPECT_NE(js.find("three.js authors"), std::string::npos);  // three.js MIT notice
  EXPECT_NE(js.find("Leon Sorokin"), std::string::npos);      // uPlot MIT notice
}

}  // namespace
}  // namespace seatsim
