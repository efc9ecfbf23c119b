// Fig. 4 force-deflection element: every branch and transition against values computed by hand
// from the piecewise-linear curve, the quartic F = Fu (d/du)^4 (data.md §5.2) and Eq. (3).
#include "contact/force_deflection.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace seatsim {
namespace force_deflection_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace force_deflection_test;
namespace force_deflection_test {

// data.md §5.2 default bottom cushion: convex (slopes 20, 25, 586.7 kN/m).
ForceDeflectionCurve convex_cushion() { return {{0.010, 0.050, 0.065}, {200.0, 1200.0, 10000.0}, 0.0}; }
// A softening (concave) curve, slopes 100, 50, 25 kN/m: the reload line stays below it.
ForceDeflectionCurve concave_pad() { return {{0.01, 0.02, 0.04}, {1000.0, 1500.0, 2000.0}, 0.0}; }

void commit_path(const ForceDeflectionCurve& c, ForceDeflectionState& s, std::initializer_list<double> path) {
  for (double d : path) commit_deflection(c, s, d);
}

TEST(ForceDeflection, LoadingFollowsThreeSegmentCurve) {
  const auto c = convex_cushion();
  ForceDeflectionState s;
  // Hand values: 200*0.005/0.01; 200 + 1000*(0.02/0.04); 1200 + 8800*(0.01/0.015).
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.005), 100.0);
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.030), 700.0);
  EXPECT_NEAR(static_force(c, s, 0.060), 7066.666666667, 1e-6);
  EXPECT_DOUBLE_EQ(static_force(c, s, -0.01), 0.0);
}

TEST(ForceDeflection, LoadingBeyondPoint3ContinuesLastSlope) {
  const auto c = convex_cushion();
  ForceDeflectionState s;
  commit_path(c, s, {0.02, 0.05, 0.065});
  // 10000 + 8800/0.015 * 0.005 = 12933.33 N.
  EXPECT_NEAR(static_force(c, s, 0.070), 12933.333333333, 1e-6);
  commit_deflection(c, s, 0.070);
  EXPECT_EQ(s.branch, FdBranch::loading);
  EXPECT_DOUBLE_EQ(s.max_deflection, 0.070);
}

TEST(ForceDeflection, UnloadingBelowPoint2IsElastic) {
  const auto c = convex_cushion();
  ForceDeflectionState s;
  commit_path(c, s, {0.02, 0.04});
  // Point 2 not reached: unloading runs down the loading curve, L(0.02) = 450 N.
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.02), 450.0);
  commit_deflection(c, s, 0.02);
  EXPECT_EQ(s.branch, FdBranch::loading);
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.04), 950.0);
}

TEST(ForceDeflection, UnloadingBeyondPoint2FollowsFourthOrderCurve) {
  const auto c = convex_cushion();
  ForceDeflectionState s;
  commit_path(c, s, {0.03, 0.06});
  // Fu = 7066.667 N at du = 0.06; at 0.03: Fu / 16 = 441.667 N (below L(0.03) = 700 N).
  EXPECT_NEAR(static_force(c, s, 0.03), 7066.666666667 / 16.0, 1e-6);
  commit_deflection(c, s, 0.045);
  EXPECT_EQ(s.branch, FdBranch::unloading);
  EXPECT_DOUBLE_EQ(s.unload_deflection, 0.06);
  EXPECT_NEAR(s.unload_force, 7066.666666667, 1e-6);
  EXPECT_NEAR(static_force(c, s, 0.03), 7066.666666667 / 16.0, 1e-6);
}

TEST(ForceDeflection, UnloadingNeverExceedsLoadingCurve) {
  const auto c = convex_cushion();
  ForceDeflectionState s;
  commit_path(c, s, {0.03, 0.055});
  // Quartic 4133.33*(54/55)^4 = 3841.1 N lies above L(0.054) = 1200 + 8800*0.004/0.015 = 3546.67 N:
  // the element follows the loading curve there (else the loop would create energy).
  EXPECT_NEAR(static_force(c, s, 0.054), 3546.666666667, 1e-6);
  // Far below, the quartic is the lower one again: at d = du/2 = 0.0275, Fu/16 = 258.3 N < L = 637.5 N.
  EXPECT_NEAR(static_force(c, s, 0.0275), 4133.333333333 / 16.0, 1e-6);
}

TEST(ForceDeflection, ReloadAfterFullUnloadFollowsLoadingCurve) {
  const auto c = convex_cushion();
  ForceDeflectionState s;
  commit_path(c, s, {0.03, 0.06, 0.03, 0.0});
  EXPECT_EQ(s.branch, FdBranch::loading);
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.03), 700.0);
  commit_deflection(c, s, 0.03);
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.04), 950.0);
  EXPECT_DOUBLE_EQ(s.max_deflection, 0.06);  // the record of the largest deflection survives
}

