#include "dynamics/joint_resistance.hpp"

#include <cmath>

#include "math/rotation.hpp"

namespace seatsim {

double compute_stop_moment(const JointResistance& j, double excess) {
  if (excess <= 0.0) return 0.0;
  const double w = j.stop_onset;
  if (excess < w) return j.stop_stiffness * excess * excess / (2.0 * w);
  return j.stop_stiffness * (excess - 0.5 * w);
}

double compute_hinge_resistance(const JointResistance& j, double angle, double rate) {
  double m = -compute_stop_moment(j, angle - j.upper_limit) +
             compute_stop_moment(j, j.lower_limit - angle);
  m -= j.damping * rate;
  // Dummy constant moment, smooth through zero rate: T tanh(rate / rate0).
  if (j.friction_torque > 0.0) m -= j.friction_torque * std::tanh(rate / j.friction_rate);
  return m;
}

Vec3 compute_ball_resistance(const JointResistance& j, const Vec3& phi, const Vec3& w) {
  Vec3 m = -j.damping * w;
  const double angle = phi.norm();
  // The spring acts along the rotation axis: its moment is -dV/d|phi| phi_hat, conservative
  // because d|phi|/dt = phi_hat . w exactly.
  if (angle > 1e-12) m -= compute_stop_moment(j, angle - j.upper_limit) / angle * phi;
  if (j.friction_torque > 0.0) {
    const double rate = w.norm();
    // T tanh(|w| / w0) w_hat, with its limit T w / w0 at rest.
    const double k = rate > 1e-12 ? std::tanh(rate / j.friction_rate) / rate : 1.0 / j.friction_rate;
    m -= j.friction_torque * k * w;
  }
  return m;
}

void compute_joint_resistance(const OccupantModel& model, OccupantData& d) {
  d.joint_resistance.head<6>().setZero();
  for (int jt = 0; jt < kNumJoints; ++jt) {
    const SegmentLayout& L = kSegmentLayout[child_segment(static_cast<Joint>(jt))];
    const JointResistance& r = model.resistance[jt];
    if (L.type == JointType::kHinge) {
      d.joint_resistance[L.v_index] = compute_hinge_resistance(r, d.q[L.q_index], d.v[L.v_index]);
    } else {
      const int qi = L.q_index;
      const Quat qr = Quat(d.q[qi], d.q[qi + 1], d.q[qi + 2], d.q[qi + 3]).normalized();
      d.joint_resistance.segment<3>(L.v_index) = compute_ball_resistance(
          r, rotation_vector_from_quat(qr), d.v.segment<3>(L.v_index));
    }
  }
}

}  // namespace seatsim
