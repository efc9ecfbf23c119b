// A rigid ball thrown onto a cushion (1 DOF, no gravity), integrated here with small-step RK4
// through the full contact pipeline (sphere on plane -> Fig. 4 element -> wrench), committing the
// element state after each step. Independent answers: energy balance for the peak deflection and
// peak force, and the hysteresis loop's area for the rebound: the fourth-order unloading
// F = Fu (d/du)^4 returns Fu du / 5 (data.md §5.2).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "contact/contact_forces.hpp"
#include "contact/cushion_defaults.hpp"

namespace seatsim {
namespace ball_drop_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace ball_drop_test;
namespace ball_drop_test {

struct DropResult {
  double peak_force = 0.0;        // N, largest committed normal force
  double max_penetration = 0.0;   // m
  double rebound_velocity = 0.0;  // m/s, upward, after separation
};

// Ball of mass m (kg), radius 0.05 m, centre starting just above the plane z = 0, speed v0 down.
DropResult drop_ball(const ForceDeflectionCurve& curve, double m, double v0, double dt) {
  ContactModel model;
  model.segment_count = 1;
  const int s = add_surface(model, "ball", make_sphere(0.05), 0);
  const int p = add_plane(model, "cushion", Plane{});
  ContactPair pair;
  pair.surface = s;
  pair.plane = p;
  pair.curve = curve;
  add_pair(model, pair);
  check_contact_model(model);
  ContactState state = make_contact_state(model);

  std::array<RigidMotion, 1> seg{}, frames{};
  std::array<SegmentWrench, 1> w{};
  auto accel = [&](double z, double v) {
    seg[0].position = Vec3(0, 0, z);
    seg[0].velocity = Vec3(0, 0, v);
    evaluate_contacts(model, state, 0.0, {seg, frames}, w);
    return w[0].force.z() / m;
  };
  double z = 0.0501, v = -v0, t = 0.0;
  DropResult r;
  while (t < 1.0) {
    const double k1z = v, k1v = accel(z, v);
    const double k2z = v + 0.5 * dt * k1v, k2v = accel(z + 0.5 * dt * k1z, v + 0.5 * dt * k1v);
    const double k3z = v + 0.5 * dt * k2v, k3v = accel(z + 0.5 * dt * k2z, v + 0.5 * dt * k2v);
    const double k4z = v + dt * k3v, k4v = accel(z + dt * k3z, v + dt * k3v);
    z += dt / 6.0 * (k1z + 2 * k2z + 2 * k3z + k4z);
    v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += dt;
    seg[0].position = Vec3(0, 0, z);
    seg[0].velocity = Vec3(0, 0, v);
    commit_contacts(model, state, t, {seg, frames});
    r.peak_force = std::max(r.peak_force, state.results[0].in_contact ? state.results[0].normal_force : 0.0);
    r.max_penetration = std::max(r.max_penetration, 0.05 - z);
    if (z > 0.0502 && v > 0.0) break;  // separated and clear of the cushion
  }
  r.rebound_velocity = v;
  return r;
}

TEST(BallDrop, LinearCushionReturnsOneFifthOfStoredWork) {
  // Collinear points: loading F = k d throughout, plastic beyond 2 mm. Without gravity:
  // d_max = v0 sqrt(m/k), F_peak = v0 sqrt(m k); returned work Fu du / 5 = (2/5) (m v0^2 / 2),
  // so the rebound speed is v0 sqrt(2/5) and 60 % of the energy is lost in the loop.
  const double k = 1.0e5, m = 5.0, v0 = 3.0;
  const ForceDeflectionCurve linear{{0.001, 0.002, 0.003}, {k * 0.001, k * 0.002, k * 0.003}, 0.0};
  const DropResult r = drop_ball(linear, m, v0, 1e-5);
  EXPECT_NEAR(r.max_penetration, v0 * std::sqrt(m / k), 1e-5);
  EXPECT_NEAR(r.peak_force, v0 * std::sqrt(m * k), 0.5);
  EXPECT_NEAR(r.rebound_velocity, v0 * std::sqrt(0.4), 1e-3);
  const double lost = 0.5 * m * (v0 * v0 - r.rebound_velocity * r.rebound_velocity);
  EXPECT_NEAR(lost / (0.5 * m * v0 * v0), 0.6, 1e-3);
}

TEST(BallDrop, ElasticCushionReturnsAllEnergy) {
  // Never past point 2: the Fig. 4 element is elastic, so the rebound speed equals v0.
  const ForceDeflectionCurve soft{{0.01, 0.05, 0.065}, {1000.0, 5000.0, 10000.0}, 0.0};
  const DropResult r = drop_ball(soft, 2.0, 2.0, 1e-5);  // 4 J < 5 J + 120 J stored to point 2
  EXPECT_LT(r.max_penetration, 0.05);
  EXPECT_NEAR(r.rebound_velocity, 2.0, 1e-4);
}

TEST(BallDrop, DefaultCushionEnergyLossEqualsLoopArea) {
  // data.md §5.2 cushion, 20 kg at 3.5 m/s (122.5 J). Work to point 3 is 1 + 28 + 84 = 113 J, so
  // d_max = 0.065 + x with 10000 x + s x^2 / 2 = 9.5 J, s = 8800/0.015 N/m.
  const double m = 20.0, v0 = 3.5, s = 8800.0 / 0.015;
  const double x = (-10000.0 + std::sqrt(1e8 + 2.0 * s * 9.5)) / s;
  const double d_max = 0.065 + x, f_max = 10000.0 + s * x;
  const DropResult r = drop_ball(kDefaultBottomCushion, m, v0, 1e-5);
  EXPECT_NEAR(r.max_penetration, d_max, 2e-5);
  EXPECT_NEAR(r.peak_force, f_max, 0.005 * f_max);
  // Returned work: Simpson quadrature of the unloading branch min(Fu (d/du)^4, L(d)) written out
  // here from the curve's points (the quartic lies above this convex curve near point 2).
  auto loading = [&](double d) {
    if (d <= 0.01) return 20000.0 * d;
    if (d <= 0.05) return 200.0 + 25000.0 * (d - 0.01);
    return 1200.0 + s * (d - 0.05);
  };
  auto unloading = [&](double d) { return std::min(f_max * std::pow(d / d_max, 4), loading(d)); };
  const int n = 20000;
  double returned = unloading(0.0) + unloading(d_max);
  for (int i = 1; i < n; ++i) returned += (i % 2 ? 4.0 : 2.0) * unloading(d_max * i / n);
  returned *= d_max / (3.0 * n);
  const double rebound = std::sqrt(2.0 * returned / m);
  EXPECT_NEAR(r.rebound_velocity, rebound, 2e-3 * rebound);
  const double lost = 0.5 * m * (v0 * v0 - r.rebound_velocity * r.rebound_velocity);
  EXPECT_NEAR(lost, 0.5 * m * v0 * v0 - returned, 0.01 * (0.5 * m * v0 * v0 - returned));
}

}  // namespace
}  // namespace seatsim
