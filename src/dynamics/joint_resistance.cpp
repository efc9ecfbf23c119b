#include "dynamics/joint_resistance.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "math/rotation.hpp"

namespace seatsim {

double compute_stop_moment(const JointResistance& j, double excess) {
  if (excess <= 0.0) return 0.0;
  const double w = j.stop_onset;
  if (excess < w) return j.stop_stiffness * excess * excess / (2.0 * w);
  return j.stop_stiffness * (excess - 0.5 * w);
}

// Spring plus dashpot of a stop for an excess and its rate: >= 0 (it only pushes out; a
// dashpot pulling the joint back into the stop as it leaves would be adhesion).
double stop_with_damping(const JointResistance& j, double excess, double excess_rate) {
  if (excess <= 0.0) return 0.0;
  const double ramp = j.stop_onset > 0.0 ? std::min(1.0, excess / j.stop_onset) : 1.0;
  return std::max(0.0, compute_stop_moment(j, excess) + j.stop_damping * ramp * excess_rate);
}

namespace {

// compute_hinge_resistance's body, inlined into the per-joint loop below.
inline double hinge_resistance(const JointResistance& j, double angle, double rate) {
  double m = -stop_with_damping(j, angle - j.upper_limit, rate) + stop_with_damping(j, j.lower_limit - angle, -rate);
  m -= j.damping * rate;
  // Dummy constant moment, smooth through zero rate: T tanh(rate / rate0).
  if (j.friction_torque > 0.0) m -= j.friction_torque * std::tanh(rate / j.friction_rate);
  return m;
}

}  // namespace

double compute_hinge_resistance(const JointResistance& j, double angle, double rate) {
  return hinge_resistance(j, angle, rate);
}

namespace {

// Stop of a ball joint with per-axis limits L_i (by the sign of phi_i): the boundary is the
// ellipsoid s(phi) = |D^-1 phi| = 1, and the stop acts on the excess angle along the ray,
// e = |phi| (1 - 1/s), through the same potential as the isotropic stop, V = W(e), W' = the stop
// moment. The generalised moment is -J_r^-T grad V, J_r^-1 the right-Jacobian inverse of the
// rotation vector (phi' = J_r^-1(phi) w for w in child axes), so the stop is exactly
// conservative; for an isotropic cone grad V is along phi and this is -W'(e) phi_hat.
Vec3 anisotropic_stop_moment(const JointResistance& j, const Vec3& phi, const Vec3& w) {
  const double angle = phi.norm();
  if (!(angle > 1e-12)) return Vec3::Zero();
  Vec3 lim;
  for (int i = 0; i < 3; ++i) lim[i] = phi[i] >= 0.0 ? j.ball_limit_positive[i] : j.ball_limit_negative[i];
  const Vec3 scaled = phi.cwiseQuotient(lim);
  const double s = scaled.norm();
  if (s <= 1.0) return Vec3::Zero();
  const double excess = angle * (1.0 - 1.0 / s);
  const Vec3 grad_s = scaled.cwiseQuotient(lim) / s;
  const Vec3 grad_e = (1.0 - 1.0 / s) * (phi / angle) + (angle / (s * s)) * grad_s;
  // J_r^-T = I - [phi]x / 2 + c [phi]x^2, c = 1/theta^2 - (1 + cos theta) / (2 theta sin theta).
  // (The rotation vector's angle is at most pi; near pi, where the coefficient has a removable
  // 0/0, sin is floored: a joint that far past a stop is lost anyway.)
  const double c = 1.0 / (angle * angle) - (1.0 + std::cos(angle)) / (2.0 * angle * std::max(std::sin(angle), 1e-9));
  const Vec3 px = phi.cross(grad_e);
  const Vec3 jt_grad = grad_e - 0.5 * px + c * phi.cross(px);
  // The excess grows at de/dt = grad_e . phi' = (J_r^-T grad_e) . w.
  return -stop_with_damping(j, excess, jt_grad.dot(w)) * jt_grad;
}

}  // namespace

namespace {

// The dummy's constant moment T tanh(|w| / w0) w_hat, with its limit T w / w0 at rest.
void subtract_ball_friction(const JointResistance& j, const Vec3& w, Vec3& m) {
  if (j.friction_torque > 0.0) {
    const double rate = w.norm();
    const double k = rate > 1e-12 ? std::tanh(rate / j.friction_rate) / rate : 1.0 / j.friction_rate;
    m -= j.friction_torque * k * w;
  }
}

bool has_anisotropic_stop(const JointResistance& j) {
  return j.ball_limit_positive.minCoeff() > 0.0 && j.ball_limit_negative.minCoeff() > 0.0;
}

}  // namespace

Vec3 compute_ball_resistance(const JointResistance& j, const Vec3& phi, const Vec3& w) {
  Vec3 m = -j.damping * w;
  const double angle = phi.norm();
  if (has_anisotropic_stop(j)) {
    m += anisotropic_stop_moment(j, phi, w);
  } else if (angle > 1e-12) {
    // The spring acts along the rotation axis: its moment is -dV/d|phi| phi_hat, conservative
    // because d|phi|/dt = phi_hat . w exactly (and that is the excess rate of the dashpot).
    const Vec3 axis = phi / angle;
    m -= stop_with_damping(j, angle - j.upper_limit, axis.dot(w)) * axis;
  }
  subtract_ball_friction(j, w, m);
  return m;
}

namespace {

// An upper bound of cos x on [0, pi]: its Taylor polynomial to x^8 / 8!, an alternating series
// whose terms decrease there (x^2 / ((2k + 1)(2k + 2)) < 1 for k >= 4), so stopping after a
// positive term overestimates: cos x <= S_8(x), within 3e-4 at x = 2, 2.4e-2 at pi.
double cos_upper_bound(double x) {
  const double x2 = x * x;
  return 1.0 - 0.5 * x2 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0)));
}

