// Submarining criterion, inertia reel and configurations (restraint_system.hpp).
#include "restraint/restraint_system.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace seatsim {
namespace restraint_system_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace restraint_system_test;
namespace restraint_system_test {

// Lap belt only, pelvis ellipsoid of data.md §4 [D] (120 x 185 x 110 mm), buckle stuck on the
// pelvis front by friction so the test places the belt where it wants it.
struct LapFixture {
  RestraintModel m;
  RestraintInput in;
  LapFixture(const Vec3& anchor_left, const Vec3& anchor_right) {
    m.configuration = RestraintConfiguration::lap;
    m.pelvis_surface.semi_axes = Vec3(0.12, 0.185, 0.11);
    m.upper_torso_surface.semi_axes = Vec3(0.125, 0.17, 0.23);
    m.asis_point = default_asis_point(m.pelvis_surface);
    m.buckle_friction = 1.0;
    for (int i = 0; i < 2; ++i) {
      m.sections[i].anchor = i;
      m.sections[i].webbing.curve = test::linear_curve(1e5);
      m.sections[i].webbing.free_length = 1.0;
    }
    in.anchor_position[0] = anchor_left;
    in.anchor_position[1] = anchor_right;
    in.upper_torso.position = Vec3(0.0, 0.0, 0.5);
  }
  // State with the belt through body-frame points c (each side) and the buckle at body point b,
  // free lengths fitted 1 cm short (taut, ~1 kN).
  RestraintState place(const Vec3& b, double cz) {
    RestraintState s;
    s.buckle_on_pelvis = true;
    s.buckle_on_pelvis_at = b;
    s.buckle_position = in.pelvis.position + in.pelvis.rotation * b;
    s.sections[0].contact = Vec3(0.09, 0.11, cz);
    s.sections[1].contact = Vec3(0.09, -0.11, cz);
    for (int i = 0; i < 2; ++i) m.sections[i].webbing.free_length = section_path_length(m, s, in, i) - 0.01;
    return s;
  }
};

// Independent height of the lap belt's load point above the ASIS, pelvis axes.
double independent_margin(const LapFixture& f, const RestraintForces& out) {
  double h = -1e9;
  for (int i = 0; i < 2; ++i) {
    const Vec3 local = f.in.pelvis.rotation.transpose() * (out.sections[i].application_point - f.in.pelvis.position);
    h = std::max(h, local.z() - f.m.asis_point.z());
  }
  return h;
}

TEST(Submarining, UprightBeltLowOnPelvisIsNotFlagged) {
  // Anchors aft of and below the pelvis, belt across the lower front of the pelvis.
  LapFixture f(Vec3(-0.10, 0.20, -0.13), Vec3(-0.10, -0.20, -0.13));
  RestraintState s = f.place(Vec3(0.113, 0.0, -0.035), -0.05);
  RestraintForces out;
  compute_restraint_forces(f.m, s, f.in, out);
  ASSERT_TRUE(out.lap_belt_loaded);
  EXPECT_NEAR(out.lap_belt_height_above_asis, independent_margin(f, out), 1e-12);
  EXPECT_LT(out.lap_belt_height_above_asis, 0.0);
  EXPECT_FALSE(out.submarining);
  commit_restraint_state(f.m, s, f.in, out, 0.01, 1e-4);
  EXPECT_FALSE(s.submarining.occurred);
}

TEST(Submarining, BeltAboveAsisOfForwardRotatedPelvisIsFlagged) {
  // Anchors far aft and low; the pelvis pulled 8 cm forward and rotated rearward (top aft) by
  // 40 deg under the belt, which now lies over its upper front: above the ASIS line.
  LapFixture f(Vec3(-0.45, 0.20, -0.05), Vec3(-0.45, -0.20, -0.05));
  f.in.pelvis.position = Vec3(0.08, 0.0, 0.0);
  f.in.pelvis.rotation = Eigen::AngleAxisd(-40.0 * kPi / 180.0, Vec3::UnitY()).toRotationMatrix();
  RestraintState s = f.place(Vec3(0.06, 0.0, 0.095), 0.09);
  RestraintForces out;
  compute_restraint_forces(f.m, s, f.in, out);
  ASSERT_TRUE(out.lap_belt_loaded);
  EXPECT_NEAR(out.lap_belt_height_above_asis, independent_margin(f, out), 1e-12);
  EXPECT_GT(out.lap_belt_height_above_asis, 0.0);
  EXPECT_TRUE(out.submarining);
  commit_restraint_state(f.m, s, f.in, out, 0.042, 1e-4);
  EXPECT_TRUE(s.submarining.occurred);
  EXPECT_DOUBLE_EQ(s.submarining.time, 0.042);
  // Latched: the first time stays.
  commit_restraint_state(f.m, s, f.in, out, 0.05, 1e-4);
  EXPECT_DOUBLE_EQ(s.submarining.time, 0.042);
}

TEST(Submarining, SlackLapBeltIsNotJudged) {
  LapFixture f(Vec3(-0.45, 0.20, -0.05), Vec3(-0.45, -0.20, -0.05));
  f.in.pelvis.rotation = Eigen::AngleAxisd(-40.0 * kPi / 180.0, Vec3::UnitY()).toRotationMatrix();
  RestraintState s = f.place(Vec3(0.06, 0.0, 0.095), 0.09);
  for (int i = 0; i < 2; ++i) f.m.sections[i].webbing.free_length += 0.05;  // 4 cm slack
  RestraintForces out;
  compute_restraint_forces(f.m, s, f.in, out);
  EXPECT_FALSE(out.lap_belt_loaded);
  EXPECT_FALSE(out.submarining);
}

TEST(InertiaReel, LocksAtPayoutRateThenPaysOutAgainstSpool) {
  // A strap from a reel at P over nothing to a fixed end Q, pulled out at 1.5 m/s.
  BeltSectionModel m;
  m.webbing.curve = test::linear_curve(1e5);
  m.webbing.free_length = 1.0;
  m.reel.present = true;
  m.reel.retraction_force = 3.0;
  m.reel.lock_payout_rate = 1.0;                // m/s
  m.reel.spool = test::linear_curve(2e5);       // spool stiffness 200 kN/m (test value)
  BeltSectionState s;
  BeltEllipsoid far;
  far.center = Vec3(0.0, 0.0, 100.0);
  const RestraintBodyMotion body;
  BeltSectionForces f;
  const Vec3 p = Vec3::Zero();
  // Slow payout: unlocked, tension = retraction force, payout follows the path.
  compute_section_forces(m, s, far, body, p, Vec3::Zero(), Vec3(1.1, 0, 0), Vec3(0.5, 0, 0), f);
  EXPECT_NEAR(f.tension_anchor, 3.0, 1e-12);
  EXPECT_NEAR(f.reel_payout, 0.1 - 3.0 / 1e5, 1e-12);
  s.reel.payout = f.reel_payout;
  EXPECT_FALSE(update_reel_lock(m.reel, s.reel, f.rate, 0.01, 1e-3));
  // Fast payout: locks.
  compute_section_forces(m, s, far, body, p, Vec3::Zero(), Vec3(1.1, 0, 0), Vec3(1.5, 0, 0), f);
  EXPECT_TRUE(update_reel_lock(m.reel, s.reel, f.rate, 0.02, 1e-3));
  EXPECT_DOUBLE_EQ(s.reel.lock_time, 0.02);
  // Locked, pulled 3 cm further: webbing (100 kN/m) and spool (200 kN/m) in series share it:
  // T = k_w k_s / (k_w + k_s) x (0.03 - 3 N / k_w) (series springs, closed form).
  compute_section_forces(m, s, far, body, p, Vec3::Zero(), Vec3(1.13, 0, 0), Vec3::Zero(), f);
  const double kw = 1e5, ks = 2e5, stretch = 0.03 + 3.0 / kw;
  EXPECT_NEAR(f.tension_anchor, kw * ks / (kw + ks) * stretch, 1e-6 * f.tension_anchor);
  EXPECT_NEAR(f.spool_deflection, f.tension_anchor / ks, 1e-9);
}

TEST(Configurations, SectionsUsedByEachConfiguration) {
  EXPECT_TRUE(section_active(RestraintConfiguration::lap, kLapLeftSection));
  EXPECT_FALSE(section_active(RestraintConfiguration::lap, kShoulderSection));
  EXPECT_TRUE(section_active(RestraintConfiguration::lap_diagonal_right, kShoulderSection));
  EXPECT_FALSE(section_active(RestraintConfiguration::lap_diagonal_right, kShoulderRightSection));
  EXPECT_TRUE(section_active(RestraintConfiguration::lap_double_harness, kShoulderRightSection));
}

}  // namespace
}  // namespace seatsim
