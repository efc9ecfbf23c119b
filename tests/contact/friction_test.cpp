// A block (contact sphere, translation only) resting on a tilted cushion under gravity, through
// the full contact pipeline with RK4. Closed forms: below the friction angle the regularised
// Coulomb law holds it at the creep speed v_eps tan(a)/mu < v_eps; above it the block slides with
// a = g (sin a - mu cos a).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "contact/contact_forces.hpp"

namespace seatsim {
namespace friction_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace friction_test;
namespace friction_test {

struct Slope {
  ContactModel model;
  ContactState state;
  Vec3 normal, downhill;
  double mass = 1.0;
};

Slope make_slope(double alpha, double mu) {
  Slope s;
  s.model.segment_count = 1;
  add_surface(s.model, "block", make_sphere(0.05), 0);
  Plane p;
  s.normal = Vec3(-std::sin(alpha), 0.0, std::cos(alpha));
  // The plane rises along +x: normal (-sin a, 0, cos a), downhill -(cos a, 0, sin a).
  s.downhill = Vec3(-std::cos(alpha), 0.0, -std::sin(alpha));
  p.normal = s.normal;
  add_plane(s.model, "incline", p);
  ContactPair pair;
  // Linear elastic (never past point 2), stiff: static sink m g cos(a)/k ~ 0.1 mm. Rate
  // coefficient damps the normal bounce.
  pair.curve = {{0.01, 0.02, 0.03}, {1000.0, 2000.0, 3000.0}, 0.5};
  pair.friction.coefficient = mu;
  add_pair(s.model, pair);
  check_contact_model(s.model);
  s.state = make_contact_state(s.model);
  return s;
}

struct Motion {
  Vec3 x, v;
};

// Integrates for `duration` s with step dt and returns the final position/velocity.
Motion run(Slope& s, Motion y, double duration, double dt) {
  std::array<RigidMotion, 1> seg{}, frames{};
  std::array<SegmentWrench, 1> w{};
  const Vec3 g(0.0, 0.0, -kStandardGravity);
  auto accel = [&](const Vec3& x, const Vec3& v) {
    seg[0].position = x;
    seg[0].velocity = v;
    evaluate_contacts(s.model, s.state, 0.0, {seg, frames}, w);
    return Vec3(w[0].force / s.mass + g);
  };
  for (double t = 0.0; t < duration; t += dt) {
    const Vec3 k1x = y.v, k1v = accel(y.x, y.v);
    const Vec3 k2x = y.v + 0.5 * dt * k1v, k2v = accel(y.x + 0.5 * dt * k1x, y.v + 0.5 * dt * k1v);
    const Vec3 k3x = y.v + 0.5 * dt * k2v, k3v = accel(y.x + 0.5 * dt * k2x, y.v + 0.5 * dt * k2v);
    const Vec3 k4x = y.v + dt * k3v, k4v = accel(y.x + dt * k3x, y.v + dt * k3v);
    y.x += dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    y.v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    seg[0].position = y.x;
    seg[0].velocity = y.v;
    commit_contacts(s.model, s.state, t + dt, {seg, frames});
  }
  return y;
}

// Start at the static sink m g cos(a) / k (k = 1e5 N/m) with the given speed downhill.
Motion at_rest_on(const Slope& s, double alpha, double speed) {
  const double sink = s.mass * kStandardGravity * std::cos(alpha) / 1.0e5;
  return {s.normal * (0.05 - sink), s.downhill * speed};
}

TEST(Friction, BlockSticksBelowFrictionAngle) {
  const double mu = 0.5, alpha = 20.0 * kPi / 180.0;  // tan 20 deg = 0.364 < 0.5
  Slope s = make_slope(alpha, mu);
  const Motion end = run(s, at_rest_on(s, alpha, 0.0), 0.3, 1e-5);
  const double creep = end.v.dot(s.downhill);
  EXPECT_LT(std::abs(creep), kDefaultStickVelocity);
  // Stick-zone equilibrium m g sin a = mu (m g cos a) v / v_eps.
  EXPECT_NEAR(creep, kDefaultStickVelocity * std::tan(alpha) / mu, 1e-3 * kDefaultStickVelocity);
}

TEST(Friction, BlockSlidesWithCoulombAccelerationAboveFrictionAngle) {
  const double mu = 0.3, alpha = 30.0 * kPi / 180.0;  // tan 30 deg = 0.577 > 0.3
  Slope s = make_slope(alpha, mu);
  const double v0 = 0.5;  // m/s, above v_eps: sliding friction from the start
  const double duration = 0.2;
  const Motion end = run(s, at_rest_on(s, alpha, v0), duration, 1e-5);
  const double a = (end.v.dot(s.downhill) - v0) / duration;
  const double closed_form = kStandardGravity * (std::sin(alpha) - mu * std::cos(alpha));
  EXPECT_NEAR(a, closed_form, 1e-3 * closed_form);
  EXPECT_NEAR(end.v.dot(s.normal), 0.0, 1e-6);  // stays on the surface
}

TEST(Friction, ForceOpposesSlipAndIsBoundedByCoulomb) {
  const FrictionModel f{0.4, 0.05};
  const Vec3 fast = friction_force(f, 100.0, Vec3(2.0, -1.0, 0.0));
  EXPECT_NEAR(fast.norm(), 40.0, 1e-12);                               // mu Fn when sliding
  EXPECT_NEAR(fast.normalized().dot(Vec3(2.0, -1.0, 0.0).normalized()), -1.0, 1e-12);
  const Vec3 slow = friction_force(f, 100.0, Vec3(0.01, 0.0, 0.0));
  EXPECT_NEAR(slow.x(), -40.0 * 0.01 / 0.05, 1e-12);                   // linear stick zone
}

}  // namespace
}  // namespace seatsim
