// The trigonometry-free belt wrap (docs/restraint.md §2 "speed"): its fast atan2 and small-angle
// sin/cos against libm, and the algebraic lift-off and application points against the
// parameters' cos/sin by libm, over many random strands.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "restraint/belt_wrap.hpp"

namespace seatsim {
namespace belt_wrap_speed_test {

// Strand ends around a randomly placed, turned ellipsoid of torso-like size and aspect (semi-axes
// 0.1-0.23 m, as the torso ellipsoids of data.md §4: 0.11-0.23 m); `spread` sets how far out the ends lie (some inside the body for small values).
struct RandomStrand {
  BeltEllipsoid e;
  RestraintBodyMotion body;
  Vec3 p, q, c;
};

RandomStrand random_strand(std::mt19937_64& g, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomStrand s;
  s.e.semi_axes = Vec3(0.1 + 0.13 * std::abs(u(g)), 0.1 + 0.13 * std::abs(u(g)), 0.1 + 0.13 * std::abs(u(g)));
  s.e.center = 0.02 * Vec3(u(g), u(g), u(g));
  s.body.position = 0.1 * Vec3(u(g), u(g), u(g));
  s.body.rotation = Eigen::Quaterniond(Eigen::Vector4d(u(g), u(g), u(g), u(g)).normalized()).toRotationMatrix();
  s.p = s.body.position + spread * Vec3(u(g), u(g), u(g));
  s.q = s.body.position + spread * Vec3(u(g), u(g), u(g));
  s.c = s.body.position + 0.3 * Vec3(u(g), u(g), u(g));
  return s;
}

TEST(BeltWrapSpeed, FastAtan2AgreesWithLibmToTwoUlp) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double y = u(g) * std::pow(10.0, 3.0 * u(g)), x = u(g) * std::pow(10.0, 3.0 * u(g));
    const double r = std::atan2(y, x);
    worst = std::max(worst, std::abs(belt_atan2(y, x) - r) / std::abs(r));
  }
  EXPECT_LT(worst, 2.0 * 2.23e-16);
  // Axes, the reduction boundaries (t = 0.66, t = 1) and the signed zeros.
  for (double y : {0.0, -0.0, 1.0, -1.0, 0.66, -0.66, 1e-300})
    for (double x : {0.0, -0.0, 1.0, -1.0, 0.66, -1e-300}) {
      const double r = std::atan2(y, x);
      EXPECT_NEAR(belt_atan2(y, x), r, 4.5e-16 * std::abs(r)) << y << " " << x;
      EXPECT_EQ(std::signbit(belt_atan2(y, x)), std::signbit(r)) << y << " " << x;
    }
}

TEST(BeltWrapSpeed, SmallAngleSinCosAgreeWithLibmOnTheArcRulesRange) {
  double worst_s = 0.0, worst_c = 0.0;
  for (int k = -20000; k <= 20000; ++k) {
    const double x = kPi / 8.0 * k / 20000.0;
    double s = 0.0, c = 0.0;
    belt_small_angle_sincos(x, &s, &c);
    if (k != 0) worst_s = std::max(worst_s, std::abs(s - std::sin(x)) / std::abs(std::sin(x)));
    worst_c = std::max(worst_c, std::abs(c - std::cos(x)));
  }
  EXPECT_LT(worst_s, 2.0 * 2.23e-16);
  EXPECT_LT(worst_c, 2.0 * 2.23e-16);
}

TEST(BeltWrapSpeed, AlgebraicPointsMatchTheirParametersAndTheArcLength) {
  // Second method: the parameters psi_p, psi_q, psi_application through libm cos/sin
  // (belt_arc_point(path, psi)) give the same points as the algebraic construction, and the path
  // length is the straight parts plus a polyline of the arc from psi_p to psi_q by libm cos/sin
  // (a 2 pi branch slip in a psi would show here as a whole turn of arc).
  std::mt19937_64 g(5);
  int wrapped = 0;
  for (int k = 0; k < 2000; ++k) {
    const RandomStrand s = random_strand(g, k % 2 == 0 ? 0.7 : 0.3);
    const BeltPath path = wrap_belt(s.e, s.body, s.p, s.q, s.c);
    if (!path.wrapped) continue;
    ++wrapped;
    ASSERT_GT(path.psi_q, path.psi_p);
    ASSERT_LT(path.psi_q - path.psi_p, 2.0 * kPi);
    EXPECT_NEAR((belt_arc_point(path, path.psi_p) - path.lift_p).norm(), 0.0, 1e-12);
    EXPECT_NEAR((belt_arc_point(path, path.psi_q) - path.lift_q).norm(), 0.0, 1e-12);
    EXPECT_NEAR((belt_arc_point(path, path.psi_application) - path.application_point).norm(), 0.0, 1e-12);
    EXPECT_NEAR(std::cos(path.psi_application), path.cos_application, 1e-12);
    EXPECT_NEAR(std::sin(path.psi_application), path.sin_application, 1e-12);
    const Vec3 f = 2.5 * path.dir_p + path.dir_q;  // unequal tensions (friction)
    const BeltArcParameter a = belt_application(path, f);
    EXPECT_NEAR((belt_arc_point(path, a) - belt_arc_point(path, a.psi)).norm(), 0.0, 1e-12);
    EXPECT_EQ(a.psi, belt_application_parameter(path, f));
    // Polylines of N and 2N chords, Richardson-extrapolated (chord error ~ N^-2): ~1e-12 m.
    auto polyline = [&](int n) {
      double arc = 0.0;
      Vec3 prev = belt_arc_point(path, path.psi_p);
      for (int i = 1; i <= n; ++i) {
        const Vec3 x = belt_arc_point(path, path.psi_p + (path.psi_q - path.psi_p) * i / n);
        arc += (x - prev).norm();
        prev = x;
      }
      return arc;
    };
    const double arc = (4.0 * polyline(2000) - polyline(1000)) / 3.0;
    // Tolerance: the 4-point Gauss rule on quarter-turn panels itself (the same before the
    // trigonometry-free rewrite) is within ~1.2e-7 relative on these cut ellipses, not the 1e-9
    // its comment gives for the cases it was checked on.
    EXPECT_NEAR(path.length, path.straight_p + arc + path.straight_q, 3e-7 * path.length) << k;
  }
  EXPECT_GT(wrapped, 500);
}

}  // namespace belt_wrap_speed_test
}  // namespace seatsim
