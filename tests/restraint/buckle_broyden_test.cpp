// The free buckle's secant-corrected Newton iteration (buckle.hpp broyden_update,
// docs/restraint.md §4): the update's defining property, and a lap + diagonal buckle at an
// integrator stage input converging in few iterations to a point that satisfies the equilibrium.
#include <gtest/gtest.h>

#include "restraint/buckle.hpp"
#include "restraint/restraint_system.hpp"

namespace seatsim {
namespace buckle_broyden_test {

TEST(BuckleBroyden, UpdateMeetsTheSecantConditionAndKeepsOtherDirections) {
  // Broyden (1965): J+ s = dr, and J+ w = J w for every w orthogonal to s.
  Mat3 j;
  j << -1e5, 2e3, 0.0, 2e3, -6e4, 1e3, 0.0, 1e3, -3e4;
  const Mat3 j0 = j;
  const Vec3 s(1e-3, -2e-3, 5e-4), dr(-120.0, 80.0, -20.0);
  broyden_update(j, s, dr);
  EXPECT_NEAR((j * s - dr).norm(), 0.0, 1e-9 * dr.norm());
  const Vec3 w = s.cross(Vec3(0.3, 1.0, -0.2));
  EXPECT_NEAR((j * w - j0 * w).norm(), 0.0, 1e-9 * (j0 * w).norm());
  Mat3 k = j0;
  broyden_update(k, Vec3::Zero(), dr);  // no step: nothing learnt
  EXPECT_EQ(k, j0);
}

// bench/restraint_belts.cpp's lap + diagonal set-up, frictionless: 20 accepted steps of the
// occupant moving forward, then an evaluation at the next step's input (as a stage sees it).
struct StageSetUp {
  RestraintModel m;
  RestraintInput in;
  RestraintState s;
  StageSetUp() {
    m.configuration = RestraintConfiguration::lap_diagonal_left;
    m.pelvis_surface.semi_axes = Vec3(0.12, 0.185, 0.11);       // data.md §4 [D]
    m.upper_torso_surface.semi_axes = Vec3(0.125, 0.17, 0.23);  // data.md §4 [D]
    m.asis_point = default_asis_point(m.pelvis_surface);
    const ForceDeflectionCurve web = webbing_curve_from_strain({0.02, 0.04, 0.08}, {2780.0, 5560.0, 11120.0}, 1.0, 0.0);
    // RestraintInput starts with every anchor (A4 unused here) at rest at the origin (zero_vec3s).
    in.anchor_position[0] = Vec3(-0.10, 0.22, -0.12);
    in.anchor_position[1] = Vec3(-0.10, -0.22, -0.12);
    in.anchor_position[2] = Vec3(-0.15, 0.20, 0.62);
    in.upper_torso.position = Vec3(0.0, 0.0, 0.35);
    for (int i = 0; i < 3; ++i) {
      m.sections[i].anchor = i;
      m.sections[i].body = i < 2 ? RestraintBody::pelvis : RestraintBody::upper_torso;
      m.sections[i].webbing.curve = web;
      m.sections[i].webbing.free_length = 1.0;
      m.sections[i].initial_contact = Vec3(0.12, i == 1 ? -0.08 : 0.08, i == 2 ? 0.05 : -0.02);
    }
    const Vec3 b(0.13, -0.02, -0.02);
    s = make_restraint_state(m, in, b);
    for (int i = 0; i < 3; ++i) m.sections[i].webbing.free_length = section_path_length(m, s, in, i) - 0.01;
    s = make_restraint_state(m, in, b);
    RestraintForces f;
    for (int k = 0; k <= 21; ++k) {
      in.pelvis.position.x() = 0.001 * k;
      in.upper_torso.position.x() = 0.001 * k;
      in.pelvis.velocity.x() = 1.0;
      in.upper_torso.velocity.x() = 1.0;
      if (k == 21) break;  // the stage input, not committed
      compute_restraint_forces(m, s, in, f);
      commit_restraint_state(m, s, in, f, 1e-3 * k, 1e-3);
    }
  }
};

TEST(BuckleBroyden, StageEquilibriumConvergesInFewIterationsAndBalances) {
  const StageSetUp w;
  RestraintForces f;
  compute_restraint_forces(w.m, w.s, w.in, f);
  ASSERT_TRUE(f.buckle_converged);
  // The linearisation alone took 9 here (bench_restraint_belts, before the secant update).
  EXPECT_LE(f.buckle_iterations, 6);
  double tension = 0.0;
  for (int i = 0; i < 3; ++i) tension += f.sections[i].tension_buckle;
  EXPECT_GT(tension, 1000.0);  // a loaded equilibrium
  // Independent of the iteration's path: the section pulls and the pelvis contact at the
  // returned point balance (one evaluation there, no step: it only measures the residual).
  RestraintModel one = w.m;
  one.buckle_max_iterations = 1;
  RestraintState at = w.s;
  at.buckle_position = f.buckle_position;
  RestraintForces g;
  compute_restraint_forces(one, at, w.in, g);
  EXPECT_TRUE(g.buckle_converged);
  Vec3 sum = g.buckle_contact_force;
  for (int i = 0; i < 3; ++i) sum += g.sections[i].buckle_force;
  EXPECT_LE(sum.norm(), w.m.buckle_tolerance + 1e-6 * tension);
}

}  // namespace buckle_broyden_test
}  // namespace seatsim
