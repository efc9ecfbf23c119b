// static_force with the committed state's branch resolved once (resolve_static_force, the belts'
// capstan search's form) against static_force of the state itself, bit for bit, along random
// deflection histories through every branch of Fig. 4, at trial deflections below, at, one ulp
// either side of and above the committed one, at the curve's points and at and below zero.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "../same_bits.hpp"
#include "contact/force_deflection.hpp"
#include "random_histories.hpp"

namespace seatsim {

TEST(ForceDeflectionBranch, ResolvedStaticForceEqualsStaticForceBitForBit) {
  using test::same_bits;
  const std::array<ForceDeflectionCurve, 4> curves = {
      ForceDeflectionCurve{{0.010, 0.050, 0.065}, {200.0, 1200.0, 10000.0}, 0.1},   // convex cushion
      ForceDeflectionCurve{{0.01, 0.02, 0.04}, {1000.0, 1500.0, 2000.0}, 0.0},      // concave pad
      ForceDeflectionCurve{{0.002, 0.005, 0.010}, {200.0, 1000.0, 10000.0}, 0.0},   // floor
      ForceDeflectionCurve{{0.02, 0.05, 0.08}, {2000.0, 6500.0, 6500.0}, 0.2}};     // webbing, flat end
  int checked = 0;
  const auto branch_seen = test::for_random_histories(
      curves, 12, [&](const ForceDeflectionCurve& c, const ForceDeflectionState& s, double, const auto& probe) {
        const StaticForceBranch b = resolve_static_force(c, s);
        const double dc = s.deflection;
        for (double x : {dc, std::nextafter(dc, -1.0), std::nextafter(dc, 1.0), 0.999 * dc, 1.001 * dc, 0.0, -0.0,
                         -1e-3, c.deflection[0], c.deflection[1], c.deflection[2], s.curve_deflection,
                         s.reload_deflection, probe(), probe()}) {
          const double got = static_force(c, b, x), want = static_force(c, s, x);
          ASSERT_TRUE(same_bits(got, want)) << "branch " << static_cast<int>(s.branch) << " at " << x << ": " << got
                                            << " vs " << want;
          ++checked;
        }
      });
  EXPECT_EQ(checked, 4 * 40 * 200 * 15);
  for (int n : branch_seen) EXPECT_GT(n, 100);  // every branch exercised
}

}  // namespace seatsim
