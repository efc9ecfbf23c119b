// Belt sliding as an integrated state (docs/restraint.md §5, restraint.sliding: integrated): the
// regularised law settles where the quasi-static condition holds. (Tests of the friction-limited
// stop and of the latch plate's slide are not written yet: docs/restraint.md §10.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "restraint/belt_sliding.hpp"
#include "restraint/restraint_system.hpp"
#include "test_support.hpp"

namespace seatsim {
namespace slide_convergence_test {

// Lap belt over the pelvis ellipsoid of data.md §4 [D] (120 x 185 x 110 mm), anchors aft and
// low, latch plate resting on the pelvis front, belts taut.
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
      // Free length 3 cm short of the least path length in this valley, so the belt stays taut
      // (>= 3 kN) however far it slides.
      const Vec3 least = slide_belt_frictionless(m.pelvis_surface, in.pelvis, in.anchor_position[i],
                                                 s.buckle_position, s.sections[i].contact).contact;
      BeltSectionState placed = s.sections[i];
      s.sections[i].contact = least;
      m.sections[i].webbing.free_length = section_path_length(m, s, in, i) - 0.03;
      s.sections[i] = placed;
      // Capstan split: free length shared in proportion to the path on each side of the load.
      const BeltPath path = wrap_belt(m.pelvis_surface, in.pelvis, in.anchor_position[i], s.buckle_position,
                                      s.sections[i].contact);
      s.sections[i].split = m.sections[i].webbing.free_length * path.length_p / path.length;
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
    // 10 um: the zero-across-load plane of the application-point rule is the stationary plane of
    // the planar path only to first order (a 1e-3 rad offset costs ~1e-6 m of length).
    EXPECT_NEAR(l, l_min, 1e-5) << "section " << i;
    EXPECT_LT(l, wrap_belt(lap.m.pelvis_surface, lap.in.pelvis, p, f0.buckle_position,
                           lap.s.sections[i].contact_origin).length - 1e-5);
  }
}

}  // namespace slide_convergence_test
}  // namespace seatsim
