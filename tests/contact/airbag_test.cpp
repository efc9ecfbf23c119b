// Inflatable restraint (contact/inflatable_restraint.hpp): a rigid 5 kg ball thrown at the
// deployed bag face. Independent answers by hand: energy conservation on the elastic branch of
// Fig. 4 (peak below point 2, no rate term): 1/2 M v0^2 = 1/2 k d^2 gives the peak depth
// d = v0 sqrt(M / k) and force k d, and the ball leaves at its approach speed. Beyond point 2,
// the hysteresis loop: the peak depth du solves 1/2 M v0^2 = work of the loading curve to du, and
// the fourth-order unloading F = Fu (d/du)^4 returns Fu du / 5, the rebound's 1/2 M vr^2. Before
// the trigger time the bag is absent: the same ball passes the face position untouched.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "contact/contact_forces.hpp"
#include "contact/inflatable_restraint.hpp"

namespace seatsim {
namespace airbag_test {

constexpr ForceDeflectionCurve kBag{{0.02, 0.04, 0.08}, {2000.0, 4000.0, 20000.0}, 0.0};  // k = 1e5 N/m to 40 mm
constexpr double kMass = 5.0;       // kg
constexpr double kSpeed = 2.0;      // m/s toward the face
constexpr double kRadius = 0.08;    // m

struct Throw {
  double peak_depth = 0.0, peak_force = 0.0, exit_speed = 0.0, first_force_time = -1.0;
};

// The ball starts 0.1 m in front of the face (its surface), moving at kSpeed along +x toward the
// face at x = 0 (normal -x); semi-implicit Euler with dt = 2 us, each step accepted.
Throw throw_ball(double trigger_time, double speed = kSpeed) {
  ContactModel m;
  m.segment_count = 1;
  add_surface(m, "ball", make_sphere(kRadius), 0);
  InflatableRestraint bag;
  bag.surface.point = Vec3::Zero();
  bag.surface.normal = -Vec3::UnitX();
  bag.trigger_time = trigger_time;
  bag.curve = kBag;
  const std::array<int, 1> ball{0};
  add_inflatable_restraint(m, bag, ball);
  check_contact_model(m);
  ContactState s = make_contact_state(m);
  std::array<RigidMotion, 1> seg{}, frames{};
  std::array<SegmentWrench, 1> w{};
  seg[0].position = Vec3(-0.1 - kRadius, 0, 0);
  seg[0].velocity = Vec3(speed, 0, 0);
  Throw out;
  const double dt = 2e-6;
  for (int i = 0; i < 200000 && seg[0].position.x() < 0.5; ++i) {
    const double t = i * dt;
    evaluate_contacts(m, s, t, {seg, frames, {}}, w);
    const double f = -w[0].force.x();
    if (f > 0.0 && out.first_force_time < 0.0) out.first_force_time = t;
    out.peak_force = std::max(out.peak_force, f);
    out.peak_depth = std::max(out.peak_depth, seg[0].position.x() + kRadius);
    seg[0].velocity += dt * w[0].force / kMass;
    seg[0].position += dt * seg[0].velocity;
    commit_contacts(m, s, t + dt, {seg, frames, {}});
    if (seg[0].position.x() < -0.1 - kRadius) break;  // back where it started: rebounded
  }
  out.exit_speed = -seg[0].velocity.x();
  return out;
}

TEST(Airbag, BallReboundsFromTheDeployedFaceAsEnergyConservationGives) {
  const Throw r = throw_ball(0.01);  // deployed 10 ms after the start, 40 ms before the ball arrives
  const double k = 1e5;
  const double depth = kSpeed * std::sqrt(kMass / k);  // 14.1 mm: on the elastic branch
  EXPECT_NEAR(r.peak_depth, depth, 1e-3 * depth);
  EXPECT_NEAR(r.peak_force, k * depth, 2e-3 * k * depth);
  EXPECT_NEAR(r.exit_speed, kSpeed, 1e-3 * kSpeed);
  EXPECT_NEAR(r.first_force_time, 0.1 / kSpeed, 1e-5);  // contact when the ball reaches the face
}

TEST(Airbag, BallBeyondPointTwoReboundsPerTheHysteresisLoop) {
  const double v0 = 8.0;  // 160 J: past point 2 (80 J of loading work to 40 mm)
  const Throw r = throw_ball(0.01, v0);
  // Loading work beyond point 2 (slope s2 = 4e5 N/m from 4 kN at 40 mm): 80 + F2 x + s2 x^2 / 2
  // = 1/2 M v0^2 for x = du - 40 mm.
  const double energy = 0.5 * kMass * v0 * v0, f2 = 4000.0, s2 = 4e5;
  const double x = (-f2 + std::sqrt(f2 * f2 + 2.0 * s2 * (energy - 80.0))) / s2;
  const double du = 0.04 + x, fu = f2 + s2 * x;  // 52.4 mm, 8.94 kN
  // The quartic lies below the loading curve here (4 Fu/du = 683 kN/m > s2 at du; 3.0 < 4 kN at
  // point 2), so no clamping: the unloading work is Fu du / 5.
  const double rebound = std::sqrt(2.0 * (fu * du / 5.0) / kMass);  // 6.12 m/s
  EXPECT_NEAR(r.peak_depth, du, 2e-3 * du);
  EXPECT_NEAR(r.peak_force, fu, 5e-3 * fu);
  EXPECT_NEAR(r.exit_speed, rebound, 5e-3 * rebound);
}

TEST(Airbag, BeforeItsTriggerTheBagIsAbsent) {
  // Triggered after the ball has passed the face position: never a force, and the ball keeps
  // its speed (it is past the face when the bag deploys: no push-out either).
  const Throw r = throw_ball(0.1);
  EXPECT_EQ(r.peak_force, 0.0);
  EXPECT_LT(r.first_force_time, 0.0);
  EXPECT_DOUBLE_EQ(r.exit_speed, -kSpeed);
}

}  // namespace airbag_test
}  // namespace seatsim
