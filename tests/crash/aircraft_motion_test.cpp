// The non-rotating fast path of integrate_aircraft_motion (every sled test: no angular motion)
// against two independent answers: (1) the general RK4 loop over the full state (position,
// velocity, quaternion, body rate), written out here as it stood before the fast path, which
// must give the same bits at every tabulated point (the fast path claims the same operations in
// the same order); (2) the closed form of a half-sine pulse A sin(pi t/T) from speed v0,
// v(t) = v0 - (A T/pi)(1 - cos(pi t/T)), x(t) = v0 t - (A T/pi)(t - (T/pi) sin(pi t/T)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "../same_bits.hpp"
#include "crash/aircraft_motion.hpp"
#include "crash/pulse.hpp"

namespace seatsim {
namespace aircraft_motion_test {

// The general loop of crash/aircraft_motion.cpp (rotating or not), positions and velocities only.
struct Reference {
  std::vector<Vec3> position, velocity, acceleration;
};

Reference general_rk4(const CrashModel& m, double t_end, double dt) {
  struct S {
    Vec3 p, v;
    Eigen::Vector4d q;
    Vec3 w;
  };
  const Mat3 fixed_rotation = Quat(m.initial_attitude).normalized().toRotationMatrix();
  auto deriv = [&](double t, const S& s) {
    S d;
    d.p = s.v;
    d.v = fixed_rotation * aircraft_linear_acceleration(m, t);
    d.q.setZero();
    d.w.setZero();
    return d;
  };
  auto axpy = [](const S& s, double h, const S& d) { return S{s.p + h * d.p, s.v + h * d.v, s.q + h * d.q, s.w + h * d.w}; };
  const std::size_t n = static_cast<std::size_t>(std::ceil(t_end / dt - 1e-9)) + 1;
  const Quat q0(m.initial_attitude);
  S s{Vec3::Zero(), m.initial_attitude * m.initial_velocity, Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z()),
      m.initial_angular_velocity};
  Reference r;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const S k1 = deriv(t, s);
    r.position.push_back(s.p);
    r.velocity.push_back(s.v);
    r.acceleration.push_back(k1.v);
    if (i + 1 == n) break;
    const S k2 = deriv(t + 0.5 * dt, axpy(s, 0.5 * dt, k1));
    const S k3 = deriv(t + 0.5 * dt, axpy(s, 0.5 * dt, k2));
    const S k4 = deriv(t + dt, axpy(s, dt, k3));
    s.p += dt / 6.0 * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
    s.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  }
  return r;
}

using seatsim::test::same_bits;

CrashModel sled(double peak_g, double duration, double v0) {
  PulseSpec s;
  s.shape = PulseShape::half_sine;
  s.peak = peak_g * kStandardGravity;
  s.duration = duration;
  CrashModel m;
  m.pulse = make_pulse(s);
  m.initial_velocity = Vec3(v0, 0, 0);
  return m;
}

}  // namespace aircraft_motion_test

namespace aircraft_motion_test {
// Points of tr (over 0.2 s at dt) whose position, velocity or acceleration differ in any bit from
// the general loop's; every point when the sizes differ.
std::size_t points_differing_from_general_loop(const CrashModel& m, const AircraftTrajectory& tr, double dt) {
  const Reference r = general_rk4(m, 0.2, dt);
  if (tr.position.size() != r.position.size()) return std::max(tr.position.size(), r.position.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < r.position.size(); ++i)
    differing += !same_bits(tr.position[i], r.position[i]) || !same_bits(tr.velocity[i], r.velocity[i]) ||
                 !same_bits(tr.acceleration[i], r.acceleration[i]);
  return differing;
}
}  // namespace aircraft_motion_test

TEST(AircraftMotion, NonRotatingPathHasTheGeneralLoopsBits) {
  using namespace aircraft_motion_test;
  CrashModel m = sled(21, 0.1, 13.4);
  // A pitched, yawed sled with a vertical table and a sideways initial speed: every component
  // of the rotation and of the velocity in use.
  m.initial_attitude = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY())).toRotationMatrix();
  m.initial_velocity = Vec3(13.4, 0.7, -1.1);
  m.linear_tables[2] = Table{{0.0, 0.02, 0.07}, {0.0, 30.0, -12.0}};
  for (double dt : {1e-5, 3e-5}) {
    const AircraftTrajectory tr = integrate_aircraft_motion(m, 0.2, dt);
    EXPECT_EQ(points_differing_from_general_loop(m, tr, dt), 0u) << "dt " << dt;
    const Quat q = Quat(m.initial_attitude).normalized();
    ASSERT_EQ(tr.attitude.size(), 1u);  // constant: stored once
    EXPECT_EQ(tr.attitude.front().coeffs(), q.coeffs());
    ASSERT_EQ(tr.body_rate.size(), 1u);  // constant: stored once
    EXPECT_EQ(tr.body_rate.front(), Vec3::Zero());
  }
}

