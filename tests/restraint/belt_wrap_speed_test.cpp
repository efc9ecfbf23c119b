// The trigonometry-free belt wrap (docs/restraint.md §2 "speed"): its fast atan2 and small-angle
// sin/cos against libm, and the algebraic lift-off and application points against the
// parameters' cos/sin by libm, over many random strands.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "../sanitizer_share.hpp"
#include "restraint/belt_wrap.hpp"
#include "restraint/belt_wrap_lanes.hpp"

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

// belt_atan2_pair replaces the wrap's scalar belt_atan2 calls two at a time: each lane must be
// belt_atan2's result bit for bit (and so std::atan2's where belt_atan2 defers to it: both zero,
// infinite, NaN), whatever the other lane holds. Independent answer: the scalar function.
std::uint64_t atan2_bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expect_pair_matches_scalar(double y0, double x0, double y1, double x1) {
  const std::array<double, 2> a = belt_atan2_pair(y0, x0, y1, x1);
  ASSERT_EQ(atan2_bits(a[0]), atan2_bits(belt_atan2(y0, x0))) << y0 << " " << x0 << " | " << y1 << " " << x1;
  ASSERT_EQ(atan2_bits(a[1]), atan2_bits(belt_atan2(y1, x1))) << y0 << " " << x0 << " | " << y1 << " " << x1;
}

TEST(BeltWrapSpeed, PairedAtan2IsTheScalarOneLaneByLane) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kMin = std::numeric_limits<double>::min();         // smallest normal
  constexpr double kDen = std::numeric_limits<double>::denorm_min();  // smallest subnormal
  constexpr double kMax = std::numeric_limits<double>::max();
  // Signed zeros, infinities, NaN (both signs), subnormals, the normal range's ends, the
  // reduction boundaries (t = 0.66 and t = 1: |y| = |x|) and ordinary values, each with both signs.
  std::vector<double> v;
  for (double a : {0.0, kInf, kNaN, kDen, 1e-310, kMin, 0.66, 1.0, 1.5, 1e300, kMax, 3.0e-8})
    for (double sg : {1.0, -1.0}) v.push_back(std::copysign(a, sg));
  std::vector<std::array<double, 2>> args;  // (y, x)
  for (double y : v)
    for (double x : v) args.push_back({y, x});
  // Every special argument pair beside every other in the other lane.
  for (const auto& a : args)
    for (const auto& b : args) expect_pair_matches_scalar(a[0], a[1], b[0], b[1]);
  // The zeros' conventions themselves (atan2(+-0, -0) = +-pi, atan2(+-0, +0) = +-0) via libm.
  for (double y : {0.0, -0.0})
    for (double x : {0.0, -0.0}) {
      const std::array<double, 2> a = belt_atan2_pair(y, x, 1.0, 1.0);
      EXPECT_EQ(atan2_bits(a[0]), atan2_bits(std::atan2(y, x))) << y << " " << x;
    }
  // Dense random sample: arbitrary bit patterns (every exponent, subnormals, infinities, NaNs) and
  // the wrap's range (magnitudes 1e-3..1e3, both signs), the two lanes drawn independently.
  std::mt19937_64 g(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 400000; ++k) {
    const double y0 = std::bit_cast<double>(g()), x0 = std::bit_cast<double>(g());
    const double y1 = u(g) * std::pow(10.0, 3.0 * u(g)), x1 = u(g) * std::pow(10.0, 3.0 * u(g));
    expect_pair_matches_scalar(y0, x0, y1, x1);
    expect_pair_matches_scalar(y1, x1, y0, x0);
    expect_pair_matches_scalar(x1, y1, x0, y0);
  }
  // Near-equal arguments (t just either side of 1 and of 0.66).
  for (int k = 0; k < 100000; ++k) {
    const double x = u(g) * std::pow(10.0, 3.0 * u(g));
    const double y0 = std::nextafter(x, 2.0 * x), y1 = 0.66 * x * (1.0 + 1e-15 * u(g));
    expect_pair_matches_scalar(y0, x, -y1, x);
  }
}

