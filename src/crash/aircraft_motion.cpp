#include "crash/aircraft_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
// Ones on the diagonal, zeros (of either sign) elsewhere.
bool is_identity(const Mat3& r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (r(i, j) != (i == j ? 1.0 : 0.0)) return false;
  return true;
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
  // Without angular motion (no angular tables, no initial rate: every 14 CFR xx.562 sled test)
  // the attitude stays q0, so its rotation is built once and the quaternion is not integrated.
  bool rotating = !m.initial_angular_velocity.isZero(0.0);
  for (const Table& tb : m.angular_tables)
    for (double y : tb.y) rotating = rotating || y != 0.0;
  const Quat q_fixed = Quat(m.initial_attitude).normalized();
  const Mat3 fixed_rotation = q_fixed.toRotationMatrix();
  // RK4's second and third stages sample the pulse at the same time: evaluate it once.
  double cached_t = std::numeric_limits<double>::quiet_NaN();
  Vec3 cached_a = Vec3::Zero();
  auto linear_acceleration = [&](double t) {
    if (t != cached_t) {
      cached_t = t;
      cached_a = aircraft_linear_acceleration(m, t);
    }
    return cached_a;
  };
  auto deriv = [&](double t, const S& s) {
    S d;
    d.p = s.v;
    if (rotating) {
      d.v = rotation(s.q) * linear_acceleration(t);
      d.q = quat_rate(s.q, s.w);
      d.w = aircraft_angular_acceleration(m, t);
    } else {
      d.v = fixed_rotation * linear_acceleration(t);
      d.q.setZero();
      d.w.setZero();
    }
    return d;
  };
  auto axpy = [](const S& s, double h, const S& d) {
    return S{s.p + h * d.p, s.v + h * d.v, s.q + h * d.q, s.w + h * d.w};
  };
  const std::size_t n = static_cast<std::size_t>(std::ceil(t_end / dt - 1e-9)) + 1;
  AircraftTrajectory tr;
  tr.dt = dt;
  // Reserved up front: a 0.2 s case at 10 us is 20 001 points per column, and growing the
  // columns by doubling was a third of a sweep run's set-up time (bench_sweep_overhead).
  tr.position.reserve(n);
  tr.velocity.reserve(n);
  tr.acceleration.reserve(n);
  tr.attitude.reserve(rotating ? n : 1);
  tr.body_rate.reserve(rotating ? n : 1);
  if (!rotating) {
    // The same RK4 with only p and v (the attitude is q_fixed, the rate stays the initial one):
    // each stored number comes from the same floating-point operations in the same order as in
    // the general loop below (no FMA: -ffp-contract=off), so the same bits, at a third of the
    // cost; tests/crash compare the two loops bit for bit. Here k1.p = v, k2.p = v + h k1.v,
    // k3.p = v + h k2.v, k4.p = v + dt k3.v, and k3.v = k2.v (the same time).
    // One entry each: the attitude and rate of every point (evaluate_aircraft); a constant
    // column at 10 us was 480 kB of pages faulted in on every run.
    tr.attitude.push_back(q_fixed);
    tr.body_rate.push_back(m.initial_angular_velocity);
    // The inertial acceleration, fixed_rotation * aircraft_linear_acceleration(m, t) bit for bit
    // but with the per-call work hoisted. Without linear tables each table term is the literal
    // + 0.0 (table_value of an empty table), so no component is -0; then, when the rotation is
    // the identity (level sled, no yaw) and the components finite, each product sum
    // 1 * a_i + 0 * a_j + 0 * a_k is a_i exactly, and the product is skipped.
    const bool no_tables = m.linear_tables[0].x.empty() && m.linear_tables[1].x.empty() && m.linear_tables[2].x.empty();
    const bool identity = no_tables && is_identity(fixed_rotation) && m.pulse.impact_direction.allFinite();
    const Vec3 direction = m.pulse.impact_direction;
    auto acceleration = [&](double t) __attribute__((always_inline)) -> Vec3 {
      if (!no_tables) return fixed_rotation * aircraft_linear_acceleration(m, t);
      const double magnitude = pulse_magnitude(m.pulse, t);
      Vec3 a = -magnitude * direction;
      for (int k = 0; k < 3; ++k) a[k] += 0.0;  // table_value of an empty table (turns -0 into +0)
      if (identity && std::isfinite(magnitude)) return a;
      return fixed_rotation * a;
    };
    Vec3 p = Vec3::Zero(), v = m.initial_attitude * m.initial_velocity;
    const double h = 0.5 * dt, sixth = dt / 6.0;
    // A pure function of t: the last step's t + dt is often this step's t (the same bits), and
    // then its value is this step's first.
    double t_end = std::numeric_limits<double>::quiet_NaN();
    Vec3 a_end = Vec3::Zero();
    // Sized at once and written through pointers: Vec3's default constructor writes nothing, so
    // the resize touches no page, and the loop has no capacity checks.
    tr.position.resize(n);
    tr.velocity.resize(n);
    tr.acceleration.resize(n);
    Vec3* const pos = tr.position.data();
    Vec3* const vel = tr.velocity.data();
    Vec3* const acc = tr.acceleration.data();
    for (std::size_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) * dt;
      const Vec3 a1 = t == t_end ? a_end : acceleration(t);
      pos[i] = p;
      vel[i] = v;
      acc[i] = a1;
      if (i + 1 == n) break;
      const Vec3 p2 = v + h * a1;
      const Vec3 a2 = acceleration(t + 0.5 * dt);
      const Vec3 p3 = v + h * a2;
      const Vec3 p4 = v + dt * a2;
      t_end = t + dt;
      const Vec3 a4 = a_end = acceleration(t_end);
      p += sixth * (v + 2.0 * p2 + 2.0 * p3 + p4);
      v += sixth * (a1 + 2.0 * a2 + 2.0 * a2 + a4);
    }
    return tr;
  }
  const Quat q0(m.initial_attitude);
  S s{Vec3::Zero(), m.initial_attitude * m.initial_velocity, Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z()),
      m.initial_angular_velocity};
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const Quat q = rotating ? Quat(s.q[0], s.q[1], s.q[2], s.q[3]).normalized() : q_fixed;
    // The first RK4 stage is the derivative at the tabulated point: its v' is the inertial
    // acceleration stored there (the same operations, so the same bits).
    const S k1 = deriv(t, s);
    tr.position.push_back(s.p);
    tr.velocity.push_back(s.v);
    tr.acceleration.push_back(k1.v);
    tr.attitude.push_back(q);
    tr.body_rate.push_back(s.w);
    if (i + 1 == n) break;
    const S k2 = deriv(t + 0.5 * dt, axpy(s, 0.5 * dt, k1));
    const S k3 = deriv(t + 0.5 * dt, axpy(s, 0.5 * dt, k2));
    const S k4 = deriv(t + dt, axpy(s, dt, k3));
    s.p += dt / 6.0 * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
    s.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    if (!rotating) continue;
    s.q += dt / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
    s.q.normalize();
    s.w += dt / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
  }
  return tr;
}

