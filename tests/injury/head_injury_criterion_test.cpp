// HIC against the closed forms of criteria.md §1.4 / §9 and a brute-force O(n^2) search.
#include "injury/head_injury_criterion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pulses.hpp"

namespace seatsim {
namespace head_injury_criterion_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace head_injury_criterion_test;
namespace head_injury_criterion_test {

constexpr double kDt = 5e-5;  // 20 kHz criteria rate

// Rectangle A x T: the optimum window is the whole pulse, HIC = A^2.5 min(T, W) (criteria.md
// §1.4 [C]): 100 g x 10 ms -> 1000; 100 g x 20 ms -> HIC15 1500, HIC36 2000.
TEST(Hic, RectanglePulseGivesA25TimesShorterOfPulseAndWindow) {
  double t0 = 0;
  const auto a10 = test::rectangle(100.0, 0.010, kDt, 0.02, &t0);
  EXPECT_NEAR(compute_hic(a10, kDt, t0, 0.015).value, 1000.0, 1e-6);
  EXPECT_NEAR(compute_hic(a10, kDt, t0, 0.036).value, 1000.0, 1e-6);
  const HicResult h = compute_hic(a10, kDt, t0, 0.036);
  EXPECT_NEAR(h.t1_s, 0.0, 1e-9);
  EXPECT_NEAR(h.t2_s, 0.010, 1e-9);
  const auto a20 = test::rectangle(100.0, 0.020, kDt, 0.02, &t0);
  EXPECT_NEAR(compute_hic(a20, kDt, t0, 0.015).value, 1500.0, 1e-6);
  EXPECT_NEAR(compute_hic(a20, kDt, t0, 0.036).value, 2000.0, 1e-6);
  EXPECT_NEAR(compute_hic(a20, kDt, t0, kUnlimitedWindow).value, 2000.0, 1e-6);
}

// Half-sine A sin(pi t/T): optimum centred, dt* = 0.670230 T from tan u = 5u/3, HIC =
// 0.414646 A^2.5 T (criteria.md §1.4): 100 g, 10 ms -> 414.65, t1 = 1.649 ms, t2 = 8.351 ms.
// The optimum (6.70 ms) is shorter than either window: a full-window shortcut would give ~176.
TEST(Hic, HalfSineOptimumIsInteriorWindow) {
  double t0 = 0;
  const auto a = test::half_sine(100.0, 0.010, kDt, 0.05, &t0);
  for (double w : {0.015, 0.036, kUnlimitedWindow}) {
    const HicResult h = compute_hic(a, kDt, t0, w);
    EXPECT_NEAR(h.value, 414.646, 414.646 * 2e-4);
    EXPECT_NEAR(h.t1_s, 0.001649, 1e-4);
    EXPECT_NEAR(h.t2_s, 0.008351, 1e-4);
  }
}

// Half-sine 50 g, 40 ms: optimum 26.81 ms > 15 ms, so HIC15 = A^2.5 T (2/pi) sin^2.5 u / u^1.5,
// u = pi W/(2T) -> 229.08; HIC36 unconstrained 0.414646 A^2.5 T = 293.20 (criteria.md §1.4).
TEST(Hic, HalfSineWindowLimited) {
  double t0 = 0;
  const auto a = test::half_sine(50.0, 0.040, kDt, 0.05, &t0);
  EXPECT_NEAR(compute_hic(a, kDt, t0, 0.015).value, 229.08, 229.08 * 2e-4);
  EXPECT_NEAR(compute_hic(a, kDt, t0, 0.036).value, 293.20, 293.20 * 2e-4);
}

// Haversine: 0.302939 A^2.5 T (window 0.507592 T); symmetric triangle: (4/7)(5/7)^2.5 A^2.5 T
// (window 4T/7) (criteria.md §1.4 derivations).
TEST(Hic, HaversineAndTriangleClosedForms) {
  double t0 = 0;
  const HicResult hv = compute_hic(test::haversine(100.0, 0.010, kDt, 0.02, &t0), kDt, t0, 0.036);
  EXPECT_NEAR(hv.value, 302.939, 302.939 * 2e-4);
  EXPECT_NEAR(hv.t2_s - hv.t1_s, 0.507592 * 0.010, 1.01 * kDt);
  const HicResult ht = compute_hic(test::triangle(100.0, 0.010, kDt, 0.02, &t0), kDt, t0, 0.036);
  EXPECT_NEAR(ht.value, 246.401, 246.401 * 2e-4);
  EXPECT_NEAR(ht.t2_s - ht.t1_s, 4.0 * 0.010 / 7.0, 1.01 * kDt);
}

// AC 20-146 App. 1 worked example: t2 - t1 = 24 ms at a mean of 61 g -> 0.024 x 61^2.5 = 697.5
// (criteria.md §1.2 [V]+[C]; test 694 / analysis 706 reported).
TEST(Hic, Ac20146WorkedExample) {
  double t0 = 0;
  const auto a = test::rectangle(61.0, 0.024, kDt, 0.02, &t0);
  EXPECT_NEAR(compute_hic(a, kDt, t0, kUnlimitedWindow).value, 0.024 * std::pow(61.0, 2.5), 1e-6);
}

// Independent answer: every pair, integral summed directly from the samples, pow() per pair.
HicResult brute_force(const std::vector<double>& a, double dt, double t0, double w,
                      std::size_t lo, std::size_t hi) {
  HicResult best;
  best.t1_s = best.t2_s = t0 + static_cast<double>(lo) * dt;
  for (std::size_t i = lo; i <= hi; ++i) {
    double integral = 0.0;
    for (std::size_t j = i + 1; j <= hi; ++j) {
      integral += 0.5 * dt * (a[j - 1] + a[j]);
      const double span = static_cast<double>(j - i) * dt;
      if (span > w + 1e-12) break;
      if (integral <= 0.0) continue;
      const double hic = span * std::pow(integral / span, 2.5);
      if (hic > best.value) {
        best.value = hic;
        best.t1_s = t0 + static_cast<double>(i) * dt;
        best.t2_s = t0 + static_cast<double>(j) * dt;
      }
    }
  }
  return best;
}

// The pruned search must return exactly what trying every pair returns, on rough random records
// with negative excursions (several pulses, noise), for 15 ms, 36 ms and unlimited windows.
TEST(Hic, PrunedSearchAgreesWithBruteForce) {
  std::mt19937 rng(20261213);
  std::normal_distribution<double> noise(0.0, 8.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 8; ++trial) {
    const std::size_t n = 1200 + static_cast<std::size_t>(trial) * 37;
    std::vector<double> a(n, 0.0);
    for (int p = 0; p < 3; ++p) {
      const double c = u(rng) * static_cast<double>(n), width = 20 + 200 * u(rng);
      const double amp = 20 + 120 * u(rng);
      for (std::size_t k = 0; k < n; ++k) {
        const double x = (static_cast<double>(k) - c) / width;
        a[k] += amp * std::exp(-x * x);
      }
    }
    for (double& v : a) v += noise(rng);
    for (double w : {0.015, 0.036, kUnlimitedWindow}) {
      const HicResult fast = compute_hic(a, kDt, 0.1, w);
      const HicResult slow = brute_force(a, kDt, 0.1, w, 0, n - 1);
      EXPECT_NEAR(fast.value, slow.value, 1e-9 * slow.value) << "trial " << trial << " w " << w;
      EXPECT_NEAR(fast.t1_s, slow.t1_s, 1e-12);
      EXPECT_NEAR(fast.t2_s, slow.t2_s, 1e-12);
    }
    // A sub-range (head-contact interval).
    const HicResult fast = compute_hic(a, kDt, 0.1, 0.05, n / 5, 4 * n / 5);
    const HicResult slow = brute_force(a, kDt, 0.1, 0.05, n / 5, 4 * n / 5);
    EXPECT_NEAR(fast.value, slow.value, 1e-9 * slow.value);
  }
}

// Head-contact HIC looks only inside [t_a, t_b]; the 23/27/29.562 rule caps t2 - t1 at 0.05 s:
// a 100 g x 60 ms rectangle gives 100^2.5 x 0.05 = 5000 there, 100^2.5 x 0.06 = 6000 without.
TEST(Hic, ContactIntervalAndRotorcraftWindow) {
  double t0 = 0;
  std::vector<double> a = test::rectangle(100.0, 0.060, kDt, 0.05, &t0);
  EXPECT_NEAR(compute_hic_in_interval(a, kDt, t0, 0.05, -0.01, 0.07).value, 5000.0, 1e-6);
  EXPECT_NEAR(compute_hic_in_interval(a, kDt, t0, kUnlimitedWindow, -0.01, 0.07).value, 6000.0,
              1e-6);
  // Only the first 20 ms of the plateau are inside the contact interval.
  EXPECT_NEAR(compute_hic_in_interval(a, kDt, t0, kUnlimitedWindow, 0.0, 0.020).value,
              std::pow(100.0, 2.5) * 0.020, 1e-6);
  EXPECT_EQ(compute_hic_in_interval(a, kDt, t0, 0.05, 0.2, 0.3).value, 0.0);
}

TEST(Hic, NonPositiveRecordGivesZero) {
  const std::vector<double> a(500, -3.0);
  EXPECT_EQ(compute_hic(a, kDt, 0.0, 0.036).value, 0.0);
}

}  // namespace
}  // namespace seatsim