// wrap_belt_pair (the lap halves in one two-lane pass) against wrap_belt strand by strand: every
// field bit for bit, over random strand pairs on a shared ellipsoid and body motion, with ends
// far out, near and inside the body (so one strand or both straight, ends projected onto the
// surface), each with and without its application geometry. Independent answer: the scalar wrap.
void expect_same_path(const BeltPath& a, const BeltPath& b, const std::string& what) {
  const auto same = [&](double x, double y, const char* name) {
    EXPECT_EQ(atan2_bits(x), atan2_bits(y)) << what << " " << name << ": " << x << " vs " << y;
  };
  const auto same3 = [&](const Vec3& x, const Vec3& y, const char* name) {
    for (int i = 0; i < 3; ++i) same(x[i], y[i], name);
  };
  EXPECT_EQ(a.wrapped, b.wrapped) << what;
  same(a.length, b.length, "length");
  same(a.length_p, b.length_p, "length_p");
  same(a.straight_p, b.straight_p, "straight_p");
  same(a.straight_q, b.straight_q, "straight_q");
  same(a.wrap_angle, b.wrap_angle, "wrap_angle");
  same3(a.lift_p, b.lift_p, "lift_p");
  same3(a.lift_q, b.lift_q, "lift_q");
  same3(a.dir_p, b.dir_p, "dir_p");
  same3(a.dir_q, b.dir_q, "dir_q");
  same3(a.application_point, b.application_point, "application_point");
  same3(a.normal, b.normal, "normal");
  same3(a.origin, b.origin, "origin");
  same3(a.u, b.u, "u");
  same3(a.v, b.v, "v");
  same(a.rho, b.rho, "rho");
  same3(a.cut_center, b.cut_center, "cut_center");
  same3(a.cut_u, b.cut_u, "cut_u");
  same3(a.cut_v, b.cut_v, "cut_v");
  same(a.psi_p, b.psi_p, "psi_p");
  same(a.psi_q, b.psi_q, "psi_q");
  same(a.psi_application, b.psi_application, "psi_application");
  same(a.cos_p, b.cos_p, "cos_p");
  same(a.sin_p, b.sin_p, "sin_p");
  same(a.cos_q, b.cos_q, "cos_q");
  same(a.sin_q, b.sin_q, "sin_q");
  same(a.cos_application, b.cos_application, "cos_application");
  same(a.sin_application, b.sin_application, "sin_application");
}

TEST(BeltWrapSpeed, PairedWrapIsTheScalarWrapStrandByStrand) {
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int both_wrapped = 0, one_straight = 0;
  for (long k = 0; k < test::sanitizer_share(20000); ++k) {
    const double spread = k % 4 == 0 ? 0.15 : k % 4 == 1 ? 0.3 : k % 4 == 2 ? 0.5 : 2.0;
    const RandomStrand a = random_strand(g, spread);
    RandomStrand b = random_strand(g, spread);
    b.e = a.e;  // the shared body
    b.body = a.body;
    if (k % 5 == 0) b.q = a.q;  // the lap halves' common buckle
    const std::array<bool, 2> geometry = {k % 3 != 0, k % 7 != 0};
    const std::array<BeltPath, 2> pair = wrap_belt_pair(a.e, a.body, BeltStrandEnds{&a.p, &a.q, &a.c, geometry[0]},
                                                        BeltStrandEnds{&b.p, &b.q, &b.c, geometry[1]});
    const BeltPath pa = wrap_belt(a.e, a.body, a.p, a.q, a.c, geometry[0]);
    const BeltPath pb = wrap_belt(b.e, b.body, b.p, b.q, b.c, geometry[1]);
    expect_same_path(pair[0], pa, "strand 0 of " + std::to_string(k));
    expect_same_path(pair[1], pb, "strand 1 of " + std::to_string(k));
    if (::testing::Test::HasFailure()) break;
    both_wrapped += pa.wrapped && pb.wrapped;
    one_straight += pa.wrapped != pb.wrapped;
  }
  // Both branches of the pair (the two-lane pass and the fall-back) were exercised.
  EXPECT_GT(both_wrapped, test::sanitizer_share(2000));
  EXPECT_GT(one_straight, test::sanitizer_share(2000));
}

