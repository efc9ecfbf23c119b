// All-pairs evaluation: wrenches (force and moment about the CoM, by hand from r x F), the three
// force placements, bounded planes, record-only cabin planes and the contact event log, the
// inflatable restraint's trigger, moving carrying frames, and the model checks.
#include "contact/contact_forces.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "contact/inflatable_restraint.hpp"

namespace seatsim {
namespace contact_forces_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace contact_forces_test;
namespace contact_forces_test {

// Linear k = 1e5 N/m (collinear points), elastic up to 20 mm.
constexpr ForceDeflectionCurve kLinear{{0.01, 0.02, 0.03}, {1000.0, 2000.0, 3000.0}, 0.0};

struct Rig {
  ContactModel model;
  std::array<RigidMotion, 2> segments{};
  std::array<RigidMotion, 2> frames{};
  std::array<Vec3, 1> refs{Vec3::Zero()};
  std::array<SegmentWrench, 2> wrenches{};
  ContactInputs inputs() { return {segments, frames, refs}; }
};

// One segment at the origin carrying a 50 mm sphere 0.1 m ahead (+x) of its CoM; floor z = h.
Rig make_rig(ForceApplication app, double floor_height) {
  Rig r;
  r.model.segment_count = 2;
  add_surface(r.model, "heel", make_sphere(0.05), 1, Vec3(0.1, 0.0, 0.0));
  Plane floor;
  floor.point = Vec3(0.0, 0.0, floor_height);
  add_plane(r.model, "floor", floor);
  ContactPair p;
  p.curve = kLinear;
  p.application = app;
  p.reference_point = 0;
  add_pair(r.model, p);
  check_contact_model(r.model);
  return r;
}

TEST(ContactForces, ContactPointForceHasMomentAboutMassCenter) {
  Rig r = make_rig(ForceApplication::contact_point, -0.04);  // sphere bottom at z = -0.05: 10 mm deep
  ContactState s = make_contact_state(r.model);
  evaluate_contacts(r.model, s, 0.0, r.inputs(), r.wrenches);
  // F = k d = 1000 N up at (0.1, 0, -0.05); M = r x F = (0.1, 0, -0.05) x (0, 0, 1000) = (0, -100, 0).
  EXPECT_TRUE(r.wrenches[1].force.isApprox(Vec3(0, 0, 1000.0)));
  EXPECT_TRUE(r.wrenches[1].moment.isApprox(Vec3(0, -100.0, 0)));
  EXPECT_TRUE(r.wrenches[0].force.isZero());  // segment 0 carries no surface
  EXPECT_NEAR(s.results[0].penetration, 0.01, 1e-15);
  EXPECT_TRUE(s.results[0].contact_point.isApprox(Vec3(0.1, 0, -0.04)));
}

TEST(ContactForces, MassCenterPlacementHasNoMoment) {
  Rig r = make_rig(ForceApplication::mass_center, -0.04);
  ContactState s = make_contact_state(r.model);
  evaluate_contacts(r.model, s, 0.0, r.inputs(), r.wrenches);
  EXPECT_TRUE(r.wrenches[1].force.isApprox(Vec3(0, 0, 1000.0)));
  EXPECT_NEAR(r.wrenches[1].moment.norm(), 0.0, 1e-12);
}

TEST(ContactForces, ReferencePointPlacementUsesGivenPoint) {
  Rig r = make_rig(ForceApplication::reference_point, -0.04);
  r.refs[0] = Vec3(0.0, 0.2, -0.1);  // e.g. the hip-joint midpoint for the pan cushion
  ContactState s = make_contact_state(r.model);
  evaluate_contacts(r.model, s, 0.0, r.inputs(), r.wrenches);
  // (0, 0.2, -0.1) x (0, 0, 1000) = (200, 0, 0).
  EXPECT_TRUE(r.wrenches[1].moment.isApprox(Vec3(200.0, 0, 0)));
}

TEST(ContactForces, FrictionOpposesSlipOnMovingSeat) {
  Rig r = make_rig(ForceApplication::contact_point, -0.04);
  r.model.pairs[0].friction.coefficient = 0.5;
  r.frames[0].velocity = Vec3(3.0, 0.0, 0.0);  // the seat moves forward under a still occupant
  ContactState s = make_contact_state(r.model);
  evaluate_contacts(r.model, s, 0.0, r.inputs(), r.wrenches);
  // Slip of the body relative to the seat is -3 m/s in x: friction +mu Fn = +500 N in x.
  EXPECT_TRUE(s.results[0].friction_force.isApprox(Vec3(500.0, 0, 0)));
  EXPECT_TRUE(r.wrenches[1].force.isApprox(Vec3(500.0, 0, 1000.0)));
}

TEST(ContactForces, EvaluationDoesNotChangeHysteresis) {
  Rig r = make_rig(ForceApplication::contact_point, -0.025);  // 25 mm: past point 2
  ContactState s = make_contact_state(r.model);
  commit_contacts(r.model, s, 0.0, r.inputs());
  r.segments[1].position.z() = 0.01;  // trial state 10 mm higher (15 mm deep)
  evaluate_contacts(r.model, s, 0.0, r.inputs(), r.wrenches);
  // Unloading from (25 mm, 2500 N) on the quartic: 2500 (15/25)^4 = 324 N; state still at 25 mm.
  EXPECT_NEAR(r.wrenches[1].force.z(), 2500.0 * std::pow(0.6, 4), 1e-9);
  EXPECT_DOUBLE_EQ(s.elements[0].deflection, 0.025);
  EXPECT_EQ(s.elements[0].branch, FdBranch::loading);
}

TEST(ContactForces, BoundedPlaneActsOnlyInsideRectangle) {
  Rig r = make_rig(ForceApplication::contact_point, -0.04);
  r.model.planes[0].plane.bounded = true;
  r.model.planes[0].plane.half_u = 0.2;
  r.model.planes[0].plane.half_v = 0.2;
  ContactState s = make_contact_state(r.model);
  evaluate_contacts(r.model, s, 0.0, r.inputs(), r.wrenches);
  EXPECT_TRUE(s.results[0].in_contact);
  r.segments[1].position.x() = 0.15;  // deepest point at x = 0.25, beyond the 0.2 m half-extent
  evaluate_contacts(r.model, s, 0.0, r.inputs(), r.wrenches);
  EXPECT_FALSE(s.results[0].in_contact);
  EXPECT_TRUE(r.wrenches[1].force.isZero());
}

TEST(ContactForces, RecordOnlyCabinPlaneLogsEventWithoutForce) {
  // A head sphere (r 0.1 m) moves at 5 m/s along aircraft x towards a bulkhead x = 0.3025 m
  // (normal -x) and back again at t = 0.05 s, in an aircraft frame shifted by (10, 0, 0) and
  // yawed 90 deg. By hand: the front touches at 0.1 + 5 t = 0.3025, t = 0.0405 s; deepest at
  // t = 0.05 s, 0.1 + 0.25 - 0.3025 = 0.0475 m; clear again at 0.1 + 5 (0.1 - t) = 0.3025,
  // t = 0.0595 s. With 1 ms steps the log shows the first steps in and out: 0.041 s and 0.060 s.
  Rig r;
  r.model.segment_count = 1;
  add_surface(r.model, "head", make_sphere(0.1), 0);
  Plane bulkhead;
  bulkhead.point = Vec3(0.3025, 0, 0);
  bulkhead.normal = Vec3(-1, 0, 0);
  const int plane = add_plane(r.model, "bulkhead", bulkhead, 1);
  add_record_only_pairs(r.model, plane);
  r.model.aircraft_frame = 1;
  check_contact_model(r.model);
  r.frames[1].position = Vec3(10.0, 0.0, 0.0);
  r.frames[1].rotation = Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 dir = r.frames[1].rotation * Vec3(1, 0, 0);
  ContactState s = make_contact_state(r.model);
  const double dt = 1e-3, v = 5.0;
  for (int i = 0; i <= 100; ++i) {
    const double t = i * dt;
    const bool forward = t < 0.05;
    r.segments[0].position = r.frames[1].position + (forward ? v * t : v * (0.1 - t)) * dir;
    r.segments[0].velocity = (forward ? v : -v) * dir;
    auto in = r.inputs();
    evaluate_contacts(r.model, s, t, in, std::span<SegmentWrench>(r.wrenches).first(1));
    EXPECT_TRUE(r.wrenches[0].force.isZero());
    commit_contacts(r.model, s, t, in);
  }
  ASSERT_EQ(s.events.size(), 1u);
  const ContactEvent& e = s.events[0];
  EXPECT_EQ(e.surface, 0);
  EXPECT_EQ(e.plane, plane);
  EXPECT_NEAR(e.start_time, 0.041, 1e-9);
  EXPECT_NEAR(e.end_time, 0.060, 1e-9);
  EXPECT_NEAR(e.impact_velocity, 5.0, 1e-12);
  EXPECT_TRUE(e.impact_point.isApprox(Vec3(0.3025, 0.0, 0.0)));  // on the bulkhead, aircraft axes
  EXPECT_NEAR(e.peak_penetration, 0.0475, 1e-9);
  EXPECT_DOUBLE_EQ(e.peak_force, 0.0);
}

TEST(ContactForces, EventPeakForceIsLargestCommittedForce) {
  Rig r = make_rig(ForceApplication::contact_point, 0.0);
  ContactState s = make_contact_state(r.model);
  // Sink to 5, 15, 8 mm below contact, then lift clear: peak on the elastic curve 1500 N.
  for (double depth : {0.005, 0.015, 0.008, -0.01}) {
    r.segments[1].position.z() = 0.05 - depth;
    commit_contacts(r.model, s, 0.0, r.inputs());
  }
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_NEAR(s.events[0].peak_force, 1500.0, 1e-9);
  EXPECT_NEAR(s.events[0].peak_penetration, 0.015, 1e-12);
  EXPECT_FALSE(std::isnan(s.events[0].end_time));
}

TEST(ContactForces, FullEventLogCountsInsteadOfAllocating) {
  Rig r = make_rig(ForceApplication::contact_point, 0.0);
  r.model.event_capacity = 2;
  ContactState s = make_contact_state(r.model);
  const auto* storage = s.events.data();
  for (int bounce = 0; bounce < 5; ++bounce)
    for (double depth : {0.005, -0.01}) {
      r.segments[1].position.z() = 0.05 - depth;
      commit_contacts(r.model, s, 0.0, r.inputs());
    }
  EXPECT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.dropped_events, 3u);
  EXPECT_EQ(s.events.data(), storage);
}

TEST(ContactForces, InflatableRestraintActsOnlyAfterTrigger) {
  Rig r;
  r.model.segment_count = 1;
  const int head = add_surface(r.model, "head", make_sphere(0.1), 0);
  InflatableRestraint bag;
  bag.surface.point = Vec3(0.5, 0, 0);
  bag.surface.normal = Vec3(-1, 0, 0);
  bag.trigger_time = 0.03;
  bag.curve = kLinear;
  const std::array<int, 1> on{head};
  add_inflatable_restraint(r.model, bag, on);
  check_contact_model(r.model);
  r.segments[0].position = Vec3(0.41, 0, 0);  // 10 mm into the deployed bag face
  ContactState s = make_contact_state(r.model);
  auto w = std::span<SegmentWrench>(r.wrenches).first(1);
  evaluate_contacts(r.model, s, 0.029, r.inputs(), w);
  EXPECT_TRUE(w[0].force.isZero());
  evaluate_contacts(r.model, s, 0.030, r.inputs(), w);
  EXPECT_TRUE(w[0].force.isApprox(Vec3(-1000.0, 0, 0)));  // k d = 1e5 * 0.01 along the bag normal
}

TEST(ContactForces, CheckRejectsInvalidModel) {
  Rig r = make_rig(ForceApplication::contact_point, 0.0);
  EXPECT_NO_THROW(check_contact_model(r.model));
  ContactModel bad = r.model;
  bad.planes[0].plane.normal = Vec3(0, 0, 2);
  EXPECT_THROW(check_contact_model(bad), std::invalid_argument);
  bad = r.model;
  bad.pairs[0].surface = 7;
  EXPECT_THROW(check_contact_model(bad), std::invalid_argument);
  bad = r.model;
  bad.surfaces[0].segment = 5;
  EXPECT_THROW(check_contact_model(bad), std::invalid_argument);
  bad = r.model;
  bad.pairs[0].curve.deflection = {0.0, 0.01, 0.02};
  EXPECT_THROW(check_contact_model(bad), std::invalid_argument);
}

}  // namespace
}  // namespace seatsim
