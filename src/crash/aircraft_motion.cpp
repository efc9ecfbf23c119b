#include "crash/aircraft_motion.hpp"

#include <algorithm>
#include <cmath>

namespace seatsim {
namespace {
double table_value(const Table& tb, double t) {
  if (tb.x.empty() || t < tb.x.front() || t > tb.x.back()) return 0.0;
  return interpolate(tb, t);
}

// Quaternion rate for body-axis angular velocity w: q' = q * (0, w) / 2.
Eigen::Vector4d quat_rate(const Eigen::Vector4d& q, const Vec3& w) {
  const Quat qq(q[0], q[1], q[2], q[3]);
  const Quat r = qq * Quat(0.0, w.x(), w.y(), w.z());
  return 0.5 * Eigen::Vector4d(r.w(), r.x(), r.y(), r.z());
}
}  // namespace

Vec3 aircraft_linear_acceleration(const CrashModel& m, double t) {
  Vec3 a = -pulse_magnitude(m.pulse, t) * m.pulse.impact_direction;
  for (int i = 0; i < 3; ++i) a[i] += table_value(m.linear_tables[static_cast<std::size_t>(i)], t);
  return a;
}

Vec3 aircraft_angular_acceleration(const CrashModel& m, double t) {
  Vec3 a;
  for (int i = 0; i < 3; ++i) a[i] = table_value(m.angular_tables[static_cast<std::size_t>(i)], t);
  return a;
}

AircraftTrajectory integrate_aircraft_motion(const CrashModel& m, double t_end, double dt) {
  // State: position p (inertial), velocity v (inertial), attitude quaternion q (w, x, y, z),
  // body rate w (aircraft axes). p' = v, v' = R(q) a_body(t), q' = q (0, w)/2, w' = alpha(t).
  struct S {
    Vec3 p, v;
    Eigen::Vector4d q;
    Vec3 w;
  };
  auto rotation = [](const Eigen::Vector4d& q) { return Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix(); };
  auto deriv = [&](double t, const S& s) {
    S d;
    d.p = s.v;
    d.v = rotation(s.q) * aircraft_linear_acceleration(m, t);
    d.q = quat_rate(s.q, s.w);
    d.w = aircraft_angular_acceleration(m, t);
    return d;
  };
  auto axpy = [](const S& s, double h, const S& d) {
    return S{s.p + h * d.p, s.v + h * d.v, s.q + h * d.q, s.w + h * d.w};
  };
  const std::size_t n = static_cast<std::size_t>(std::ceil(t_end / dt - 1e-9)) + 1;
  AircraftTrajectory tr;
  tr.dt = dt;
  tr.t.reserve(n);
  const Quat q0(m.initial_attitude);
  S s{Vec3::Zero(), m.initial_attitude * m.initial_velocity, Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z()),
      m.initial_angular_velocity};
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const Quat q = Quat(s.q[0], s.q[1], s.q[2], s.q[3]).normalized();
    tr.t.push_back(t);
    tr.position.push_back(s.p);
    tr.velocity.push_back(s.v);
    tr.acceleration.push_back(q.toRotationMatrix() * aircraft_linear_acceleration(m, t));
    tr.attitude.push_back(q);
    tr.body_rate.push_back(s.w);
    if (i + 1 == n) break;
    const S k1 = deriv(t, s);
    const S k2 = deriv(t + 0.5 * dt, axpy(s, 0.5 * dt, k1));
    const S k3 = deriv(t + 0.5 * dt, axpy(s, 0.5 * dt, k2));
    const S k4 = deriv(t + dt, axpy(s, dt, k3));
    s.p += dt / 6.0 * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
    s.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    s.q += dt / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
    s.q.normalize();
    s.w += dt / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
  }
  return tr;
}

void evaluate_aircraft(const CrashModel& m, const AircraftTrajectory& tr, double t, AircraftState& out) {
  const double tc = std::clamp(t, tr.t.front(), tr.t.back());
  std::size_t i = static_cast<std::size_t>(std::floor(tc / tr.dt));
  if (i + 1 >= tr.t.size()) i = tr.t.size() >= 2 ? tr.t.size() - 2 : 0;
  const std::size_t j = std::min(i + 1, tr.t.size() - 1);
  const double h = tr.t[j] - tr.t[i];
  const double s = h > 0 ? (tc - tr.t[i]) / h : 0.0;
  // Cubic Hermite basis on [0, 1].
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  out.t = t;
  out.position = h00 * tr.position[i] + h10 * h * tr.velocity[i] + h01 * tr.position[j] + h11 * h * tr.velocity[j];
  out.velocity =
      h00 * tr.velocity[i] + h10 * h * tr.acceleration[i] + h01 * tr.velocity[j] + h11 * h * tr.acceleration[j];
  const Quat q = tr.attitude[i].slerp(s, tr.attitude[j]);
  out.rotation = q.toRotationMatrix();
  const Vec3 w_body = (1 - s) * tr.body_rate[i] + s * tr.body_rate[j];
  out.angular_velocity = out.rotation * w_body;
  out.body_acceleration = aircraft_linear_acceleration(m, tc);
  out.acceleration = out.rotation * out.body_acceleration;
}

}  // namespace seatsim
