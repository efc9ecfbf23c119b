#include "dynamics/inverse_dynamics.hpp"

#include "dynamics/spatial.hpp"
#include "dynamics/subspace_dot.hpp"

namespace seatsim {

namespace {

// tau_i = S_i^T f_i without the structural zeros of S (bit-for-bit the dense dot, subspace_dot.hpp).
inline void project_onto_subspace(const SegmentLayout& L, const Mat6& s, const Vec6& f, VecV& tau) {
  switch (L.nv) {
    case 1: tau[L.v_index] = spatial::subspace_dot<1>(s, 0, f.data()); break;
    case 3:
      for (int k = 0; k < 3; ++k) tau[L.v_index + k] = spatial::subspace_dot<3>(s, k, f.data());
      break;
    default:
      for (int k = 0; k < 6; ++k) tau[L.v_index + k] = spatial::subspace_dot<6>(s, k, f.data());
      break;
  }
}

// R^T x with the sums of Eigen's product of a plain 3 x 3 matrix (the copy Mat3 rt = R^T this
// replaces) and a vector: rows 0 and 1 ((p0 + p1) + p2) as one packet, row 2 p0 + (p1 + p2) as a
// scalar reduction; without materialising R^T (tests/dynamics/rnea_reference_test.cpp).
inline Vec3 transpose_times(const Mat3& r, const Vec3& x) {
  return Vec3((r(0, 0) * x[0] + r(1, 0) * x[1]) + r(2, 0) * x[2],
              (r(0, 1) * x[0] + r(1, 1) * x[1]) + r(2, 1) * x[2],
              r(0, 2) * x[0] + (r(1, 2) * x[1] + r(2, 2) * x[2]));
}

// kZeroVdot: vdot = 0 (the bias forces of forward dynamics), so the S vdot terms, exact zeros, are
// left out.
template <bool kZeroVdot>
void newton_euler(const OccupantModel& model, OccupantData& d, [[maybe_unused]] const VecV& vdot, const Vec3& gravity, VecV& tau) {
  // Forward pass: a_i = iX_p a_p + S_i vdot_i + c_i; f_i = I_i a_i + v_i x* I_i v_i - f_ext - f_g.
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    Vec6 a = d.velocity_bias[i];
    if (L.parent >= 0)
      a += spatial::motion_to_child(d.joint_rotation[i], d.joint_offset[i], d.scratch_acc[L.parent]);
    if constexpr (!kZeroVdot)
      for (int k = 0; k < L.nv; ++k) a += d.motion_subspace[i].col(k) * vdot[L.v_index + k];
    d.scratch_acc[i] = a;

    const SegmentProperties& sp = model.segments[i];
    const Vec6& v = d.body_velocity[i];
    Vec6 iv;
    iv << sp.inertia.cwiseProduct(v.head<3>()), sp.mass * v.tail<3>();
    Vec6 f;
    f << sp.inertia.cwiseProduct(a.head<3>()), sp.mass * a.tail<3>();
    f += spatial::cross_force(v, iv);
    // External wrench and weight, both given in world axes, moved into body axes (origin = CoM).
    const Mat3& rot = d.rotation[i];
    f.head<3>() -= transpose_times(rot, d.external_moment[i]);
    f.tail<3>() -= transpose_times(rot, d.external_force[i] + sp.mass * gravity);
    d.scratch_force[i] = f;
  }
  // Backward pass: tau_i = S_i^T f_i; f_p += iX_p^T f_i.
  for (int i = kNumSegments - 1; i >= 0; --i) {
    const SegmentLayout& L = kSegmentLayout[i];
    const Vec6& f = d.scratch_force[i];
    project_onto_subspace(L, d.motion_subspace[i], f, tau);
    if (L.parent >= 0)
      d.scratch_force[L.parent] += spatial::force_to_parent(d.joint_rotation[i], d.joint_offset[i], f);
  }
}

}  // namespace

void compute_inverse_dynamics(const OccupantModel& model, OccupantData& d, const VecV& vdot,
                              const Vec3& gravity, VecV& tau) {
  newton_euler<false>(model, d, vdot, gravity, tau);
}

void compute_bias_forces(const OccupantModel& model, OccupantData& d, const Vec3& gravity, VecV& tau) {
  newton_euler<true>(model, d, VecV::Zero(), gravity, tau);
}

void compute_accelerations_and_reactions(const OccupantModel& model, OccupantData& d,
                                         const Vec3& gravity) {
  VecV tau;
  compute_inverse_dynamics(model, d, d.vdot, gravity, tau);
  for (int i = 0; i < kNumSegments; ++i) {
    const Vec6& a = d.scratch_acc[i];
    const Vec6& v = d.body_velocity[i];
    d.body_acceleration[i] = a;
    // Classical CoM acceleration from the spatial one: a_lin + w x v (body axes).
    d.acceleration_body[i] = a.tail<3>() + v.head<3>().cross(v.tail<3>());
    d.acceleration[i] = d.rotation[i] * d.acceleration_body[i];
    d.angular_acceleration[i] = d.rotation[i] * a.head<3>();
  }
  // Force across joint j (parent on child, at the child CoM) moved to the joint centre b:
  // n_joint = n_com - b x f.
  for (int j = 0; j < kNumJoints; ++j) {
    const int c = j + 1;
    const Vec6& f = d.scratch_force[c];
    const Vec3& b = model.joints[j].in_child;
    d.reaction[j].force = f.tail<3>();
    d.reaction[j].moment = f.head<3>() - b.cross(f.tail<3>());
  }
}

}  // namespace seatsim
