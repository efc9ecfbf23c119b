// Crash pulses and the integrated aircraft motion, against closed forms:
// half-sine velocity change 2AT/pi, triangle AT/2, trapezoid A(T - (tr + tf)/2) (areas of the
// shapes), and the displacement of a constant deceleration, v0 t - a t^2 / 2.
#include <gtest/gtest.h>

#include <cmath>

#include "crash/aircraft_motion.hpp"
#include "crash/pulse.hpp"

namespace seatsim {
namespace pulse_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace pulse_test;
namespace pulse_test {

constexpr double g = kStandardGravity;

TEST(Pulse, HalfSineVelocityChangeIsTwoATOverPi) {
  PulseSpec s;
  s.shape = PulseShape::half_sine;
  s.peak = 21 * g;
  s.duration = 0.1;
  const Pulse p = make_pulse(s);
  const double dv = 2 * 21 * g * 0.1 / kPi;
  EXPECT_NEAR(pulse_velocity_change(p), dv, 1e-12);
  CrashModel m;
  m.pulse = p;
  m.initial_velocity = Vec3(dv, 0, 0);
  const AircraftTrajectory tr = integrate_aircraft_motion(m, 0.15);
  AircraftState a;
  evaluate_aircraft(m, tr, 0.15, a);
  EXPECT_NEAR(a.velocity.x(), 0.0, 1e-9 * dv);  // the pulse removes exactly its velocity change
  // Displacement of a half-sine from rest speed v0: x(T) = v0 T - A T^2 / pi (integral of 2AT/pi... )
  // x(T) = v0 T - integral_0^T (A T/pi)(1 - cos(pi t/T)) dt = v0 T - A T^2 / pi.
  evaluate_aircraft(m, tr, 0.1, a);
  EXPECT_NEAR(a.position.x(), dv * 0.1 - 21 * g * 0.01 / kPi, 1e-9);
}

TEST(Pulse, TwoOfThreeDetermineTheThird) {
  PulseSpec s;
  s.shape = PulseShape::half_sine;
  s.velocity_change = 13.4;
  s.duration = 0.1;
  EXPECT_NEAR(make_pulse(s).peak / g, 13.4 * kPi / (2 * 0.1) / g, 1e-12);  // 21.46 g (data.md 6.1)
  s.duration.reset();
  s.peak = 21.5 * g;
  EXPECT_NEAR(make_pulse(s).duration, 13.4 * kPi / (2 * 21.5 * g), 1e-12);
  s.duration = 0.1;  // three given
  EXPECT_THROW(make_pulse(s), std::invalid_argument);
  PulseSpec one;
  one.shape = PulseShape::triangle;
  one.peak = 16 * g;
  EXPECT_THROW(make_pulse(one), std::invalid_argument);
}

TEST(Pulse, TriangleOf25562Test2) {
  // 14 CFR 25.562(b)(2): 16 g, 44 ft/s; ideal isosceles triangle lasts 2 dv / (G g) = 0.1709 s
  // (criteria.md 5.2).
  PulseSpec s;
  s.shape = PulseShape::triangle;
  s.peak = 16 * g;
  s.velocity_change = 44 * 0.3048;
  const Pulse p = make_pulse(s);
  EXPECT_NEAR(p.duration, 2 * 44 * 0.3048 / (16 * g), 1e-12);
  EXPECT_NEAR(p.duration, 0.1709, 1e-4);
  EXPECT_NEAR(pulse_magnitude(p, p.rise_time), 16 * g, 1e-9);
  CrashModel m;
  m.pulse = p;
  m.initial_velocity = Vec3(44 * 0.3048, 0, 0);
  const AircraftTrajectory tr = integrate_aircraft_motion(m, 0.2);
  AircraftState a;
  evaluate_aircraft(m, tr, 0.2, a);
  EXPECT_NEAR(a.velocity.x(), 0.0, 1e-9 * 44 * 0.3048);  // RK4 at 10 us across the peak's kink
}

TEST(Pulse, TrapezoidArea) {
  PulseSpec s;
  s.shape = PulseShape::trapezoid;
  s.peak = 20 * g;
  s.rise_time = 0.01;
  s.fall_time = 0.02;
  s.velocity_change = 9.1;
  const Pulse p = make_pulse(s);
  EXPECT_NEAR(pulse_velocity_change(p), 9.1, 1e-12);
  EXPECT_NEAR(p.duration, 9.1 / (20 * g) + 0.015, 1e-12);
  // Numerical area by the trapezoid rule on a fine grid (exact for piecewise-linear shapes).
  double area = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double t0 = p.duration * i / n, t1 = p.duration * (i + 1) / n;
    area += 0.5 * (pulse_magnitude(p, t0) + pulse_magnitude(p, t1)) * (t1 - t0);
  }
  EXPECT_NEAR(area, 9.1, 1e-6);
}

TEST(Pulse, DirectionSplitsIntoComponents) {
  // The paper's Bell 222 test: impact vector 60 deg below the longitudinal axis.
  PulseSpec s;
  s.shape = PulseShape::trapezoid;
  s.peak = 20 * g;
  s.rise_time = 0.01;
  s.duration = 0.06;
  s.elevation = -60 * kPi / 180;
  const Pulse p = make_pulse(s);
  CrashModel m;
  m.pulse = p;
  const Vec3 a = aircraft_linear_acceleration(m, 0.03);
  EXPECT_NEAR(a.x(), -20 * g * 0.5, 1e-9);                 // decelerating forward motion
  EXPECT_NEAR(a.z(), 20 * g * std::sqrt(3.0) / 2, 1e-9);   // and the downward motion
}

TEST(AircraftMotion, TablesInterpolateLinearlyAndIntegrate) {
  // A 10 g constant deceleration given as a table for 50 ms: v = v0 - a t, x = v0 t - a t^2/2.
  CrashModel m;
  m.linear_tables[0] = Table{{0.0, 0.05}, {-10 * g, -10 * g}};
  m.initial_velocity = Vec3(10, 0, 0);
  const AircraftTrajectory tr = integrate_aircraft_motion(m, 0.1);
  AircraftState a;
  evaluate_aircraft(m, tr, 0.0333, a);
  EXPECT_NEAR(a.velocity.x(), 10 - 10 * g * 0.0333, 1e-6);
  EXPECT_NEAR(a.position.x(), 10 * 0.0333 - 0.5 * 10 * g * 0.0333 * 0.0333, 1e-8);
}

TEST(AircraftMotion, ConstantRollRateRotatesAttitude) {
  // A constant body rate w about x for time t turns the aircraft by w t (closed form).
  CrashModel m;
  m.initial_angular_velocity = Vec3(2.0, 0, 0);
  const AircraftTrajectory tr = integrate_aircraft_motion(m, 0.5);
  AircraftState a;
  evaluate_aircraft(m, tr, 0.5, a);
  const Mat3 expected = Eigen::AngleAxisd(1.0, Vec3::UnitX()).toRotationMatrix();
  EXPECT_LT((a.rotation - expected).norm(), 1e-9);
}

}  // namespace
}  // namespace seatsim
