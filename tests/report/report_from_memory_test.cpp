// report.html from a run's table and JSON text in memory (the end of `seatsim run`) against the
// page `seatsim report DIR` draws from the same data written as files and read back: the two
// must be the same bytes, and bad data must give the same message naming the same file:line.
#include <unistd.h>

#include <bit>
#include <cmath>
#include <functional>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/channels.hpp"
#include "report_fixture.hpp"
#include "report/channels_csv.hpp"
#include "report/report_error.hpp"
#include "report/report_html.hpp"
#include "report/write_report.hpp"

namespace seatsim {
namespace report_from_memory_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace report_from_memory_test;
namespace report_from_memory_test {

namespace fs = std::filesystem;
const fs::path kFixture = report_fixture::sled_run();

using report_fixture::slurp;
void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary | std::ios::trunc) << text; }

fs::path fresh_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("seatsim_mem_report_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The fixture's channels as the row-major table a run holds.
ChannelTable fixture_table() {
  const ChannelColumns cols = read_channels_csv(kFixture / "channels.csv");
  ChannelTable t;
  t.names = cols.names;
  for (std::size_t r = 0; r < cols.rows(); ++r)
    for (std::size_t c = 0; c < cols.names.size(); ++c) t.values.push_back(cols.columns[c][r]);
  return t;
}

// Page from files (written as the run writes them) and page from memory, for one table.
std::pair<std::string, std::string> both_pages(const ChannelTable& t, const std::string& tag) {
  const std::string summary = slurp(kFixture / "summary.json"), model = slurp(kFixture / "model.json");
  const fs::path a = fresh_dir(tag + "_files"), b = fresh_dir(tag + "_memory");
  spit(a / "channels.csv", to_csv(t));
  spit(a / "summary.json", summary);
  spit(a / "model.json", model);
  write_report(a);
  write_report(b, report_inputs_from_run(b, t, summary, model), FileSync::page_cache);
  std::pair<std::string, std::string> pages{slurp(a / "report.html"), slurp(b / "report.html")};
  fs::remove_all(a);
  fs::remove_all(b);
  return pages;
}

TEST(ReportFromMemory, SamePageAsFromTheFilesReadBack) {
  const auto [files, memory] = both_pages(fixture_table(), "same");
  ASSERT_GT(files.size(), 10000u);
  EXPECT_TRUE(files == memory);
}

TEST(ReportFromMemory, SamePageWithNanSignedZeroAndExtremes) {
  ChannelTable t = fixture_table();
  const std::size_t n = t.names.size();
  ASSERT_GE(n, 3u);
  ASSERT_GE(t.rows(), 4u);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Column 1: NaN of both signs (a NaN computed as 0/0 is negative on x86), -0, tiny and huge.
  t.values[0 * n + 1] = nan;
  t.values[1 * n + 1] = -nan;
  t.values[2 * n + 1] = -0.0;
  t.values[3 * n + 1] = 4.9e-324;
  // Column 2 constant but NaN (a column the page sends as one number only when finite).
  for (std::size_t r = 0; r < t.rows(); ++r) t.values[r * n + 2] = -nan;
  const auto [files, memory] = both_pages(t, "special");
  EXPECT_TRUE(files == memory);
}

std::string error_of(const ChannelTable& t, bool from_memory) {
  try {
    if (from_memory) {
      channel_columns(t, "run/channels.csv");
    } else {
      parse_channels_csv(to_csv(t), "run/channels.csv");
    }
  } catch (const ReportError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ReportFromMemory, SameMessagesAsTheCsvReader) {
  ChannelTable t;
  t.names = {"time_s", "head_ax_g"};
  t.values = {0.0, 1.0, 0.001, 2.0, 0.0005, 3.0};  // time goes back on row 3 (file line 4)
  EXPECT_EQ(error_of(t, true), error_of(t, false));
  EXPECT_NE(error_of(t, true).find("run/channels.csv:4:1"), std::string::npos) << error_of(t, true);
  t.values = {0.0, 1.0};
  t.names = {"head_ax_g", "time_s"};
  EXPECT_EQ(error_of(t, true), error_of(t, false));
  t.names = {"time_s", "time_s"};
  EXPECT_EQ(error_of(t, true), error_of(t, false));
  t.names = {"time_s", "bad name"};
  EXPECT_EQ(error_of(t, true), error_of(t, false));
  t.names = {"time_s", "head_ax_g"};
  t.values.clear();
  EXPECT_EQ(error_of(t, true), error_of(t, false));
}


// The page write_run_report streams from the run's objects against the page of the text read
// back (report_inputs_from_run, the path it replaces), for the same objects.
std::string run_report_page(const ChannelTable& t, const nlohmann::ordered_json& summary,
                            const nlohmann::ordered_json& model, const std::string& tag) {
  const fs::path d = fresh_dir(tag + "_objects");
  const std::string s_text = summary.dump(2) + "\n", m_text = model.dump(2) + "\n";
  const ReportResult r = write_run_report(d, t, summary, s_text, model, m_text, FileSync::page_cache);
  std::string page = slurp(d / "report.html");
  EXPECT_EQ(r.bytes, page.size());
  fs::remove_all(d);
  return page;
}
std::string read_back_page(const ChannelTable& t, const nlohmann::ordered_json& summary,
                           const nlohmann::ordered_json& model, const std::string& tag) {
  const fs::path d = fresh_dir(tag + "_text");
  write_report(d, report_inputs_from_run(d, t, summary.dump(2) + "\n", model.dump(2) + "\n"), FileSync::page_cache);
  std::string page = slurp(d / "report.html");
  fs::remove_all(d);
  return page;
}

TEST(ReportFromMemory, RunReportFromObjectsIsThePageOfTheTextReadBack) {
  const auto summary = nlohmann::ordered_json::parse(slurp(kFixture / "summary.json"));
  const auto model = nlohmann::ordered_json::parse(slurp(kFixture / "model.json"));
  ChannelTable t = fixture_table();
  const std::string page = run_report_page(t, summary, model, "objects");
  ASSERT_GT(page.size(), 10000u);
  EXPECT_TRUE(page == read_back_page(t, summary, model, "objects"));
  // NaN, -0 and extremes in the table (packed from it directly).
  const std::size_t n = t.names.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  t.values[0 * n + 1] = nan;
  t.values[1 * n + 1] = -nan;
  t.values[2 * n + 1] = -0.0;
  t.values[3 * n + 1] = 4.9e-324;
  for (std::size_t r = 0; r < t.rows(); ++r) t.values[r * n + 2] = -nan;
  EXPECT_TRUE(run_report_page(t, summary, model, "nan_table") == read_back_page(t, summary, model, "nan_table"));
  // Floats the file holds as null (NaN, inf) in both objects, -0.0, '<' and escapes in strings.
  auto s2 = summary;
  s2["injury"]["hic"] = nan;
  s2["contacts"] = nlohmann::ordered_json::array({{{"t_first_s", -0.0}, {"peak_force_N", std::numeric_limits<double>::infinity()}, {"point_m", {1.0, -0.0, 0.5}}}});
  s2["case"]["description"] = "a \"quoted\" </script> \\ line\nnext  two spaces";
  auto m2 = model;
  m2["occupant"]["mass_kg"] = -nan;  // a key the contract leaves unchecked
  EXPECT_TRUE(run_report_page(t, s2, model, "nan_summary") == read_back_page(t, s2, model, "nan_summary"));
  EXPECT_TRUE(run_report_page(t, summary, m2, "nan_model") == read_back_page(t, summary, m2, "nan_model"));
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ReportError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ReportFromMemory, RunReportGivesTheMessagesOfTheTextReadBack) {
  const auto summary = nlohmann::ordered_json::parse(slurp(kFixture / "summary.json"));
  const auto model = nlohmann::ordered_json::parse(slurp(kFixture / "model.json"));
  const ChannelTable t = fixture_table();
  const fs::path d = fresh_dir("messages");
  auto both = [&](const ChannelTable& tt, const nlohmann::ordered_json& s, const nlohmann::ordered_json& m) {
    const std::string a = message_of([&] { write_run_report(d, tt, s, s.dump(2) + "\n", m, m.dump(2) + "\n", FileSync::page_cache); });
    const std::string b = message_of([&] { report_inputs_from_run(d, tt, s.dump(2) + "\n", m.dump(2) + "\n"); });
    EXPECT_EQ(a, b);
    return a;
  };
  auto s_bad = summary;
  s_bad["status"] = "done";
  EXPECT_NE(both(t, s_bad, model).find("status"), std::string::npos);
  auto s_nan = summary;
  s_nan["duration_s"] = std::numeric_limits<double>::quiet_NaN();  // null in the file: not a number
  EXPECT_NE(both(t, s_nan, model).find("duration_s"), std::string::npos);
  auto m_bad = model;
  m_bad["segments"][0]["surfaces"][0]["shape"] = "cube";
  EXPECT_NE(both(t, summary, m_bad).find("cube"), std::string::npos);
  auto m_nan = model;
  m_nan["floor"]["normal"][0] = std::numeric_limits<double>::infinity();
  both(t, summary, m_nan);
  ChannelTable tb = t;
  tb.values[tb.names.size()] = -1.0;  // time goes back on row 2 (file line 3)
  EXPECT_NE(both(tb, summary, model).find("channels.csv:3:1"), std::string::npos);
  tb = t;
  tb.names[1] = "bad name";
  both(tb, summary, model);
  fs::remove_all(d);
}

TEST(ReportFromMemory, ChecksOfTheTableAreThoseOfItsColumns) {
  ChannelTable t;
  t.names = {"time_s", "head_ax_g"};
  t.values = {0.0, 1.0, 0.001, 2.0, 0.0005, 3.0};
  auto same = [&] {
    EXPECT_EQ(message_of([&] { check_channel_table(t, "run/channels.csv"); }),
              message_of([&] { channel_columns(t, "run/channels.csv"); }));
  };
  same();
  t.values = {0.0, 1.0, std::numeric_limits<double>::quiet_NaN(), 2.0};
  same();
  t.values = {0.0, 1.0, -std::numeric_limits<double>::quiet_NaN(), 2.0};
  same();
  t.names = {"head_ax_g", "time_s"};
  same();
  t.names = {"time_s", "time_s"};
  same();
  t.names = {};
  same();
  t.names = {"time_s", "head_ax_g"};
  t.values.clear();
  same();
}

TEST(ReportFromMemory, PackFromTheTableIsThePackOfItsColumns) {
  ChannelTable t = fixture_table();
  const std::size_t n = t.names.size();
  EXPECT_EQ(pack_channels_json(t), pack_channels_json(channel_columns(t, "c.csv")));
  std::mt19937_64 rng(31);
  for (double& v : t.values)
    if (rng() % 50 == 0) v = std::bit_cast<double>(rng());  // any bits: NaN payloads, inf, subnormals
  for (std::size_t r = 0; r < t.rows(); ++r) t.values[r * n] = 0.001 * static_cast<double>(r);
  EXPECT_EQ(pack_channels_json(t), pack_channels_json(channel_columns(t, "c.csv")));
}

// json_text_for_script(j.dump(2)) against json_for_script(j) (nlohmann's compact dump with '<'
// escaped): the fixture's files and random JSON with strings full of spaces, quotes, backslashes,
// line ends, '<' and non-ASCII text, empty and nested containers.
TEST(ReportFromMemory, ScriptTextFromTheIndentedDumpIsTheCompactOne) {
  for (const char* f : {"summary.json", "model.json"}) {
    const auto j = nlohmann::ordered_json::parse(slurp(kFixture / f));
    EXPECT_EQ(json_text_for_script(j.dump(2) + "\n"), json_for_script(j)) << f;
    EXPECT_EQ(json_text_for_script(j.dump(2)), json_for_script(j)) << f;
  }
  std::mt19937_64 rng(2026);
  const std::vector<std::string> pieces = {" ", "  ", "\"", "\\", "\n", "\t", "<", "</script>", "a b", ": ", ", ", "{", "]",
                                           "\xc3\xa9", "\xe2\x80\x94", "\\\"", "\x01", "x"};
  std::function<nlohmann::ordered_json(int)> random_json = [&](int depth) -> nlohmann::ordered_json {
    const int kind = static_cast<int>(rng() % (depth > 3 ? 5 : 7));
    auto text = [&] {
      std::string s;
      for (std::size_t k = rng() % 6; k-- > 0;) s += pieces[rng() % pieces.size()];
      return s;
    };
    switch (kind) {
      case 0: return text();
      case 1: return std::bit_cast<double>(rng() & 0x7fefffffffffffffull) * ((rng() & 1) ? -1.0 : 1.0);
      case 2: return static_cast<std::int64_t>(rng()) >> (rng() % 64);
      case 3: return (rng() & 1) != 0;
      case 4: return nullptr;
      case 5: {
        nlohmann::ordered_json a = nlohmann::ordered_json::array();
        for (std::size_t k = rng() % 4; k-- > 0;) a.push_back(random_json(depth + 1));
        return a;
      }
      default: {
        nlohmann::ordered_json o = nlohmann::ordered_json::object();
        for (std::size_t k = rng() % 4; k-- > 0;) o[text()] = random_json(depth + 1);
        return o;
      }
    }
  };
  for (int i = 0; i < 3000; ++i) {
    const nlohmann::ordered_json j = random_json(0);
    ASSERT_EQ(json_text_for_script(j.dump(2) + "\n"), json_for_script(j)) << j.dump();
  }
}

}  // namespace report_from_memory_test
}  // namespace seatsim
