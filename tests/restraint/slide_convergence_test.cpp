// Belt and latch-plate sliding as integrated states (docs/restraint.md §5, integrated_sliding):
// the regularised Coulomb law settles where the quasi-static conditions hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "restraint/belt_sliding.hpp"
#include "restraint/restraint_system.hpp"
#include "test_support.hpp"

namespace seatsim {
namespace slide_convergence_test {

// Lap belt over the pelvis ellipsoid of data.md §4 [D] (120 x 185 x 110 mm), anchors aft and
// low, latch plate resting on the pelvis front, free lengths 1 cm short of the placed paths.
struct Lap {
  RestraintModel m;
  RestraintInput in;
  RestraintState s;
  Lap(double belt_mu, double buckle_mu, double contact_z) {
    m.configuration = RestraintConfiguration::lap;
    m.pelvis_surface.semi_axes = Vec3(0.12, 0.185, 0.11);
    m.upper_torso_surface.semi_axes = Vec3(0.125, 0.17, 0.23);
    m.asis_point = default_asis_point(m.pelvis_surface);
    m.buckle_friction = buckle_mu;
    m.integrated_sliding = true;
    in.anchor_position[0] = Vec3(-0.10, 0.20, -0.13);
    in.anchor_position[1] = Vec3(-0.10, -0.20, -0.13);
    in.upper_torso.position = Vec3(0.0, 0.0, 0.5);
    s.buckle_on_pelvis = true;
    s.buckle_on_pelvis_at = Vec3(0.113, 0.02, -0.035);
    s.buckle_position = s.buckle_on_pelvis_at;
    for (int i = 0; i < 2; ++i) {
      m.sections[i].anchor = i;
      m.sections[i].webbing.curve = test::linear_curve(1e5);
      m.sections[i].webbing.friction = belt_mu;
      s.sections[i].contact = Vec3(0.10, i == 0 ? 0.09 : -0.09, contact_z);
      m.sections[i].webbing.free_length = section_path_length(m, s, in, i) - 0.01;
    }
    reset_restraint_slide_origin(s);
    // Put the plate back on the surface exactly (set_restraint_slide projects it).
    set_restraint_slide(m, s, RestraintSlide::Zero());
    s.buckle_origin = s.buckle_on_pelvis_at;
  }
  // Integrates the slide rates with the body held still (forward Euler, h = tau / 20) until they
  // vanish; returns the final evaluation.
  RestraintForces settle(int max_steps = 200000) {
    RestraintSlide y = RestraintSlide::Zero();
    RestraintForces f;
    const double h = m.slide_relaxation_time / 20.0;
    for (int k = 0; k < max_steps; ++k) {
      set_restraint_slide(m, s, y);
      compute_restraint_forces(m, s, in, f);
      if (f.slide_rate.norm() * h < 1e-12) break;
      y += h * f.slide_rate;
    }
    return f;
  }
};

// Frictionless: the belt ends on the plane of least path length through its ends. Independent
// answer: the least-length search of belt_sliding (Newton on dL/dphi) started from the end point.
TEST(SlideLaw, FrictionlessBeltSettlesOnTheLeastLengthPlane) {
  Lap lap(0.0, 1.0, 0.02);
  const RestraintForces f0 = [&] { RestraintForces f; compute_restraint_forces(lap.m, lap.s, lap.in, f); return f; }();
  ASSERT_GT(f0.slide_rate.head<6>().norm(), 0.0);  // placed off its rest plane: it slides
  const RestraintForces f = lap.settle();
  EXPECT_LT(f.slide_rate.head<6>().norm(), 1e-6);
  for (int i = 0; i < 2; ++i) {
    const BeltSectionModel& sm = lap.m.sections[i];
    const Vec3 p = lap.in.anchor_position[sm.anchor];
    const Vec3 c = lap.s.sections[i].contact;
    const double l = wrap_belt(lap.m.pelvis_surface, lap.in.pelvis, p, f.buckle_position, c).length;
    const Vec3 least = slide_belt_frictionless(lap.m.pelvis_surface, lap.in.pelvis, p, f.buckle_position, c).contact;
    const double l_min = wrap_belt(lap.m.pelvis_surface, lap.in.pelvis, p, f.buckle_position, least).length;
    EXPECT_NEAR(l, l_min, 1e-6) << "section " << i;
    EXPECT_LT(l, wrap_belt(lap.m.pelvis_surface, lap.in.pelvis, p, f0.buckle_position,
                           lap.s.sections[i].contact_origin).length - 1e-5);
  }
}

// With friction mu the belt slides until the tangential load is mu N (Coulomb), and no further:
// independent answer, the load split of belt_surface_load at the final plane.
TEST(SlideLaw, BeltWithFrictionStopsWhereTangentialLoadIsMuN) {
  constexpr double kMu = 0.1;
  Lap lap(kMu, 1.0, 0.03);
  const RestraintForces f = lap.settle();
  for (int i = 0; i < 2; ++i) {
    const BeltSectionForces& sf = f.sections[i];
    ASSERT_TRUE(sf.in_contact);
    const BeltPath path = wrap_belt(lap.m.pelvis_surface, lap.in.pelvis, lap.in.anchor_position[i], f.buckle_position,
                                    lap.s.sections[i].contact);
    double ft = 0.0, fn = 0.0;
    belt_surface_load(lap.m.pelvis_surface, lap.in.pelvis, path, sf.tension_anchor, sf.tension_buckle, &ft, &fn);
    ASSERT_GT(fn, 100.0);
    EXPECT_NEAR(ft / fn, kMu, 0.01 * kMu) << "section " << i;
  }
  // Within the limit a belt sticks: zero rate at mu just above the current ratio.
  Lap stuck(1.0, 1.0, 0.03);
  RestraintForces g;
  compute_restraint_forces(stuck.m, stuck.s, stuck.in, g);
  EXPECT_EQ(g.slide_rate.norm(), 0.0);
}

// The latch plate on the pelvis slides until its tangential pull is mu_b N, staying on the
// surface. Independent answer: the pull's normal/tangential split at the final point.
TEST(SlideLaw, LatchPlateSlidesUntilFrictionHoldsIt) {
  constexpr double kMuB = 0.05;
  Lap lap(1.0, kMuB, 0.0);  // belts stuck; the plate placed 2 cm off the mid-plane pulls sideways
  RestraintForces f0;
  compute_restraint_forces(lap.m, lap.s, lap.in, f0);
  ASSERT_GT(f0.slide_rate.tail<3>().norm(), 0.0);
  const RestraintForces f = lap.settle();
  const Vec3 pull = -f.buckle_contact_force;
  const Vec3 x = f.buckle_position;
  const Vec3 n = x.cwiseQuotient(lap.m.pelvis_surface.semi_axes.cwiseProduct(lap.m.pelvis_surface.semi_axes)).normalized();
  EXPECT_NEAR(x.cwiseQuotient(lap.m.pelvis_surface.semi_axes).norm(), 1.0, 1e-12);  // on the surface
  const double normal = -pull.dot(n);
  const double tangential = (pull - pull.dot(n) * n).norm();
  ASSERT_GT(normal, 100.0);
  EXPECT_NEAR(tangential / normal, kMuB, 0.01 * kMuB);
  EXPECT_LT(std::abs(x.y()), 0.02);  // it moved toward the mid-plane
}

}  // namespace slide_convergence_test
}  // namespace seatsim
