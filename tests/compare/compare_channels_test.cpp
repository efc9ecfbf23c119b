// Reading test data (CSV, ISO-MME) and pairing it with a run's channels: unit conversion, time
// zero, --t0 and --map, CFC choice, errors that name the file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "compare/compare_channels.hpp"
#include "compare/read_signals.hpp"

namespace seatsim {
namespace compare_channels_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace compare_channels_test;
namespace compare_channels_test {

constexpr double g = 9.80665;

std::filesystem::path tmp(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("seatsim_compare_" + name + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p;
}

double pulse(double t) { return t > 0 && t < 0.1 ? 20 * std::sin(3.14159265358979 * t / 0.1) : 0.0; }

Signal make(const std::string& name, const std::string& unit, double t0, double dt, int n, auto f) {
  Signal s{name, unit, {}, {}};
  for (int i = 0; i < n; ++i) {
    s.time.push_back(t0 + i * dt);
    s.value.push_back(f(t0 + i * dt));
  }
  return s;
}

TEST(ReadSignals, CsvUnitsAreConvertedToSi) {
  const auto f = tmp("csv.csv");
  std::ofstream(f) << "time_ms,head_ax_g,lap_left_tension_kN,lumbar_my_lbf_in\n0,1,2,3\n0.5,2,3,4\n1,nan,4,5\n";
  const auto s = read_signal_csv(f);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].name, "head_ax");
  EXPECT_EQ(s[0].unit, "m/s^2");
  EXPECT_DOUBLE_EQ(s[0].value[1], 2 * g);
  EXPECT_TRUE(std::isnan(s[0].value[2]));
  EXPECT_DOUBLE_EQ(s[0].time[1], 0.5e-3);
  EXPECT_EQ(s[1].name, "lap_left_tension");
  EXPECT_DOUBLE_EQ(s[1].value[0], 2000.0);
  EXPECT_EQ(s[2].unit, "N m");
  EXPECT_NEAR(s[2].value[0], 3 * 4.4482216152605 * 0.0254, 1e-12);
  std::filesystem::remove(f);
}

TEST(ReadSignals, CsvErrorsNameFileLineAndColumn) {
  const auto f = tmp("bad.csv");
  std::ofstream(f) << "time_s,head_ax_g\n0,1\n0.001,x\n";
  try {
    read_signal_csv(f);
    FAIL();
  } catch (const SignalReadError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string() + ":3: column 2 ('head_ax_g')"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "time_s,head_ax\n0,1\n";
  EXPECT_THROW(read_signal_csv(f), SignalReadError);  // no unit suffix
  std::filesystem::remove(f);
}

TEST(ReadSignals, IsoMmeFolderWithImplicitTime) {
  const auto d = tmp("mme");
  std::filesystem::create_directories(d / "Channel");
  std::ofstream(d / "T1.mme") << "Data format edition number  :1.6\n";
  {
    std::ofstream c(d / "Channel" / "T1.001");
    c << "Name of the channel         :Head acceleration X\n"
         "Channel code                :11HEAD0000H2ACXA\n"
         "Unit                        :g\n"
         "Reference channel           :implicit\n"
         "Time of first sample        :-0.001\n"
         "Sampling interval           :0.0001\n"
         "Number of samples           :4\n"
         "0\n1.5\n3\n2\n";
  }
  const auto s = read_signals(d);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].name, "11HEAD0000H2ACXA");
  EXPECT_EQ(s[0].unit, "m/s^2");
  EXPECT_NEAR(s[0].time[3], -0.001 + 3e-4, 1e-15);
  EXPECT_DOUBLE_EQ(s[0].value[1], 1.5 * g);
  // A wrong sample count is an error that names the file.
  {
    std::ofstream c(d / "Channel" / "T1.002");
    c << "Channel code                :11HEAD0000H2ACYA\nUnit                        :g\n"
         "Time of first sample        :0\nSampling interval           :0.0001\nNumber of samples           :5\n0\n1\n2\n";
  }
  EXPECT_THROW(read_signals(d), SignalReadError);
  std::filesystem::remove_all(d);
}