TEST(ForceDeflection, ReloadFromPartialUnloadFollowsLineToUnloadPoint) {
  const auto c = concave_pad();
  ForceDeflectionState s;
  commit_path(c, s, {0.02, 0.04, 0.02});
  // Unloaded from (0.04, 2000) to 0.02: 2000/16 = 125 N.
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.02), 125.0);
  // Reload line (0.02, 125) -> (0.04, 2000): at 0.03, 125 + 1875/2 = 1062.5 N (L(0.03) = 1750 N).
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.03), 1062.5);
  commit_deflection(c, s, 0.03);
  EXPECT_EQ(s.branch, FdBranch::reloading);
  EXPECT_DOUBLE_EQ(s.reload_deflection, 0.02);
  EXPECT_DOUBLE_EQ(s.reload_force, 125.0);
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.035), 125.0 + 1875.0 * 0.75);
  // The line reaches the unloading point, and the loading curve carries on: 2000 + 25000*0.01.
  commit_deflection(c, s, 0.04);
  EXPECT_EQ(s.branch, FdBranch::loading);
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.05), 2250.0);
}

TEST(ForceDeflection, ReloadLineJoinsLoadingCurveWhereTheyIntersect) {
  const auto c = convex_cushion();
  ForceDeflectionState s;
  commit_path(c, s, {0.03, 0.06, 0.03});
  // Line (0.03, 441.667) -> (0.06, 7066.667) crosses L(d) = 200 + 25000 (d - 0.01) at
  // d* = (6625 - 50 - 441.667)/195833.33 = 0.0313191 m.
  const double fu = 7066.666666667;
  const double line_0313 = fu / 16.0 + (fu - fu / 16.0) / 0.03 * 0.0013;
  EXPECT_NEAR(static_force(c, s, 0.0313), line_0313, 1e-6);
  EXPECT_LT(static_force(c, s, 0.0313), 200.0 + 25000.0 * 0.0213);
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.032), 750.0);  // on the loading curve past d*
  commit_deflection(c, s, 0.032);
  EXPECT_EQ(s.branch, FdBranch::loading);
  // Now on the loading curve below point 2: a decrease is elastic again (Fig. 4 rule).
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.031), 725.0);
}

TEST(ForceDeflection, NestedReloadAimsAtLoadingCurveDeparture) {
  const auto c = concave_pad();
  ForceDeflectionState s;
  commit_path(c, s, {0.02, 0.04, 0.02, 0.03});
  // Partial reload to (0.03, 1062.5) then unload: quartic from there, 1062.5/16 at 0.015.
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.015), 1062.5 / 16.0);
  commit_deflection(c, s, 0.015);
  EXPECT_EQ(s.branch, FdBranch::unloading);
  EXPECT_DOUBLE_EQ(s.unload_deflection, 0.03);
  // Reload again: line from (0.015, 66.40625) to the loading-curve departure (0.04, 2000).
  const double expected = 66.40625 + (2000.0 - 66.40625) / 0.025 * 0.02;
  EXPECT_DOUBLE_EQ(static_force(c, s, 0.035), expected);
}

TEST(ForceDeflection, RateFactorScalesStaticForce) {
  auto c = convex_cushion();
  c.rate_coefficient = 0.5;  // s/m
  ForceDeflectionState s;
  // Eq. (3): 700 N * (1 + 0.5 * 2) = 1400 N.
  EXPECT_DOUBLE_EQ(contact_force(c, s, 0.03, 2.0), 1400.0);
  EXPECT_DOUBLE_EQ(contact_force(c, s, 0.03, -1.0), 350.0);
}

TEST(ForceDeflection, ForceNeverNegative) {
  auto c = convex_cushion();
  c.rate_coefficient = 0.5;
  ForceDeflectionState s;
  // 1 + 0.5 * (-3) < 0: a cushion cannot pull.
  EXPECT_DOUBLE_EQ(contact_force(c, s, 0.03, -3.0), 0.0);
  EXPECT_DOUBLE_EQ(contact_force(c, s, -0.01, 1.0), 0.0);
}

TEST(ForceDeflection, ForceIsContinuousAtEveryReversal) {
  // A second method: the force just either side of the committed point must agree, so an
  // integrator evaluating trial states on both sides never sees a jump.
  const auto c = concave_pad();
  ForceDeflectionState s;
  for (double d : {0.015, 0.035, 0.025, 0.03, 0.012, 0.038, 0.05}) {
    commit_deflection(c, s, d);
    const double eps = 1e-9;
    EXPECT_NEAR(static_force(c, s, d + eps), static_force(c, s, d - eps), 1e-3) << "at d = " << d;
  }
}

TEST(ForceDeflection, CheckRejectsUnorderedCurve) {
  EXPECT_NO_THROW(check_force_deflection_curve(convex_cushion(), "cushion"));
  EXPECT_THROW(check_force_deflection_curve({{0.02, 0.01, 0.03}, {1, 2, 3}, 0.0}, "pan"), std::invalid_argument);
  EXPECT_THROW(check_force_deflection_curve({{0.01, 0.02, 0.03}, {3, 2, 1}, 0.0}, "pan"), std::invalid_argument);
  EXPECT_THROW(check_force_deflection_curve({{0.01, 0.02, 0.03}, {1, 2, 3}, -1.0}, "pan"), std::invalid_argument);
}

}  // namespace
}  // namespace seatsim
