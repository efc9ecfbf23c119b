// One-sided bounded planes (README known limit, issue 4): a surface that reaches a bounded plane
// round its edge, from behind and deeper than the padding (point 3), passes without force; one
// that meets it from the front, or is within the padding, gets the padding force of the Fig. 4
// element (here linear, F = k d, by hand). The same rule for an inflatable restraint deployed
// with a surface already past its face.
#include <gtest/gtest.h>

#include <array>
#include <limits>

#include "contact/contact_forces.hpp"
#include "contact/inflatable_restraint.hpp"

namespace seatsim {
namespace plane_edge_test {

// Linear k = 1e5 N/m (collinear points), elastic up to 20 mm.
constexpr ForceDeflectionCurve kLinear{{0.01, 0.02, 0.03}, {1000.0, 2000.0, 3000.0}, 0.0};
constexpr double kRadius = 0.05;  // m

// A wall at x = 0 facing -x (toward the occupant), 0.5 m x 0.5 m about the origin; one 50 mm
// sphere on each of two segments (centred at the segment CoM).
struct Rig {
  ContactModel model;
  ContactState state;
  std::array<RigidMotion, 2> segments{};
  std::array<RigidMotion, 1> frames{};
  std::array<SegmentWrench, 2> wrenches{};
  ContactInputs inputs() { return {segments, frames, {}}; }
  // Accepts a step with sphere `s` at `centre` (the other where it was), then evaluates there;
  // returns the contact force on that sphere, N (world).
  Vec3 step(int s, const Vec3& centre, double t = 0.0) {
    segments[static_cast<std::size_t>(s)].position = centre;
    commit_contacts(model, state, t, inputs());
    evaluate_contacts(model, state, t, inputs(), wrenches);
    return wrenches[static_cast<std::size_t>(s)].force;
  }
};

Plane wall() {
  Plane p;
  p.point = Vec3::Zero();
  p.normal = -Vec3::UnitX();
  p.axis_u = Vec3::UnitY();
  p.axis_v = p.normal.cross(p.axis_u);
  p.half_u = 0.25;
  p.half_v = 0.25;
  p.bounded = true;
  return p;
}

Rig make_rig(double active_from = -std::numeric_limits<double>::infinity()) {
  Rig r;
  r.model.segment_count = 2;
  add_surface(r.model, "ball_a", make_sphere(kRadius), 0);
  add_surface(r.model, "ball_b", make_sphere(kRadius), 1);
  InflatableRestraint bag;  // the same pairs as a padded wall; a trigger time when given
  bag.name = "wall";
  bag.surface = wall();
  bag.trigger_time = active_from;
  bag.curve = kLinear;
  const std::array<int, 2> both{0, 1};
  add_inflatable_restraint(r.model, bag, both);
  check_contact_model(r.model);
  r.state = make_contact_state(r.model);
  r.segments[0].position = Vec3(-1.0, 0.0, 0.0);  // both far in front
  r.segments[1].position = Vec3(-1.0, 0.5, 0.0);
  return r;
}

TEST(PlaneEdge, FromTheFrontThePaddingPushesBack) {
  Rig r = make_rig();
  EXPECT_TRUE(r.step(0, Vec3(-0.1, 0.0, 0.0)).isZero());
  // 10 mm into the face: F = k d = 1e5 x 0.01 = 1000 N along the normal (-x).
  EXPECT_TRUE(r.step(0, Vec3(-0.04, 0.0, 0.0)).isApprox(Vec3(-1000.0, 0, 0), 1e-9));
  EXPECT_EQ(r.state.side[0], PairSide::engaged);
  ASSERT_EQ(r.state.events.size(), 1u);
  EXPECT_EQ(r.state.events[0].surface, 0);
  // Sliding over the edge while pressing: no force outside the rectangle; back on the face it
  // is pressed again (it never left the plane's half-space from the front).
  EXPECT_TRUE(r.step(0, Vec3(-0.04, 0.3, 0.0)).isZero());
  EXPECT_TRUE(r.step(0, Vec3(-0.04, 0.0, 0.0)).isApprox(Vec3(-1000.0, 0, 0), 1e-9));
}

TEST(PlaneEdge, RoundTheEdgeFromBehindNoForce) {
  Rig r = make_rig();
  // Beside the wall (y = 0.4 > 0.25: the deepest point projects outside), then past its plane,
  // then behind the face (x = +0.05: 100 mm "deep", far beyond point 3: the old penalty force
  // would be 3000 + 1e5 x 0.07 = 10 kN).
  EXPECT_TRUE(r.step(0, Vec3(-0.1, 0.4, 0.0)).isZero());
  EXPECT_TRUE(r.step(0, Vec3(-0.04, 0.4, 0.0)).isZero());
  EXPECT_TRUE(r.step(0, Vec3(0.05, 0.4, 0.0)).isZero());
  EXPECT_EQ(r.state.side[0], PairSide::behind);
  EXPECT_TRUE(r.step(0, Vec3(0.05, 0.1, 0.0)).isZero());
  EXPECT_TRUE(r.step(0, Vec3(0.05, 0.0, 0.0)).isZero());
  // A trial evaluation (not committed) behind the face: no force either.
  r.segments[0].position = Vec3(0.02, 0.0, 0.0);
  evaluate_contacts(r.model, r.state, 0.0, r.inputs(), r.wrenches);
  EXPECT_TRUE(r.wrenches[0].force.isZero());
  EXPECT_FALSE(r.state.results[0].in_contact);
  EXPECT_TRUE(r.state.events.empty()) << "a surface behind the plane is no contact event";
  // Out through the face toward the front: behind the padding (deeper than point 3, 30 mm), no
  // force; within it (5 mm) it is loaded as on the face (k d, pushing it the way it goes).
  EXPECT_TRUE(r.step(0, Vec3(0.0, 0.0, 0.0)).isZero());
  EXPECT_EQ(r.state.side[0], PairSide::behind);
  EXPECT_TRUE(r.step(0, Vec3(-0.045, 0.0, 0.0)).isApprox(Vec3(-500.0, 0, 0), 1e-9));
  EXPECT_EQ(r.state.side[0], PairSide::engaged);
  EXPECT_EQ(r.state.events.size(), 1u);
  // Clear in front, then in from the front: the padding acts as always.
  EXPECT_TRUE(r.step(0, Vec3(-0.06, 0.0, 0.0)).isZero());
  EXPECT_EQ(r.state.side[0], PairSide::front);
  EXPECT_TRUE(r.step(0, Vec3(-0.04, 0.0, 0.0)).isApprox(Vec3(-1000.0, 0, 0), 1e-9));
  EXPECT_EQ(r.state.events.size(), 2u);
}

TEST(PlaneEdge, OverTheEdgeAtAShallowDepthEngages) {
  Rig r = make_rig();
  // Crossing the plane's extension 5 mm deep just beyond the edge, then onto the face: within the
  // padding (point 3, 30 mm), so it is pressed (a head settling onto the top of a seat back).
  EXPECT_TRUE(r.step(0, Vec3(-0.045, 0.3, 0.0)).isZero());
  EXPECT_EQ(r.state.side[0], PairSide::behind);
  EXPECT_TRUE(r.step(0, Vec3(-0.045, 0.2, 0.0)).isApprox(Vec3(-500.0, 0, 0), 1e-9));
  EXPECT_EQ(r.state.side[0], PairSide::engaged);
}

TEST(PlaneEdge, AirbagDeployedWithASurfacePastItsFace) {
  Rig r = make_rig(0.01);  // deployed at 10 ms
  // Before the trigger: ball a already 50 mm past the face (deeper than point 3, 30 mm), ball b
  // in front. No force.
  EXPECT_TRUE(r.step(0, Vec3(0.0, 0.0, 0.0), 0.0).isZero());
  EXPECT_TRUE(r.step(1, Vec3(-0.1, 0.1, 0.0), 0.005).isZero());
  // After it: ball b reaches the face from the front (10 mm: 1000 N); ball a, past it when it
  // deployed, gets no force (the deployment into an out-of-position occupant is not modelled)
  // and is flagged for the run's warnings.
  EXPECT_TRUE(r.step(1, Vec3(-0.04, 0.1, 0.0), 0.02).isApprox(Vec3(-1000.0, 0, 0), 1e-9));
  EXPECT_TRUE(r.wrenches[0].force.isZero());
  EXPECT_EQ(r.state.deployed_behind[0], 1);
  EXPECT_EQ(r.state.deployed_behind[1], 0);
}

}  // namespace plane_edge_test
}  // namespace seatsim