// Without acceleration tables the fast path builds the acceleration itself, and on a level sled
// (identity attitude) skips the rotation: the same bits as the general loop for every pulse
// shape, a delayed start, directions with zero components (-0 products) and a yawed sled.
TEST(AircraftMotion, NonRotatingPathWithoutTablesHasTheGeneralLoopsBits) {
  using namespace aircraft_motion_test;
  struct Variant {
    PulseShape shape;
    double azimuth, elevation, yaw, start;
  };
  const Variant variants[] = {{PulseShape::half_sine, 0.0, 0.0, 0.0, 0.0},
                              {PulseShape::half_sine, kPi / 2, 0.0, 0.0, 0.0},  // cos(pi/2) ~ 6e-17, not 0
                              {PulseShape::triangle, 0.3, -0.4, 0.0, 0.013},
                              {PulseShape::trapezoid, kPi, kPi / 2, 0.0, 0.0},
                              {PulseShape::half_sine, 0.0, 0.0, 0.25, 0.0},  // yawed: the product is kept
                              {PulseShape::none, 0.0, 0.0, 0.0, 0.0}};
  for (const Variant& var : variants) {
    PulseSpec s;
    s.shape = var.shape;
    s.azimuth = var.azimuth;
    s.elevation = var.elevation;
    s.start_time = var.start;
    if (var.shape != PulseShape::none) {
      s.peak = 16 * kStandardGravity;
      if (var.shape == PulseShape::trapezoid) s.rise_time = 0.02;
      s.duration = 0.09;
    }
    CrashModel m;
    m.pulse = make_pulse(s);
    m.initial_velocity = Vec3(13.4, 0.0, -0.5);
    m.initial_attitude = Eigen::AngleAxisd(var.yaw, Vec3::UnitZ()).toRotationMatrix();
    for (double dt : {1e-5, 3e-5}) {
      const AircraftTrajectory tr = integrate_aircraft_motion(m, 0.2, dt);
      EXPECT_EQ(points_differing_from_general_loop(m, tr, dt), 0u) << "shape " << to_string(var.shape) << " azimuth " << var.azimuth << " yaw " << var.yaw
                               << " dt " << dt;
    }
  }
}

TEST(AircraftMotion, ConstantAttitudeAndRateStoredOnceEvaluateAsWhenStoredAtEveryPoint) {
  using namespace aircraft_motion_test;
  CrashModel m = sled(16, 0.09, 13.4);
  m.initial_attitude = Eigen::AngleAxisd(0.17, Vec3(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
  const AircraftTrajectory compact = integrate_aircraft_motion(m, 0.2);
  AircraftTrajectory full = compact;
  full.attitude.assign(full.size(), compact.attitude.front());
  full.body_rate.assign(full.size(), compact.body_rate.front());
  std::size_t differing = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double t = 0.2 * k / 20000.0 + 3.3e-7;  // between the tabulated points
    AircraftState a, b;
    evaluate_aircraft(m, compact, t, a);
    evaluate_aircraft(m, full, t, b);
    differing += std::memcmp(a.rotation.data(), b.rotation.data(), sizeof(double) * 9) != 0 ||
                 !same_bits(a.angular_velocity, b.angular_velocity) || !same_bits(a.acceleration, b.acceleration) ||
                 !same_bits(a.position, b.position) || !same_bits(a.velocity, b.velocity);
  }
  EXPECT_EQ(differing, 0u);
}

TEST(AircraftMotion, HalfSineMatchesClosedFormAtEveryPoint) {
  using namespace aircraft_motion_test;
  const double A = 21 * kStandardGravity, T = 0.1, v0 = 13.4;
  const CrashModel m = sled(21, T, v0);
  const AircraftTrajectory tr = integrate_aircraft_motion(m, 0.2);
  double worst_v = 0, worst_x = 0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const double t = tr.time(i), s = std::min(t, T);
    const double v = v0 - A * T / kPi * (1 - std::cos(kPi * s / T));
    const double x = v0 * t - A * T / kPi * (s - T / kPi * std::sin(kPi * s / T)) -
                     (t > T ? (A * T / kPi) * 2 * (t - T) : 0.0);
    worst_v = std::max(worst_v, std::abs(tr.velocity[i].x() - v));
    worst_x = std::max(worst_x, std::abs(tr.position[i].x() - x));
  }
  // RK4 at 10 us: truncation O(dt^4) ~ 1e-13 per unit time on a smooth pulse; the kinks at
  // t = 0 and T (the sine's derivative jumps) leave ~1e-12 m/s. Both far below 1e-9.
  EXPECT_LT(worst_v, 1e-9 * v0);
  EXPECT_LT(worst_x, 1e-10);
}

}  // namespace seatsim