// wrap_belts (every section's wrap in one four-lane pass, each strand over its own ellipsoid and
// body motion) against wrap_belt strand by strand: every field bit for bit, for 1-4 strands over
// two bodies (the lap halves share one, as on the pelvis), ends far out, near and inside the body
// (some strands straight), with and without application geometry; lanes from the count on are
// default paths. Independent answer: the scalar wrap.
TEST(BeltWrapSpeed, FourLaneWrapIsTheScalarWrapStrandByStrand) {
  std::mt19937_64 g(37);
  int wrapped = 0, straight = 0;
  const BeltPath none;
  for (long k = 0; k < test::sanitizer_share(20000); ++k) {
    const double spread = k % 4 == 0 ? 0.15 : k % 4 == 1 ? 0.3 : k % 4 == 2 ? 0.5 : 2.0;
    std::array<RandomStrand, 4> st = {random_strand(g, spread), random_strand(g, spread), random_strand(g, spread),
                                      random_strand(g, spread)};
    if (k % 2 == 0) {  // lanes 0 and 1 on one body, lanes 2 and 3 on another
      st[1].e = st[0].e;
      st[1].body = st[0].body;
      st[3].e = st[2].e;
      st[3].body = st[2].body;
    }
    if (k % 5 == 0) st[1].q = st[2].q = st[0].q;  // a common buckle
    const int count = 1 + k % 4;
    std::array<BeltStrand, 4> strands{};
    for (int i = 0; i < count; ++i)
      strands[i] = BeltStrand{&st[i].e, &st[i].body, &st[i].p, &st[i].q, &st[i].c, (k + i) % 3 != 0};
    const std::array<BeltPath, 4> lanes = wrap_belts(strands, count);
    for (int i = 0; i < 4; ++i) {
      const std::string what = "strand " + std::to_string(i) + " of " + std::to_string(k);
      if (i >= count) {
        expect_same_path(lanes[i], none, what + " (unused lane)");
        continue;
      }
      const BeltPath scalar = wrap_belt(st[i].e, st[i].body, st[i].p, st[i].q, st[i].c, strands[i].application_geometry);
      expect_same_path(lanes[i], scalar, what);
      wrapped += scalar.wrapped;
      straight += !scalar.wrapped;
    }
    if (::testing::Test::HasFailure()) break;
  }
  // Both the four-lane pass and the scalar redo of straight strands were exercised.
  EXPECT_GT(wrapped, test::sanitizer_share(5000));
  EXPECT_GT(straight, test::sanitizer_share(5000));
}

