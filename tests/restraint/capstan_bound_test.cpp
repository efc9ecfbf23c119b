// The capstan test's exp-free shortcut (restraint_system.cpp): capstan_ratio_lower_bound(x) must
// never exceed libm's exp(x) for x = mu theta >= 0, or a belt at its friction limit would be
// taken as held when the exact test says it slides. Independent answer: std::exp itself, over
// the whole range a belt can see (mu up to 1, wrap angles up to 2 pi, and far beyond).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "restraint/restraint_system.hpp"

namespace seatsim {
namespace capstan_bound_test {

TEST(CapstanBound, NeverAboveLibmExpForAnyNonNegativeArgument) {
  long checked = 0;
  auto check = [&](double x) {
    ASSERT_LE(capstan_ratio_lower_bound(x), std::exp(x)) << "x = " << x;
    ++checked;
  };
  // Zero, the smallest numbers, and every power of two from 2^-1074 to 2^9 with its neighbours:
  // where 1 + x rounds to 1 and the margin alone keeps the bound below.
  check(0.0);
  for (double x = std::numeric_limits<double>::denorm_min(); x < 1000.0; x *= 2.0) {
    check(x);
    check(std::nextafter(x, 0.0));
    check(std::nextafter(x, 1e300));
  }
  // Dense: the belts' range, mu theta in [0, 2 pi] (mu <= 1), then to 50, step 1e-5 and 1e-3.
  for (int i = 0; i <= 628319; ++i) check(i * 1e-5);
  for (int i = 0; i <= 50000; ++i) check(i * 1e-3);
  // Random bit patterns of doubles in [0, 700] (exp stays finite there).
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 700.0);
  for (int i = 0; i < 200000; ++i) check(u(rng));
  EXPECT_GT(checked, 880000);
}

TEST(CapstanBound, IsCloseToExpWhereBeltsHold) {
  // A bound far below e^x would only cost speed (exp called more often), not results; it is the
  // 2nd-order Taylor sum, so within x^3/6 of e^x for small x.
  for (double x : {1e-6, 1e-3, 0.1, 0.3}) {
    const double e = std::exp(x);
    EXPECT_LE(e - capstan_ratio_lower_bound(x), x * x * x / 6.0 * e + 4e-15 * e) << "x = " << x;
  }
}

}  // namespace capstan_bound_test
}  // namespace seatsim
