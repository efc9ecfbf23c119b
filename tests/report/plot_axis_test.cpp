// nice_axis: the y range of the PNG plots comes from the data (so a 20 g pulse and a 20 kN load
// both fill the frame), with ends on a 1-2-5 tick step.
#include "report/plot_axis.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace seatsim {
namespace plot_axis_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace plot_axis_test;
namespace plot_axis_test {

bool is_125(double step) {
  const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

TEST(NiceAxis, HoldsTheDataWithEndsOnA125Step) {
  const std::vector<std::pair<double, double>> cases = {
      {-21.0, 0.0}, {0.0, 219.7}, {-10757.0, 14247.0}, {0.013, 0.0131}, {-3e-4, 7e-4}, {1.0, 1e6}, {-5.0, -4.0}};
  for (const auto& [lo, hi] : cases) {
    const AxisRange r = nice_axis(lo, hi);
    EXPECT_LE(r.lo, lo) << lo << " " << hi;
    EXPECT_GE(r.hi, hi) << lo << " " << hi;
    EXPECT_TRUE(is_125(r.step)) << r.step;
    const double n = (r.hi - r.lo) / r.step;
    EXPECT_NEAR(n, std::round(n), 1e-6) << "ends are multiples of the step";
    EXPECT_GE(std::round(n), 4) << lo << " " << hi;
    EXPECT_LE(std::round(n), 11) << lo << " " << hi;
    EXPECT_NEAR(std::remainder(r.lo, r.step), 0.0, 1e-9 * r.step);
    // Tight: no more than one step plus the 3 % margin beyond the data at either end.
    EXPECT_LE(lo - r.lo, r.step + 0.03 * (hi - lo) + 1e-12);
    EXPECT_LE(r.hi - hi, r.step + 0.03 * (hi - lo) + 1e-12);
  }
}

TEST(NiceAxis, ScalesWithTheData) {
  // Data x 1000 gives the axis x 1000: the curve sits in the same place in the frame.
  const AxisRange a = nice_axis(-3.2, 17.9), b = nice_axis(-3200.0, 17900.0);
  EXPECT_NEAR(b.lo, 1000 * a.lo, 1e-9 * b.step);
  EXPECT_NEAR(b.hi, 1000 * a.hi, 1e-9 * b.step);
  EXPECT_NEAR(b.step, 1000 * a.step, 1e-9 * b.step);
}

TEST(NiceAxis, ZeroEndStaysAtZero) {
  const AxisRange r = nice_axis(0.0, 160.0);  // joint angles from 0
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_GE(r.hi, 160.0 * 1.03);
}

TEST(NiceAxis, ConstantAndEmptySeriesGetAFrame) {
  const AxisRange c = nice_axis(std::vector<double>{5.0, 5.0, NAN});
  EXPECT_LT(c.lo, 5.0);
  EXPECT_GT(c.hi, 5.0);
  const AxisRange big = nice_axis(std::vector<double>{6672.0});
  EXPECT_LE(big.lo, 6672.0 * 0.9);
  EXPECT_GE(big.hi, 6672.0 * 1.1);
  const AxisRange none = nice_axis(std::vector<double>{NAN, INFINITY});
  EXPECT_LT(none.lo, none.hi);
}

}  // namespace
}  // namespace seatsim