void evaluate_aircraft(const CrashModel& m, const AircraftTrajectory& tr, double t, AircraftState& out) {
  const std::size_t n = tr.size();
  const double tc = std::clamp(t, tr.time(0), tr.time(n - 1));
  std::size_t i = static_cast<std::size_t>(std::floor(tc / tr.dt));
  if (i + 1 >= n) i = n >= 2 ? n - 2 : 0;
  const std::size_t j = std::min(i + 1, n - 1);
  const double ti = tr.time(i);
  const double h = tr.time(j) - ti;
  const double s = h > 0 ? (tc - ti) / h : 0.0;
  // Cubic Hermite basis on [0, 1].
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  out.t = t;
  out.position = h00 * tr.position[i] + h10 * h * tr.velocity[i] + h01 * tr.position[j] + h11 * h * tr.velocity[j];
  out.velocity =
      h00 * tr.velocity[i] + h10 * h * tr.acceleration[i] + h01 * tr.velocity[j] + h11 * h * tr.acceleration[j];
  // A single attitude is that of every point (no angular motion): the same slerp of two equal
  // quaternions as when it was stored at each point, so the same bits.
  const std::size_t qi = tr.attitude.size() == 1 ? 0 : i, qj = tr.attitude.size() == 1 ? 0 : j;
  const Quat q = tr.attitude[qi].slerp(s, tr.attitude[qj]);
  out.rotation = q.toRotationMatrix();
  const std::size_t wi = tr.body_rate.size() == 1 ? 0 : i, wj = tr.body_rate.size() == 1 ? 0 : j;
  const Vec3 w_body = (1 - s) * tr.body_rate[wi] + s * tr.body_rate[wj];
  out.angular_velocity = out.rotation * w_body;
  out.body_acceleration = aircraft_linear_acceleration(m, tc);
  out.acceleration = out.rotation * out.body_acceleration;
}

}  // namespace seatsim
