// Linear resampling onto the 20 kHz grid.
#include "injury/resample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace seatsim {
namespace resample_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace resample_test;
namespace resample_test {

// A piecewise-linear signal is reproduced exactly by linear interpolation (any grid), and the
// grid spans the record with the 20 kHz period.
TEST(Resample, LinearInterpolationReproducesPiecewiseLinearSignal) {
  const std::vector<double> t{0.0, 0.0013, 0.0021, 0.0100};
  const std::vector<double> v{0.0, 13.0, 5.0, -4.0};
  const UniformGrid g = make_uniform_grid(t.front(), t.back());
  EXPECT_EQ(g.count, 201u);
  EXPECT_DOUBLE_EQ(g.dt_s, 5e-5);
  const std::vector<double> r = resample_linear(t, v, g);
  for (std::size_t i = 0; i < g.count; ++i) {
    const double ti = static_cast<double>(i) * g.dt_s;
    double expected;
    if (ti <= 0.0013) expected = 13.0 * ti / 0.0013;
    else if (ti <= 0.0021) expected = 13.0 - 8.0 * (ti - 0.0013) / 0.0008;
    else expected = 5.0 - 9.0 * (ti - 0.0021) / 0.0079;
    EXPECT_NEAR(r[i], expected, 1e-9) << i;
  }
}

// Data already at 20 kHz pass through unchanged.
TEST(Resample, IdentityOnTheCriteriaGrid) {
  std::vector<double> t(100), v(100);
  for (std::size_t k = 0; k < t.size(); ++k) {
    t[k] = 0.25 + static_cast<double>(k) * kInjuryDt;
    v[k] = std::sin(static_cast<double>(k));
  }
  const UniformGrid g = make_uniform_grid(t.front(), t.back());
  ASSERT_EQ(g.count, t.size());
  const std::vector<double> r = resample_linear(t, v, g);
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(r[k], v[k], 1e-9);
}

}  // namespace
}  // namespace seatsim
