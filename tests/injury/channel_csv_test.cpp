// CSV reader: units by header suffix, time in ms, mapping, and errors that name what is wrong.
#include "injury/channel_csv.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <functional>
#include <sstream>

#include "math/types.hpp"

namespace seatsim {
namespace channel_csv_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace channel_csv_test;
namespace channel_csv_test {

std::string rows_10khz(const std::string& header, int n,
                       const std::function<std::string(int)>& row) {
  std::string s = "# measured test\n";
  s.append(header).append("\n");
  for (int k = 0; k < n; ++k) s += row(k) + "\n";
  return s;
}

// Units by suffix (exact conversions: lbf = 0.45359237 kg x g, ft = 0.3048 m), time in ms,
// 10 kHz resampled to 20 kHz (linear data reproduced exactly between samples).
TEST(ChannelCsv, UnitsBySuffixAndTimeInMilliseconds) {
  const std::string text = rows_10khz(
      "time_ms,head_ax_g,chest_az_m_s2,neck_upper_fz_kN,lumbar_fz_lbf,neck_upper_my_N_m,"
      "neck_upper_mx_lbf_ft,femur_l_fz_N,comment_col",
      11, [](int k) {
        return fmt::format("{},{},{},{},{},{},{},{},0", 0.1 * k, 2.0 * k, 1.0, 0.5, -1500.0,
                           10.0 * k, 1.0, -100.0);
      });
  std::istringstream in(text);
  const MeasuredChannels m = parse_channel_csv(in, "test.csv");
  const ChannelSet& s = m.channels;
  EXPECT_NEAR(m.source_rate_hz, 10000.0, 1e-6);
  ASSERT_EQ(s[Channel::kHeadAx].size(), 21u);  // 0 .. 1 ms at 20 kHz
  EXPECT_DOUBLE_EQ(s.dt_s, 5e-5);
  EXPECT_NEAR(s[Channel::kHeadAx][3], 2.0 * 1.5 * kStandardGravity, 1e-9);  // t = 0.15 ms
  EXPECT_NEAR(s[Channel::kChestAz][0], 1.0, 1e-12);
  EXPECT_NEAR(s[Channel::kNeckUpperFz][0], 500.0, 1e-9);
  EXPECT_NEAR(s[Channel::kLumbarFz][0], -1500.0 * 4.4482216152605, 1e-6);  // -6672.3 N
  EXPECT_NEAR(s[Channel::kNeckUpperMy][20], 100.0, 1e-9);
  EXPECT_NEAR(s[Channel::kNeckUpperMx][0], 4.4482216152605 * 0.3048, 1e-9);
  EXPECT_NEAR(s[Channel::kFemurLeftFz][0], -100.0, 1e-12);
  ASSERT_EQ(m.ignored_columns.size(), 1u);
  EXPECT_EQ(m.ignored_columns[0], "comment_col");
  EXPECT_FALSE(s.has(Channel::kPelvisAz));
  EXPECT_TRUE(m.notes.empty());  // 10 kHz meets J211's 10 x F_H for CFC 1000
}

TEST(ChannelCsv, MappedColumnWithExplicitUnit) {
  std::istringstream in("time_s,11HEAD0000H3ACXA\n0,1\n0.001,3\n");
  const MeasuredChannels m =
      parse_channel_csv(in, "t.csv", {parse_column_mapping("head_ax=11HEAD0000H3ACXA:g")});
  EXPECT_NEAR(m.channels[Channel::kHeadAx].back(), 3.0 * kStandardGravity, 1e-9);
  EXPECT_FALSE(m.notes.empty());  // 1 kHz: below J211's 10 x F_H, said so
}

void expect_error(const std::string& text, const std::vector<ColumnMapping>& map,
                  std::initializer_list<const char*> fragments) {
  std::istringstream in(text);
  try {
    parse_channel_csv(in, "bad.csv", map);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ChannelCsvError& e) {
    const std::string msg = e.what();
    for (const char* f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg;
  }
}

TEST(ChannelCsv, MissingMappedColumnIsReported) {
  expect_error("time_s,head_ax_g\n0,1\n0.001,2\n", {parse_column_mapping("head_ay=HEADY:g")},
               {"bad.csv", "HEADY", "head_ay", "not in the header"});
}

TEST(ChannelCsv, BadInputNamesFileLineColumnAndExpectation) {
  expect_error("t,head_ax_g\n0,1\n", {}, {"bad.csv", "column 1", "time_s", "time_ms"});
  expect_error("time_s,head_ax_g\n0,1\n0.001,abc\n", {}, {"line 3", "column 2", "head_ax_g", "abc"});
  expect_error("time_s,head_ax_g\n0,1\n0.001\n", {}, {"line 3", "expected 2"});
  expect_error("time_s,head_ax_g\n0,1\n0,2\n", {}, {"line 3", "not after"});
  expect_error("time_s,head_ax_N\n0,1\n0.001,2\n", {}, {"head_ax_N", "acceleration"});
  expect_error("time_s,head_ax_g,head_ax_m_s2\n0,1,1\n0.001,2,2\n", {}, {"given twice"});
  expect_error("time_s,HX\n0,1\n0.001,2\n", {parse_column_mapping("head_ax=HX")}, {"no unit"});
  EXPECT_THROW(parse_column_mapping("head_ax"), ChannelCsvError);
  EXPECT_THROW(parse_column_mapping("nose_ax=COL"), ChannelCsvError);
  EXPECT_THROW(parse_column_mapping("head_ax=COL:furlong"), ChannelCsvError);
}

// Every channel of channel_table() is read under its seatsim name without --map.
TEST(ChannelCsv, RecognisesSeatsimChannelNames) {
  std::string header = "time_s";
  for (const ChannelInfo& c : channel_table()) {
    const char* suffix = c.quantity == ChannelQuantity::kAcceleration ? "_g"
                         : c.quantity == ChannelQuantity::kForce      ? "_N"
                                                               : "_N_m";
    header.append(",").append(c.name).append(suffix);
  }
  std::string row0 = "0", row1 = "0.001";
  for (std::size_t k = 0; k < kChannelCount; ++k) {
    row0 += ",1";
    row1 += ",1";
  }
  std::string text = header;
  text.append("\n").append(row0).append("\n").append(row1).append("\n");
  std::istringstream in(text);
  const MeasuredChannels m = parse_channel_csv(in, "all.csv");
  for (const ChannelInfo& c : channel_table()) EXPECT_TRUE(m.channels.has(c.id)) << c.name;
  EXPECT_TRUE(m.ignored_columns.empty());
}

TEST(ChannelTable, RowsAreInEnumOrder) {
  for (std::size_t k = 0; k < kChannelCount; ++k)
    EXPECT_EQ(static_cast<std::size_t>(channel_table()[k].id), k);
}

}  // namespace
}  // namespace seatsim
