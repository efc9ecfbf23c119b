// Gadd SI against the closed forms of criteria.md §2.
#include "injury/severity_index.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "injury/head_injury_criterion.hpp"
#include "pulses.hpp"

namespace seatsim {
namespace severity_index_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace severity_index_test;
namespace severity_index_test {

// SI = \int a^2.5 dt: rectangle A^2.5 T; half-sine Gamma(1.75)/(sqrt(pi) Gamma(2.25)) A^2.5 T =
// 0.457656 A^2.5 T; haversine 16/(15 pi) A^2.5 T; triangle A^2.5 T / 3.5 (criteria.md §2 [C]).
// Sampled at 1 MHz so that the trapezoid error (~dt/T for the rectangle's edges) is < 1e-4.
TEST(SeverityIndex, ClosedFormsOfStandardPulses) {
  const double dt = 1e-6, A = 100.0, T = 0.010, a25t = std::pow(A, 2.5) * T;
  double t0 = 0;
  EXPECT_NEAR(compute_severity_index(test::rectangle(A, T, dt, 0.001, &t0), dt, t0), a25t,
              a25t * 2e-4);
  EXPECT_NEAR(compute_severity_index(test::half_sine(A, T, dt, 0.001, &t0), dt, t0),
              0.457656 * a25t, a25t * 1e-5);
  EXPECT_NEAR(compute_severity_index(test::haversine(A, T, dt, 0.001, &t0), dt, t0),
              16.0 / (15.0 * kPi) * a25t, a25t * 1e-5);
  EXPECT_NEAR(compute_severity_index(test::triangle(A, T, dt, 0.001, &t0), dt, t0), a25t / 3.5,
              a25t * 1e-5);
}

// si_until: a rectangle integrated to its mid-point gives half; sign does not matter (|a|).
TEST(SeverityIndex, IntegratesUpToGivenTimeAndUsesMagnitude) {
  const double dt = 5e-5;
  double t0 = 0;
  auto a = test::rectangle(-100.0, 0.010, dt, 0.0, &t0);
  EXPECT_NEAR(compute_severity_index(a, dt, t0, 0.005), 500.0, 1e-9);
  EXPECT_NEAR(compute_severity_index(a, dt, t0, 0.005 + dt / 2), 500.0 + 1e5 * dt / 2, 1e-9);
  EXPECT_NEAR(compute_severity_index(a, dt, t0), 1000.0, 1e-9);
}

// Power-mean inequality: HIC <= SI for any non-negative record (criteria.md §2 [C]).
TEST(SeverityIndex, BoundsHicFromAbove) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 150.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> a(800);
    for (double& v : a) v = u(rng);
    const double si = compute_severity_index(a, 5e-5, 0.0);
    EXPECT_LE(compute_hic(a, 5e-5, 0.0, kUnlimitedWindow).value, si);
  }
}

}  // namespace
}  // namespace seatsim