// belt_application4 (wrap_belts' application parameter, its branches as selects) against
// belt_application lane by lane, bit for bit: random wrapped paths and loads (the equal-tension
// resultant, random directions, a zero load: libm's cos and sin; a NaN load), and a path whose
// parameters lie beyond 1e9 turns (libm's round). Independent answer: the scalar function.
TEST(BeltWrapSpeed, FourLaneApplicationParameterIsTheScalarOneLaneByLane) {
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<BeltPath> paths;
  while (paths.size() < 4000) {
    const RandomStrand st = random_strand(g, 0.3 + 0.2 * std::abs(u(g)));
    const BeltPath path = wrap_belt(st.e, st.body, st.p, st.q, st.c);
    if (path.wrapped) paths.push_back(path);
  }
  BeltPath far = paths[0];  // the same arc, its parameters shifted by ~1.6e9 turns
  far.psi_p += 1e10;
  far.psi_q += 1e10;
  const auto same = [](const BeltArcParameter& a, const BeltArcParameter& b, const std::string& what) {
    EXPECT_EQ(atan2_bits(a.psi), atan2_bits(b.psi)) << what << " psi " << a.psi << " vs " << b.psi;
    EXPECT_EQ(atan2_bits(a.c), atan2_bits(b.c)) << what << " cos " << a.c << " vs " << b.c;
    EXPECT_EQ(atan2_bits(a.s), atan2_bits(b.s)) << what << " sin " << a.s << " vs " << b.s;
  };
  int clamped = 0;
  for (std::size_t k = 0; k + 4 <= paths.size(); k += 4) {
    std::array<const BeltPath*, 4> lanes{};
    std::array<Vec3, 4> forces;
    for (int i = 0; i < 4; ++i) {
      const BeltPath& path = paths[k + i];
      lanes[i] = &path;
      const int kind = static_cast<int>((k / 4 + i) % 5);
      forces[i] = kind == 0 ? Vec3(-1000.0 * (path.dir_p + path.dir_q))
                  : kind == 1 ? Vec3(Vec3::Zero())
                  : kind == 2 ? Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0)
                              : Vec3(1000.0 * Vec3(u(g), u(g), u(g)));
    }
    if (k % 16 == 0) lanes[3] = &far;
    const std::array<BeltArcParameter, 4> four = belt_application4(lanes, forces);
    for (int i = 0; i < 4; ++i) {
      const BeltArcParameter one = belt_application(*lanes[i], forces[i]);
      same(four[i], one, "lane " + std::to_string(i) + " of " + std::to_string(k));
      clamped += one.psi == lanes[i]->psi_p || one.psi == lanes[i]->psi_q;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(clamped, 200);  // the clamp to the arc's ends was exercised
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
  for (long k = 0; k < test::sanitizer_share(2000); ++k) {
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
    // Tolerance: the 4-point Gauss rule on quarter-turn panels itself, whose error grows with
    // the cut ellipse's aspect ratio (ArcRuleErrorGrowsWithTheCutEllipsesAspectRatio; up to 2.3
    // here): within ~1.2e-7 of these whole path lengths.
    EXPECT_NEAR(path.length, path.straight_p + arc + path.straight_q, 3e-7 * path.length) << k;
  }
  EXPECT_GT(wrapped, test::sanitizer_share(500));
}

TEST(BeltWrapSpeed, ApplicationPointWithoutAtan2IsTheClampedParametersPoint) {
  // Second method: belt_application's parameter (atan2, wrapped next to the arc and clamped into
  // it by comparing angles) through belt_arc_point, against belt_application_point's clamp by
  // cross products. Random strands, both wrap constructions (wrap_belt_toward gives arcs longer
  // than a half turn too) and random force directions, so that on-arc, off-arc (both ends) and
  // long-arc cases all occur.
  std::mt19937_64 g(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int on_arc = 0, at_end = 0, long_arcs = 0;
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const RandomStrand s = random_strand(g, k % 2 == 0 ? 0.7 : 0.3);
    const BeltPath path = k % 3 == 0 ? wrap_belt_toward(s.e, s.body, s.p, s.q, Vec3(u(g), u(g), u(g)))
                                     : wrap_belt(s.e, s.body, s.p, s.q, s.c);
    if (!path.wrapped) continue;
    if (path.psi_q - path.psi_p > kPi) ++long_arcs;
    for (int j = 0; j < 4; ++j) {
      const Vec3 f = j == 0 ? Vec3(2.5 * path.dir_p + path.dir_q) : Vec3(u(g), u(g), u(g));
      const BeltArcParameter a = belt_application(path, f);
      (a.psi == path.psi_p || a.psi == path.psi_q ? at_end : on_arc) += 1;
      const double d = (belt_application_point(path, f) - belt_arc_point(path, a)).norm();
      worst = std::max(worst, d);
      ASSERT_LT(d, 1e-12) << k << " " << j;
    }
  }
  EXPECT_GT(on_arc, 500);
  EXPECT_GT(at_end, 500);
  EXPECT_GT(long_arcs, 20);
  RecordProperty("worst_m", std::to_string(worst));
}

// A small figure as text with three significant digits (std::to_string prints 0.000000).
std::string to_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

TEST(BeltWrapSpeed, BothArcsTogetherMatchTheRuleArcByArc) {
  // Second method: the wrap splits its length at the application parameter with both arcs'
  // nodes in one pass (a single-panel arc's half panel from its ends' cos and sin);
  // belt_arc_length runs arc_length_rule on each arc alone from libm cos/sin of psi. Same rule,
  // so they agree to round-off. Random strands, both constructions (long arcs: the panel path).
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int single = 0, several = 0;
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const RandomStrand s = random_strand(g, k % 2 == 0 ? 0.7 : 0.3);
    const BeltPath path = k % 3 == 0 ? wrap_belt_toward(s.e, s.body, s.p, s.q, Vec3(u(g), u(g), u(g)))
                                     : wrap_belt(s.e, s.body, s.p, s.q, s.c);
    if (!path.wrapped) continue;
    const double h1 = path.psi_application - path.psi_p, h2 = path.psi_q - path.psi_application;
    (h1 <= kPi / 4.0 && h2 <= kPi / 4.0 ? single : several) += 1;
    const double arc_p = belt_arc_length(path, path.psi_p, path.psi_application);
    const double arc_q = belt_arc_length(path, path.psi_application, path.psi_q);
    const double scale = path.length;
    worst = std::max(worst, std::abs((path.length_p - path.straight_p) - arc_p) / scale);
    worst = std::max(worst, std::abs((path.length - path.length_p - path.straight_q) - arc_q) / scale);
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_GT(single, 500);
  EXPECT_GT(several, 100);
  RecordProperty("worst_relative", to_text(worst));
}

TEST(BeltWrapSpeed, ArcNormalAndDirectionMatchTheSurfaceNormalAndTheParameter) {
  // Second methods: belt_arc_normal against ellipsoid_normal (the level set's gradient at the
  // world point), and belt_application_direction's cos and sin against belt_application's
  // (atan2, clamped by angles), for random strands and force directions.
  std::mt19937_64 g(37);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_n = 0.0, worst_cs = 0.0;
  int n = 0;
  for (int k = 0; k < 3000; ++k) {
    const RandomStrand s = random_strand(g, k % 2 == 0 ? 0.7 : 0.3);
    const BeltPath path = wrap_belt(s.e, s.body, s.p, s.q, s.c);
    if (!path.wrapped) continue;
    const Vec3 f = k % 2 == 0 ? Vec3(2.5 * path.dir_p + path.dir_q) : Vec3(u(g), u(g), u(g));
    const BeltArcParameter a = belt_application(path, f);
    const BeltArcParameter d = belt_application_direction(path, f);
    worst_cs = std::max({worst_cs, std::abs(a.c - d.c), std::abs(a.s - d.s)});
    const Vec3 x = belt_arc_point(path, d);
    worst_n = std::max(worst_n, (belt_arc_normal(s.e, s.body, path, d) - ellipsoid_normal(s.e, s.body, x)).norm());
    ++n;
  }
  EXPECT_GT(n, 500);
  EXPECT_LT(worst_cs, 1e-12);
  EXPECT_LT(worst_n, 1e-12);
  RecordProperty("worst_cos_sin", to_text(worst_cs));
  RecordProperty("worst_normal", to_text(worst_n));
}

TEST(BeltWrapSpeed, ArcRuleErrorGrowsWithTheCutEllipsesAspectRatio) {
  // The arc-length rule (4-point Gauss-Legendre on panels of at most a quarter turn) against
  // composite Simpson with 500 intervals (error below 3e-10 here: 1e-12 at 2000, h^4; a hundredth of the
  // smallest bound), on cut ellipses of given aspect
  // ratio, turned, over arcs of 0.3, 0.78 (a full panel: the worst) and 4 rad from many starts. The bounds are the figures
  // the rule's comment states (measured: 3.2e-8, 5.3e-7, 3.7e-6, 1.03e-4), so a worse rule fails.
  struct Case {
    double aspect, bound;
  };
  for (const Case c : {Case{1.2, 4e-8}, Case{1.5, 6e-7}, Case{1.85, 4e-6}, Case{3.0, 1.1e-4}}) {
    double worst = 0.0;
    for (double rot = 0.0; rot < kPi; rot += 0.3) {
      BeltPath p;
      p.rho = 1.0;
      p.u = Vec3(c.aspect * std::cos(rot), c.aspect * std::sin(rot), 0.0);
      p.v = Vec3(-std::sin(rot), std::cos(rot), 0.0);
      for (double a = -0.5; a < 3.2; a += 0.173) {
        for (double len : {0.3, 0.78, 4.0}) {
          constexpr int kN = 500;
          const double h = len / kN;
          double sum = 0.0;
          for (int i = 0; i <= kN; ++i) {
            const double x = a + i * h;
            const double w = (i == 0 || i == kN) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
            sum += w * (std::sin(x) * p.u + std::cos(x) * p.v).norm();
          }
          const double ref = sum * h / 3.0;
          worst = std::max(worst, std::abs(belt_arc_length(p, a, a + len) - ref) / ref);
        }
      }
    }
    EXPECT_LT(worst, c.bound) << "aspect " << c.aspect;
    EXPECT_GT(worst, 0.1 * c.bound) << "aspect " << c.aspect << ": the rule is better than its comment says";
  }
}

// belt_arc_geometry and belt_application_geometry (the application point and its normal in one
// call, as section forces take them) against the separate calls they stand for, bit for bit:
// belt_arc_point and belt_arc_normal at the parameter, and at belt_application_direction's.
TEST(BeltWrapSpeed, ApplicationGeometryIsThePointAndNormalOfTheSeparateCalls) {
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int n = 0;
  for (int k = 0; k < 4000; ++k) {
    const RandomStrand s = random_strand(g, k % 2 == 0 ? 0.7 : 0.3);
    const BeltPath path = wrap_belt(s.e, s.body, s.p, s.q, s.c, k % 3 != 0);
    if (!path.wrapped) continue;
    ++n;
    const Vec3 force(u(g), u(g), u(g));
    const BeltArcParameter at = belt_application_direction(path, force);
    const BeltArcGeometry a = belt_application_geometry(s.e, s.body, path, force);
    const BeltArcParameter eq{path.psi_application, path.cos_application, path.sin_application};
    const BeltArcGeometry b = belt_arc_geometry(s.e, s.body, path, eq);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(atan2_bits(a.point[i]), atan2_bits(belt_arc_point(path, at)[i])) << k;
      EXPECT_EQ(atan2_bits(a.normal[i]), atan2_bits(belt_arc_normal(s.e, s.body, path, at)[i])) << k;
      EXPECT_EQ(atan2_bits(b.point[i]), atan2_bits(belt_arc_point(path, eq)[i])) << k;
      EXPECT_EQ(atan2_bits(b.normal[i]), atan2_bits(belt_arc_normal(s.e, s.body, path, eq)[i])) << k;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(n, 1000);
}

}  // namespace belt_wrap_speed_test
}  // namespace seatsim
