// SAE J211-1 CFC filter: coefficients, DC gain, corridor, zero phase, end treatment.
#include "injury/j211_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "math/types.hpp"
#include "pulses.hpp"

namespace seatsim {
namespace j211_filter_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace j211_filter_test;
namespace j211_filter_test {

// criteria.md §6.2 filter oracles [C] (T = 1e-4 s and 2e-5 s).
TEST(J211Filter, CoefficientsEqualCriteriaOracles) {
  struct Row { double cfc, dt, a0, b1, b2; };
  const Row rows[] = {
      {60, 1e-4, 0.0014523675, 1.8893432242, -0.8951526941},
      {180, 1e-4, 0.0117962711, 1.6701174633, -0.7173025477},
      {600, 1e-4, 0.0971846253, 0.9455740091, -0.3343125102},
      {1000, 1e-4, 0.2192314172, 0.3118965450, -0.1888222139},
      {1000, 2e-5, 0.0143274274, 1.6340050820, -0.6913147915},
  };
  for (const Row& r : rows) {
    const J211Coefficients c = compute_j211_coefficients(r.cfc, r.dt);
    EXPECT_NEAR(c.a0, r.a0, 1e-9) << "CFC " << r.cfc;
    EXPECT_NEAR(c.a1, 2.0 * r.a0, 2e-9) << "CFC " << r.cfc;
    EXPECT_NEAR(c.a2, r.a0, 1e-9) << "CFC " << r.cfc;
    EXPECT_NEAR(c.b1, r.b1, 1e-9) << "CFC " << r.cfc;
    EXPECT_NEAR(c.b2, r.b2, 1e-9) << "CFC " << r.cfc;
  }
}

// DC gain 1: a0 + a1 + a2 = 1 - b1 - b2 (criteria.md §6.2), so a constant passes unchanged.
TEST(J211Filter, DcGainIsOne) {
  for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
    const J211Coefficients c = compute_j211_coefficients(cfc, 5e-5);
    EXPECT_NEAR(c.a0 + c.a1 + c.a2 + c.b1 + c.b2, 1.0, 1e-14);
    const std::vector<double> x(4000, 9.81);
    for (double y : filter_j211(x, 5e-5, cfc)) EXPECT_NEAR(y, 9.81, 1e-11);
  }
}

// Amplitude of a sinusoid through the filter, fitted by least squares on the middle half of a
// long record (far from the ends), so it measures the filter, not the end treatment.
double measured_gain_db(double cfc, double f, double dt) {
  const double duration = std::max(0.4, 40.0 / f);
  const auto n = static_cast<std::size_t>(duration / dt);
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = std::sin(2.0 * kPi * f * dt * static_cast<double>(k));
  const std::vector<double> y = filter_j211(x, dt, cfc);
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (std::size_t k = n / 4; k < 3 * n / 4; ++k) {
    const double s = std::sin(2.0 * kPi * f * dt * static_cast<double>(k));
    const double c = std::cos(2.0 * kPi * f * dt * static_cast<double>(k));
    ss += s * s; cc += c * c; sc += s * c; ys += y[k] * s; yc += y[k] * c;
  }
  const double det = ss * cc - sc * sc;
  const double as = (ys * cc - yc * sc) / det, ac = (yc * ss - ys * sc) / det;
  return 20.0 * std::log10(std::hypot(as, ac));
}

// J211-1 magnitude corridor [R, recalled from J211-1 Fig. 1 / criteria.md §6.2]: +0.5/-1 dB from
// 0.1 CFC to F_H = CFC; +0.5/-4 dB at F_N = 1.667 CFC (1650 Hz for CFC 1000); upper bound falling
// 9 dB/octave beyond F_N. Checked at the 20 kHz criteria rate by filtering sinusoids, and the
// measured gain must equal the analytic |H|^2 (second method).
TEST(J211Filter, MagnitudeInsideJ211Corridor) {
  const double dt = 5e-5;
  for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
    for (double r : {0.1, 0.5, 1.0}) {
      const double g = measured_gain_db(cfc, r * cfc, dt);
      EXPECT_LE(g, 0.5) << "CFC " << cfc << " at " << r << " CFC";
      EXPECT_GE(g, -1.0) << "CFC " << cfc << " at " << r << " CFC";
      EXPECT_NEAR(g, 20.0 * std::log10(j211_gain(cfc, dt, r * cfc)), 1e-3);
    }
    const double fn = 1.667 * cfc;
    const double gn = measured_gain_db(cfc, fn, dt);
    EXPECT_LE(gn, 0.5) << "CFC " << cfc;
    EXPECT_GE(gn, -4.0) << "CFC " << cfc;
    EXPECT_LE(measured_gain_db(cfc, 2.0 * fn, dt), 0.5 - 9.0) << "CFC " << cfc;
    EXPECT_LE(measured_gain_db(cfc, 4.0 * fn, dt), 0.5 - 18.0) << "CFC " << cfc;
  }
}

// criteria.md §6.2: gain at f = CFC (10 kHz) -0.454/-0.448/-0.387/-0.279 dB.
TEST(J211Filter, GainAtCfcMatchesCriteriaOracle) {
  const double expected[] = {-0.454, -0.448, -0.387, -0.279};
  const double cfcs[] = {60, 180, 600, 1000};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(20.0 * std::log10(j211_gain(cfcs[i], 1e-4, cfcs[i])), expected[i], 0.002);
}

// Zero phase: a pulse symmetric in time stays symmetric, and its peak does not move.
TEST(J211Filter, SymmetricPulseStaysSymmetric) {
  const double dt = 5e-5;
  const std::vector<double> x = test::half_sine(100.0, 0.004, dt, 0.1);
  for (double cfc : {180.0, 1000.0}) {
    const std::vector<double> y = filter_j211(x, dt, cfc);
    const std::size_t n = y.size();
    double peak = 0.0;
    std::size_t at = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (y[k] > peak) { peak = y[k]; at = k; }
    EXPECT_EQ(at, n / 2);
    for (std::size_t k = 0; k < n / 2; ++k) EXPECT_NEAR(y[k], y[n - 1 - k], 1e-9 * peak);
  }
}

// End treatment: point reflection continues a straight line, so a ramp comes out unchanged
// (a filter with DC gain 1 run both ways passes a linear signal exactly).
TEST(J211Filter, PointReflectionPassesRampAtTheEnds) {
  const double dt = 5e-5;
  std::vector<double> x(2000);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = 3.0 + 0.01 * static_cast<double>(k);
  for (double cfc : {60.0, 1000.0}) {
    const std::vector<double> y = filter_j211(x, dt, cfc);
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(y[k], x[k], 1e-6 * 20.0) << k;
  }
}

}  // namespace
}  // namespace seatsim
