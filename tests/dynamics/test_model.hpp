#pragma once
// Test-only helpers: an asymmetric random occupant (so no symmetry hides an error), a random
// state, an independently written forward kinematics (world-frame recursion, no spatial algebra)
// and a fixed-step RK4 for the occupant ODE.
#include <random>

#include "dynamics/forward_dynamics.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/occupant_data.hpp"
#include "dynamics/occupant_model.hpp"
#include "math/rotation.hpp"

namespace seatsim::testing {

inline OccupantModel make_random_model(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  OccupantModel m;
  m.name = "random";
  for (SegmentProperties& s : m.segments) {
    s.mass = 2.0 + 4.0 * (u(rng) + 1.0);
    // Principal moments that satisfy the triangle inequality.
    const double a = 0.02 + 0.05 * (u(rng) + 1.0), b = 0.02 + 0.05 * (u(rng) + 1.0);
    const double c = std::abs(a - b) + 0.5 * (a + b - std::abs(a - b)) * (u(rng) + 1.0) * 0.9 + 0.005;
    s.inertia = Vec3(a, b, c);
  }
  for (JointGeometry& g : m.joints) {
    g.in_parent = 0.2 * Vec3(u(rng), u(rng), u(rng));
    g.in_child = 0.2 * Vec3(u(rng), u(rng), u(rng));
  }
  for (JointResistance& r : m.resistance) r = JointResistance{};
  m.stature = 1.75;
  return m;
}

inline void set_random_state(OccupantData& d, unsigned seed, double speed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  d.q.setZero();
  d.q.head<3>() = Vec3(u(rng), u(rng), u(rng));
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    if (L.type == JointType::kHinge) {
      d.q[L.q_index] = 1.5 * u(rng);
    } else {
      const int qi = L.type == JointType::kFree ? 3 : L.q_index;
      const Quat r = quat_from_rotation_vector(1.2 * Vec3(u(rng), u(rng), u(rng)));
      d.q[qi] = r.w();
      d.q[qi + 1] = r.x();
      d.q[qi + 2] = r.y();
      d.q[qi + 3] = r.z();
    }
  }
  for (int k = 0; k < kNv; ++k) d.v[k] = speed * u(rng);
}

// World-frame kinematics written without the library's spatial algebra.
struct WorldKinematics {
  std::array<Mat3, kNumSegments> rotation;
  std::array<Vec3, kNumSegments> position, velocity, angular_velocity;
};

inline WorldKinematics world_kinematics(const OccupantModel& m, const VecQ& q, const VecV& v) {
  WorldKinematics w;
  auto quat = [&](int i) { return Quat(q[i], q[i + 1], q[i + 2], q[i + 3]).normalized(); };
  w.rotation[0] = quat(3).toRotationMatrix();
  w.position[0] = q.head<3>();
  w.velocity[0] = v.head<3>();
  w.angular_velocity[0] = w.rotation[0] * v.segment<3>(3);
  for (int i = 1; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    const int p = L.parent;
    const JointGeometry& g = m.joints[i - 1];
    Mat3 e;
    Vec3 w_rel_child;
    if (L.type == JointType::kBall) {
      e = quat(L.q_index).toRotationMatrix();
      w_rel_child = v.segment<3>(L.v_index);
    } else {
      e = Eigen::AngleAxisd(q[L.q_index], Vec3::UnitY()).toRotationMatrix();
      w_rel_child = Vec3::UnitY() * v[L.v_index];
    }
    w.rotation[i] = w.rotation[p] * e;
    const Vec3 ra = w.rotation[p] * g.in_parent;  // parent CoM -> joint
    const Vec3 rb = w.rotation[i] * g.in_child;   // child CoM -> joint
    w.position[i] = w.position[p] + ra - rb;
    w.angular_velocity[i] = w.angular_velocity[p] + w.rotation[i] * w_rel_child;
    const Vec3 v_joint = w.velocity[p] + w.angular_velocity[p].cross(ra);
    w.velocity[i] = v_joint - w.angular_velocity[i].cross(rb);
  }
  return w;
}

inline double kinetic_energy_independent(const OccupantModel& m, const VecQ& q, const VecV& v) {
  const WorldKinematics w = world_kinematics(m, q, v);
  double t = 0.0;
  for (int i = 0; i < kNumSegments; ++i) {
    const Mat3 iw = w.rotation[i] * m.segments[i].inertia.asDiagonal() * w.rotation[i].transpose();
    t += 0.5 * m.segments[i].mass * w.velocity[i].squaredNorm() +
         0.5 * w.angular_velocity[i].dot(iw * w.angular_velocity[i]);
  }
  return t;
}

// vdot for (q, v) with no external loads.
inline VecV acceleration(const OccupantModel& m, OccupantData& d, const VecQ& q, const VecV& v,
                         const Vec3& gravity) {
  d.q = q;
  d.v = v;
  compute_kinematics(m, d);
  clear_external_wrenches(d);
  compute_forward_dynamics(m, d, gravity);
  return d.vdot;
}

// One classical RK4 step on (q, v) with the exponential map for the positions' increments
// expressed through compute_position_derivative (q is renormalised after the step).
inline void rk4_step(const OccupantModel& m, OccupantData& d, VecQ& q, VecV& v, double h,
                     const Vec3& gravity) {
  VecQ k1q, k2q, k3q, k4q;
  compute_position_derivative(m, q, v, k1q);
  const VecV k1v = acceleration(m, d, q, v, gravity);
  const VecQ q2 = q + 0.5 * h * k1q;
  const VecV v2 = v + 0.5 * h * k1v;
  compute_position_derivative(m, q2, v2, k2q);
  const VecV k2v = acceleration(m, d, q2, v2, gravity);
  const VecQ q3 = q + 0.5 * h * k2q;
  const VecV v3 = v + 0.5 * h * k2v;
  compute_position_derivative(m, q3, v3, k3q);
  const VecV k3v = acceleration(m, d, q3, v3, gravity);
  const VecQ q4 = q + h * k3q;
  const VecV v4 = v + h * k3v;
  compute_position_derivative(m, q4, v4, k4q);
  const VecV k4v = acceleration(m, d, q4, v4, gravity);
  q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  normalize_positions(m, q);
}

}  // namespace seatsim::testing