TEST(CompareSignals, SameCurveInOtherUnitsAndRatesRateOne) {
  // The run at 0.5 ms, the test at 0.1 ms in the same SI quantity: one curve, rated 1 (the linear
  // interpolation of the coarse run curve is within 0.1 % of the sine).
  const std::vector<Signal> sim{make("chest_ax", "m/s^2", 0, 5e-4, 401, pulse)};
  const std::vector<Signal> test{make("chest_ax", "m/s^2", 0, 1e-4, 2001, pulse)};
  const CompareResult r = compare_signals(sim, test, {});
  ASSERT_EQ(r.channels.size(), 1u);
  const ChannelComparison& c = r.channels[0];
  EXPECT_EQ(c.cfc, 180.0);  // chest: CFC 180 (criteria.md 6.1)
  EXPECT_GT(c.rating.overall, 0.99);
  EXPECT_NEAR(c.peak_error, 0.0, 2e-3);
  EXPECT_NEAR(c.peak_time_error, 0.0, 1e-4);
}

TEST(CompareSignals, TimeZeroIsEachFilesAndT0MovesTheTestOnly) {
  // The test recorded from -20 ms with the impact at its t = +10 ms (a 10 ms trigger delay).
  const std::vector<Signal> sim{make("pelvis_az", "m/s^2", 0, 1e-4, 2001, pulse)};
  const std::vector<Signal> test{make("11PELV0000H2ACZA", "m/s^2", -0.02, 1e-4, 2301, [](double t) { return pulse(t - 0.01); })};
  CompareOptions o;
  o.map["pelvis_az"] = "11PELV0000H2ACZA";
  o.cfc = CompareOptions::Cfc::none;
  const ChannelComparison a = compare_signals(sim, test, o).channels.at(0);
  EXPECT_EQ(a.rating.phase_shift_samples, -100);  // the run leads the test by 10 ms: not shifted to fit
  EXPECT_NEAR(a.peak_time_error, -0.01, 1e-9);
  EXPECT_LT(a.rating.phase, 1.0);
  o.test_t0 = 0.01;
  const ChannelComparison b = compare_signals(sim, test, o).channels.at(0);
  EXPECT_EQ(b.rating.phase_shift_samples, 0);
  EXPECT_NEAR(b.rating.overall, 1.0, 1e-9);
  EXPECT_NEAR(b.t_start, 0.0, 1e-12);  // common interval: run 0 ... 0.2, test -0.03 ... 0.2
}

TEST(CompareSignals, ScaledTestGivesThePeakError) {
  const std::vector<Signal> sim{make("lap_left_tension", "N", 0, 1e-4, 2001, [](double t) { return 1000 * pulse(t); })};
  const std::vector<Signal> test{make("lap_left_tension", "N", 0, 1e-4, 2001, [](double t) { return 800 * pulse(t); })};
  const ChannelComparison c = compare_signals(sim, test, {}).channels.at(0);
  EXPECT_EQ(c.cfc, 60.0);
  EXPECT_NEAR(c.peak_error, 0.25, 1e-6);  // (1000 - 800) / 800, the same filter on both
  EXPECT_NEAR(c.rating.slope_error, 0.25, 1e-6);
}

TEST(CompareSignals, BadInputIsAnError) {
  const std::vector<Signal> sim{make("head_ax", "m/s^2", 0, 1e-4, 100, pulse)};
  const std::vector<Signal> test{make("head_ax", "m/s^2", 1.0, 1e-4, 100, pulse)};
  EXPECT_THROW(compare_signals(sim, test, {}), std::invalid_argument);  // no common interval
  const std::vector<Signal> other{make("lumbar_fz", "N", 0, 1e-4, 100, pulse)};
  EXPECT_THROW(compare_signals(sim, other, {}), std::invalid_argument);  // nothing pairs
  CompareOptions o;
  o.map["head_ax"] = "lumbar_fz";
  EXPECT_THROW(compare_signals(sim, other, o), std::invalid_argument);  // m/s^2 against N
  o.map.clear();
  o.cfc = CompareOptions::Cfc::fixed;
  o.cfc_value = 5000;  // above what a 10 kHz grid can filter
  EXPECT_THROW(compare_signals(sim, sim, o), std::invalid_argument);
}

TEST(CompareSignals, DefaultCfcFollowsJ211Usage) {
  EXPECT_EQ(default_cfc("head_ax"), 1000.0);
  EXPECT_EQ(default_cfc("chest_ar"), 180.0);
  EXPECT_EQ(default_cfc("neck_upper_fz"), 600.0);
  EXPECT_EQ(default_cfc("femur_l_fz"), 600.0);
  EXPECT_EQ(default_cfc("shoulder_tension"), 60.0);
  EXPECT_EQ(default_cfc("aircraft_ax"), 60.0);
  EXPECT_FALSE(default_cfc("head_x").has_value());
}

}  // namespace
}  // namespace seatsim
