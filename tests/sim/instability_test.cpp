// The run's blow-up watch (sim/instability.cpp): its bounds from the crash's closed-form velocity
// change, and each check naming the time, the segment and the quantity.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/kinematics.hpp"
#include "occupant/builtin_occupants.hpp"
#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/instability.hpp"
#include "sim/run.hpp"

namespace seatsim {
namespace instability_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace instability_test;
namespace instability_test {

const char* kCase = R"(
name: watch
simulation: {duration: 0.2 s, output_interval: 1 ms, integrator: dormand_prince}
crash: {pulse: {shape: half_sine, peak: 21 g, duration: 0.1 s}}
occupant: {settle_time: 0 s}
)";

// The occupant placed in the seat, at rest with the aircraft at t = 0, evaluated.
struct Placed {
  Model m;
  SimData d;
  explicit Placed(const char* yaml) : m(compile_model(parse_case(yaml, "watch.yaml"))) {
    d.contact = make_contact_state(m.contact);
    d.crash_active = true;
    place_seated(m.occupant, m.posture, d.occupant);
    set_uniform_velocity(d.occupant, m.crash.initial_attitude * m.crash.initial_velocity);
    evaluate(0.0);
  }
  void evaluate(double t) {
    SimState dydt;
    evaluate_step(m, d, t, pack_state(d.occupant), dydt);
  }
};

TEST(InstabilityBounds, SpeedScaleIsTheHalfSineVelocityChangePlusGravity) {
  const Placed p(kCase);
  const InstabilityBounds b = instability_bounds(p.m);
  // Half-sine of peak A and duration T removes 2 A T / pi (closed form); the aircraft ends at rest.
  const double dv = 2.0 * 21.0 * kStandardGravity * 0.1 / kPi;
  EXPECT_NEAR(b.speed_scale, dv + kStandardGravity * 0.2 + 1.0, 1e-3 * dv);
  EXPECT_DOUBLE_EQ(b.max_speed, 10.0 * b.speed_scale);
  EXPECT_NEAR(b.max_kinetic_energy, 5.0 * total_mass(p.m.occupant) * b.speed_scale * b.speed_scale, 1e-6);
}

TEST(Instability, OccupantAtRestWithTheAircraftIsStable) {
  const Placed p(kCase);
  EXPECT_EQ(check_instability(p.m, instability_bounds(p.m), p.d, 0.0), "");
}

TEST(Instability, ASegmentFasterThanTheBoundIsNamed) {
  Placed p(kCase);
  const InstabilityBounds b = instability_bounds(p.m);
  p.d.occupant.v[19] = 1e6;  // left elbow rate, rad/s: the forearm flies off
  p.evaluate(0.0);
  const std::string msg = check_instability(p.m, b, p.d, 0.0123);
  EXPECT_NE(msg.find("t = 0.0123 s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("segment forearm_l"), std::string::npos) << msg;
}

TEST(Instability, KineticEnergyBeyondTheBoundIsCaughtBelowTheSpeedBound) {
  Placed p(kCase);
  const InstabilityBounds b = instability_bounds(p.m);
  // Every part at 0.9 of the speed bound: no single speed check fires, but the energy,
  // 1/2 M (9 V)^2 = 40.5 M V^2, is eight times the 5 M V^2 bound.
  set_uniform_velocity(p.d.occupant, p.m.crash.initial_attitude * p.m.crash.initial_velocity + Vec3(0.9 * b.max_speed, 0, 0));
  p.evaluate(0.0);
  const std::string msg = check_instability(p.m, b, p.d, 0.05);
  EXPECT_NE(msg.find("kinetic energy relative to the aircraft"), std::string::npos) << msg;
  EXPECT_NE(msg.find("most in segment"), std::string::npos) << msg;
}

TEST(Instability, NonFiniteStateNamesTheSegmentAndCoordinate) {
  Placed p(kCase);
  p.d.occupant.q[12] = std::nan("");  // head quaternion w
  const std::string msg = check_instability(p.m, instability_bounds(p.m), p.d, 0.07);
  EXPECT_NE(msg.find("non-finite state at t = 0.07 s: segment head, position coordinate q[12]"), std::string::npos) << msg;
}

TEST(Instability, PelvisFallingThroughASoftPanFailsTheRunAndKeepsWhatWasComputed) {
  // Pan and floor carrying 3 N at most, under ten times Earth's gravity.
  const Model m = compile_model(parse_case(R"(
simulation: {duration: 0.3 s, output_interval: 1 ms, integrator: dormand_prince}
crash: {gravity: 100 m/s^2}
occupant: {settle_time: 0 s}
cushions:
  pan: {force_deflection: {units: [mm, N], points: [[1, 1], [2, 2], [3, 3]]}}
  floor: {force_deflection: {units: [mm, N], points: [[1, 1], [2, 2], [3, 3]]}}
)",
                                           "soft.yaml"));
  const RunOutput out = run_simulation(m);
  ASSERT_EQ(out.status, RunStatus::failed);
  EXPECT_NE(out.failure.find("deeper than its own size"), std::string::npos) << out.failure;
  // Free fall at 100 m/s^2 sinks a part 0.26 m (the foot's size) in about sqrt(2 x 0.26 / 100) = 0.072 s.
  const double t_last = out.channels.at(out.channels.rows() - 1, 0);
  EXPECT_GT(t_last, 0.05);
  EXPECT_LT(t_last, 0.1);
  EXPECT_EQ(out.summary["status"], "failed");
  EXPECT_DOUBLE_EQ(out.summary["duration_s"].get<double>(), t_last);
}

}  // namespace
}  // namespace seatsim
