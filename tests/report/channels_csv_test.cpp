// channels.csv reader: the output contract of docs/report.md (first column time_s, names ending
// in their unit) and error messages that name file, line and column.
#include "report/channels_csv.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "report/report_error.hpp"

namespace seatsim {
namespace channels_csv_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace channels_csv_test;
namespace channels_csv_test {

// gtest only (no gmock): a substring check that prints both strings when it fails.
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

std::string error_of(const std::string& csv) {
  try {
    parse_channels_csv(csv, "channels.csv");
  } catch (const ReportError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ChannelsCsv, ReadsColumnsInHeaderOrder) {
  const auto t = parse_channels_csv("time_s,head_ax_g,lap_left_tension_N\n0,1.5,10\n0.001,-2.25e1,20\n", "x");
  ASSERT_EQ(t.names.size(), 3u);
  EXPECT_EQ(t.names[1], "head_ax_g");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.columns[0][1], 0.001);
  EXPECT_DOUBLE_EQ(t.columns[1][1], -22.5);
  EXPECT_DOUBLE_EQ(t.columns[2][0], 10.0);
}

TEST(ChannelsCsv, AcceptsCrLfSpacesPlusSignAndNan) {
  const auto t = parse_channels_csv("time_s, x_m\r\n0, +1\r\n1, nan\r\n2,-inf\r\n", "x");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.names[1], "x_m");
  EXPECT_DOUBLE_EQ(t.columns[1][0], 1.0);
  EXPECT_TRUE(std::isnan(t.columns[1][1]));
  EXPECT_TRUE(std::isinf(t.columns[1][2]));
}

TEST(ChannelsCsv, FirstColumnMustBeTime) {
  EXPECT_TRUE(Contains(error_of("t,x_m\n0,1\n"), "channels.csv:1:1: first column is 't', expected 'time_s'"));
}

TEST(ChannelsCsv, RaggedRowNamesItsLine) {
  EXPECT_TRUE(Contains(error_of("time_s,x_m,y_m\n0,1,2\n1,2\n"), "channels.csv:3: 2 fields, expected 3"));
  EXPECT_TRUE(Contains(error_of("time_s,x_m\n0,1,2\n"), "channels.csv:2:5: more fields"));
}

TEST(ChannelsCsv, NonNumberNamesLineColumnAndChannel) {
  EXPECT_TRUE(Contains(error_of("time_s,x_m\n0,1\n0.1,abc\n"), "channels.csv:3:5: x_m is 'abc', expected a number"));
  EXPECT_TRUE(Contains(error_of("time_s,x_m\n0,\n"), "x_m is '', expected a number"));
}

TEST(ChannelsCsv, TimeMustNotDecrease) {
  EXPECT_TRUE(Contains(error_of("time_s,x_m\n0.2,1\n0.1,1\n"), "channels.csv:3:1: time_s is 0.1 after 0.2"));
}

TEST(ChannelsCsv, RejectsRepeatedOrOddNamesAndEmptyFiles) {
  EXPECT_TRUE(Contains(error_of("time_s,x_m,x_m\n0,1,1\n"), "channels.csv:1:12: channel 'x_m' appears twice"));
  EXPECT_TRUE(Contains(error_of("time_s,x m\n0,1\n"), "'x m' is not an identifier"));
  EXPECT_TRUE(Contains(error_of("time_s,\"x_m\"\n0,1\n"), "quoted fields"));
  EXPECT_TRUE(Contains(error_of(""), "empty file"));
  EXPECT_TRUE(Contains(error_of("time_s,x_m\n"), "no data rows"));
}

TEST(ChannelsCsv, UnitSuffixIsTheLongestMatch) {
  EXPECT_EQ(channel_unit_suffix("head_ax_m_s2"), "_m_s2");
  EXPECT_EQ(channel_unit_suffix("head_vx_m_s"), "_m_s");
  EXPECT_EQ(channel_unit_suffix("lumbar_my_N_m"), "_N_m");
  EXPECT_EQ(channel_unit_suffix("pelvis_x_m"), "_m");
  EXPECT_EQ(channel_unit_suffix("chest_wy_rad_s"), "_rad_s");
  EXPECT_EQ(channel_unit_suffix("head_pitch_deg"), "_deg");
  EXPECT_EQ(channel_unit_suffix("head_ar_g"), "_g");
  EXPECT_EQ(channel_unit_suffix("time_s"), "_s");
  EXPECT_EQ(channel_unit_suffix("pelvis_qw_1"), "_1");
  EXPECT_EQ(channel_unit_suffix("energy_J"), "_J");
  EXPECT_EQ(channel_unit_suffix("mass_kg"), "");
}

TEST(ChannelsCsv, MissingFileIsAnError) {
  EXPECT_THROW(read_channels_csv("/nonexistent/channels.csv"), ReportError);
}

}  // namespace
}  // namespace seatsim
