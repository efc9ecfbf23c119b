// ISO/TS 18571 ratings against published worked examples and closed forms.
//  - Worked examples (criteria.md 7.1, TU Graz objective-rating-metrics README, also asserted in
//    pyisomme's tests): dt = 0.1 ms, unfiltered. (1) t = 0 ... 0.1499 s, T = sin(20 t),
//    C = 1.3 sin(20 t): R = 0.713. (2) T = sin(20 (t - 0.02)), C = sin(20 (t - 0.03)) on
//    t = 0.0300 ... 0.1699 s: R = 0.815.
//  - Closed forms: a constant offset d inside the corridors gives Z = ((0.5 - d) / 0.45)^2; a
//    scaling C = s T gives eps_slope = |s - 1| (the derivative is linear); a shift of n samples of
//    a pulse gives E_P = (K - n) / K with K = 0.2 N and identical shifted curves (E_M = E_S = 1).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "compare/iso18571.hpp"

namespace seatsim {
namespace iso18571_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace iso18571_test;
namespace iso18571_test {

constexpr double dt = 1e-4;

std::vector<double> sampled(int i0, int i1, auto f) {
  std::vector<double> v;
  for (int i = i0; i < i1; ++i) v.push_back(f(i * dt));
  return v;
}

TEST(Iso18571, PublishedExampleScaledSine) {
  const auto t = sampled(0, 1500, [](double x) { return std::sin(20 * x); });
  const auto c = sampled(0, 1500, [](double x) { return 1.3 * std::sin(20 * x); });
  const Iso18571Rating r = rate_iso18571(t, c, dt);
  EXPECT_NEAR(r.overall, 0.713, 0.0005);
  EXPECT_EQ(r.phase, 1.0);                 // no shift: correlation 1 at n = 0
  EXPECT_NEAR(r.slope_error, 0.3, 1e-9);   // |s - 1|
  EXPECT_NEAR(r.slope, 0.85, 1e-9);        // (2 - 0.3) / 2
}

TEST(Iso18571, PublishedExampleShiftedSine) {
  const auto t = sampled(300, 1700, [](double x) { return std::sin(20 * (x - 0.02)); });
  const auto c = sampled(300, 1700, [](double x) { return std::sin(20 * (x - 0.03)); });
  const Iso18571Rating r = rate_iso18571(t, c, dt);
  EXPECT_NEAR(r.overall, 0.815, 0.0005);
  EXPECT_EQ(r.phase_shift_samples, 100);          // C lags T by 10 ms
  EXPECT_NEAR(r.phase, (280.0 - 100.0) / 280.0, 1e-12);  // K = 0.2 * 1400
  EXPECT_NEAR(r.magnitude, 1.0, 1e-9);
  EXPECT_NEAR(r.slope, 1.0, 1e-9);
}

TEST(Iso18571, CorridorOfAConstantOffset) {
  const auto t = sampled(0, 1000, [](double x) { return std::sin(20 * x); });
  double tn = 0;  // max |T| of the samples (1 - 1e-7 here)
  for (double x : t) tn = std::max(tn, std::abs(x));
  for (double d : {0.03, 0.2, 0.4, 0.6}) {
    std::vector<double> c(t);
    for (double& x : c) x += d;
    const double expect = d <= 0.05 * tn ? 1.0 : d >= 0.5 * tn ? 0.0 : std::pow((0.5 * tn - d) / (0.45 * tn), 2);
    EXPECT_NEAR(corridor_rating(t, c), expect, 1e-12) << d;
  }
}

TEST(Iso18571, ScalingGivesSlopeErrorAndMagnitudeBound) {
  // A pulse: Gaussian bump centred in the window.
  auto bump = [](double x) { return std::exp(-std::pow((x - 0.05) / 0.01, 2)); };
  const auto t = sampled(0, 1000, bump);
  for (double s : {0.8, 1.1, 1.25}) {
    std::vector<double> c(t);
    for (double& x : c) x *= s;
    const Iso18571Rating r = rate_iso18571(t, c, dt);
    EXPECT_EQ(r.phase_shift_samples, 0);
    EXPECT_NEAR(r.slope_error, std::abs(s - 1), 1e-9);
    // Warping can only lower the L1 error of the diagonal pairing, |s - 1|.
    EXPECT_LE(r.magnitude_error, std::abs(s - 1) + 1e-12);
    EXPECT_GE(r.magnitude, (0.5 - std::abs(s - 1)) / 0.5 - 1e-12);
  }
}

TEST(Iso18571, ShiftInEitherDirectionIsFoundAndRatedLinearly) {
  auto bump = [](double x) { return std::exp(-std::pow((x - 0.05) / 0.008, 2)); };
  const auto t = sampled(0, 1000, bump);  // N = 1000, K = 200
  for (int n : {50, -50, 150}) {
    const auto c = sampled(0, 1000, [&](double x) { return bump(x - n * dt); });  // C(t) = T(t - n dt)
    const Iso18571Rating r = rate_iso18571(t, c, dt);
    EXPECT_EQ(r.phase_shift_samples, n);
    EXPECT_NEAR(r.phase, (200.0 - std::abs(n)) / 200.0, 1e-12);
    EXPECT_NEAR(r.magnitude, 1.0, 1e-9);  // the shifted pair is identical on the overlap
    EXPECT_NEAR(r.slope, 1.0, 1e-9);
  }
  // Beyond K the phase rating is 0.
  const auto far = sampled(0, 1000, [&](double x) { return bump(x - 0.03); });
  EXPECT_EQ(phase_rating(t, far).rating, 0.0);
}

TEST(Iso18571, MagnitudeOfAConstantIsItsRelativeError) {
  // No warping can improve on a constant: eps = 0.2, E_M = (0.5 - 0.2) / 0.5.
  const std::vector<double> t(300, 1.0), c(300, 1.2);
  const MagnitudeResult m = magnitude_rating(t, c);
  EXPECT_NEAR(m.error, 0.2, 1e-12);
  EXPECT_NEAR(m.rating, 0.6, 1e-12);
}

TEST(Iso18571, SmoothedDerivativeIsExactForAQuadraticInside) {
  // Central differences of t^2 are exact (2t); a centred moving average of a linear function
  // returns it unchanged (from sample 5 on, where the 9-point window holds central differences
  // only; the end samples are one-sided).
  const auto x = sampled(0, 100, [](double s) { return s * s; });
  const auto d = smoothed_derivative(x, dt);
  for (int i = 5; i < 95; ++i) EXPECT_NEAR(d[static_cast<std::size_t>(i)], 2 * i * dt, 1e-9) << i;
}

TEST(Iso18571, IdenticalCurvesRateOneAndGradesFollowTheScale) {
  const auto t = sampled(0, 500, [](double x) { return std::sin(30 * x) + 0.2 * x; });
  const Iso18571Rating r = rate_iso18571(t, t, dt);
  EXPECT_DOUBLE_EQ(r.overall, 1.0);
  EXPECT_EQ(iso18571_grade(0.95), "excellent");
  EXPECT_EQ(iso18571_grade(0.94), "good");
  EXPECT_EQ(iso18571_grade(0.80), "fair");
  EXPECT_EQ(iso18571_grade(0.58), "poor");
  EXPECT_THROW(rate_iso18571(t, std::vector<double>(10, 0.0), dt), std::invalid_argument);
}

}  // namespace
}  // namespace seatsim
