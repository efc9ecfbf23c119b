#include "dynamics/inverse_dynamics.hpp"

#include "dynamics/spatial.hpp"

namespace seatsim {

void compute_inverse_dynamics(const OccupantModel& model, OccupantData& d, const VecV& vdot,
                              const Vec3& gravity, VecV& tau) {
  // Forward pass: a_i = iX_p a_p + S_i vdot_i + c_i; f_i = I_i a_i + v_i x* I_i v_i - f_ext - f_g.
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    const Mat6& s = d.motion_subspace[i];
    Vec6 a = d.velocity_bias[i];
    if (L.parent >= 0)
      a += spatial::motion_to_child(d.joint_rotation[i], d.joint_offset[i], d.scratch_acc[L.parent]);
    for (int k = 0; k < L.nv; ++k) a += s.col(k) * vdot[L.v_index + k];
    d.scratch_acc[i] = a;

    const SegmentProperties& sp = model.segments[i];
    const Vec6& v = d.body_velocity[i];
    Vec6 iv;
    iv << sp.inertia.cwiseProduct(v.head<3>()), sp.mass * v.tail<3>();
    Vec6 f;
    f << sp.inertia.cwiseProduct(a.head<3>()), sp.mass * a.tail<3>();
    f += spatial::cross_force(v, iv);
    // External wrench and weight, both given in world axes, moved into body axes (origin = CoM).
    const Mat3 rt = d.rotation[i].transpose();
    f.head<3>() -= rt * d.external_moment[i];
    f.tail<3>() -= rt * (d.external_force[i] + sp.mass * gravity);
    d.scratch_force[i] = f;
  }
  // Backward pass: tau_i = S_i^T f_i; f_p += iX_p^T f_i.
  for (int i = kNumSegments - 1; i >= 0; --i) {
    const SegmentLayout& L = kSegmentLayout[i];
    const Vec6& f = d.scratch_force[i];
    for (int k = 0; k < L.nv; ++k) tau[L.v_index + k] = d.motion_subspace[i].col(k).dot(f);
    if (L.parent >= 0)
      d.scratch_force[L.parent] += spatial::force_to_parent(d.joint_rotation[i], d.joint_offset[i], f);
  }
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