// A ball joint's stop certainly adds nothing at the rotation of the quaternion (qw, qv) (any
// norm), so its rotation vector (a normalisation, an atan2, a square root and a division) is not
// needed. The angle theta = 2 atan2(|qv|, |qw|) has cos theta = (qw^2 - |qv|^2) / (qw^2 + |qv|^2),
// and theta < L when that exceeds cos_upper_bound(L) by a margin of 1e-9, far above the rounding
// here and in the full path's atan2 (~1e-15). For the per-axis stop, |D^-1 phi| <= |phi| / min L_i,
// so below the smallest of the six limits its s stays < 1; a limit >= pi is never exceeded (theta
// <= pi). Rotations under 1e-6 |qw| (and qw = 0, NaN) take the full path: there the isotropic
// branch's angle > 1e-12 test decides.
bool ball_stop_certainly_inactive(const JointResistance& j, bool anisotropic, double qw, const Vec3& qv) {
  const double w2 = qw * qw, s2 = qv.squaredNorm();
  if (!(w2 > 0.0) || !(s2 > 1e-12 * w2)) return false;
  const double limit = anisotropic ? std::min(j.ball_limit_positive.minCoeff(), j.ball_limit_negative.minCoeff())
                                   : j.upper_limit;
  if (!(limit > 0.0)) return false;
  if (limit >= kPi) return true;
  const double n2 = w2 + s2;
  return (w2 - s2) - cos_upper_bound(limit) * n2 > 1e-9 * n2;
}

// compute_ball_resistance's result, bit for bit, when ball_stop_certainly_inactive: the damping,
// the inactive stop's exact contribution and the friction. An inactive stop still adds zeros: the
// per-axis one + (0, 0, 0), the isotropic one - 0 * phi_hat, whose zeros carry the signs of
// phi = (angle / |u|) u, u = the quaternion's vector part in the hemisphere qw >= 0 (so a -0
// of the damping moment comes out as the full path leaves it; the normalisation keeps signs).
Vec3 ball_resistance_inside_stop(const JointResistance& j, bool anisotropic, double qw, const Vec3& qv,
                                 const Vec3& w) {
  Vec3 m = -j.damping * w;
  if (anisotropic) {
    m += Vec3::Zero();
  } else {
    // The hemisphere flip exactly as rotation_vector_from_quat does it (Eigen's AVX negation of
    // four coefficients is 0 - x, so a flipped zero comes out +0, its SSE2 one flips the sign).
    Quat q(qw, qv.x(), qv.y(), qv.z());
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const Vec3 u = q.vec();
    for (int i = 0; i < 3; ++i) m[i] -= std::copysign(0.0, u[i]);
  }
  subtract_ball_friction(j, w, m);
  return m;
}

}  // namespace

namespace {

// Joint J's resistance, its layout a compile-time constant (no per-joint type branch or index loads).
template <int J>
inline void joint_resistance_at(const OccupantModel& model, OccupantData& d) {
  constexpr SegmentLayout L = kSegmentLayout[child_segment(static_cast<Joint>(J))];
  const JointResistance& r = model.resistance[J];
  if constexpr (L.type == JointType::kHinge) {
    d.joint_resistance[L.v_index] = hinge_resistance(r, d.q[L.q_index], d.v[L.v_index]);
  } else {
    constexpr int qi = L.q_index;
    const Vec3 w = d.v.segment<3>(L.v_index);
    const bool anisotropic = has_anisotropic_stop(r);
    const Vec3 qv(d.q[qi + 1], d.q[qi + 2], d.q[qi + 3]);
    if (ball_stop_certainly_inactive(r, anisotropic, d.q[qi], qv)) {
      d.joint_resistance.segment<3>(L.v_index) = ball_resistance_inside_stop(r, anisotropic, d.q[qi], qv, w);
    } else {
      const Quat qr = Quat(d.q[qi], d.q[qi + 1], d.q[qi + 2], d.q[qi + 3]).normalized();
      d.joint_resistance.segment<3>(L.v_index) = compute_ball_resistance(r, rotation_vector_from_quat(qr), w);
    }
  }
}

template <int... J>
inline void joint_resistance_all(const OccupantModel& model, OccupantData& d, std::integer_sequence<int, J...>) {
  (joint_resistance_at<J>(model, d), ...);
}

}  // namespace

void compute_joint_resistance(const OccupantModel& model, OccupantData& d) {
  d.joint_resistance.head<6>().setZero();
  joint_resistance_all(model, d, std::make_integer_sequence<int, kNumJoints>{});
}

}  // namespace seatsim
