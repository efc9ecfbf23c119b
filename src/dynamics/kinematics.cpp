#include "dynamics/kinematics.hpp"

#include "dynamics/lanes4.hpp"
#include "dynamics/spatial.hpp"
#include "math/rotation.hpp"

namespace seatsim {
namespace {

Quat quat_at(const VecQ& q, int i) { return Quat(q[i], q[i + 1], q[i + 2], q[i + 3]); }

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// Segment i alone (the trunk: pelvis, chest, neck, head).
void segment_kinematics(const OccupantModel& model, OccupantData& d, int i) {
  const SegmentLayout& L = kSegmentLayout[i];
  // S_i: only its first nv columns are ever read (occupant_data.hpp), and each branch below
  // writes all of them, so the rest is not cleared.
  Mat6& s = d.motion_subspace[i];
  if (L.type == JointType::kFree) {
    // Pelvis: world-axes translation rate, body-axes angular velocity.
    const Mat3 r = quat_at(d.q, 3).normalized().toRotationMatrix();
    d.joint_rotation[0] = r;
    d.joint_offset[0] = d.q.head<3>();
    d.rotation[0] = r;
    d.position[0] = d.q.head<3>();
    const Vec3 w = d.v.segment<3>(3);
    const Vec3 u = r.transpose() * d.v.head<3>();
    d.body_velocity[0].head<3>() = w;  // (not `<< w, u`: GCC 12 -mavx sees a false 32-byte over-read)
    d.body_velocity[0].tail<3>() = u;
    s.block<3, 3>(0, 0).setZero();
    s.block<3, 3>(3, 0) = r.transpose();
    s.block<3, 3>(0, 3).setIdentity();
    s.block<3, 3>(3, 3).setZero();
    // d/dt(R^T v_world) = R^T a_world - w x (R^T v_world).
    d.velocity_bias[0] << Vec3::Zero(), -w.cross(u);
  } else {
    const int p = L.parent;
    const JointGeometry& g = model.joints[i - 1];
    Mat3 e;
    Vec6 vj;
    if (L.type == JointType::kBall) {
      e = quat_at(d.q, L.q_index).normalized().toRotationMatrix();
      const Vec3 w = d.v.segment<3>(L.v_index);
      s.block<3, 3>(0, 0).setIdentity();
      s.block<3, 3>(3, 0) = skew(g.in_child);  // rotation about the joint centre b: v = b x w
      vj.head<3>() = w;
      vj.tail<3>() = g.in_child.cross(w);
    } else {
      e = rotation_y(d.q[L.q_index]);
      const Vec3 ey = Vec3::UnitY();
      s.col(0).head<3>() = ey;
      s.col(0).tail<3>() = g.in_child.cross(ey);
      vj = s.col(0) * d.v[L.v_index];
    }
    const Vec3 r = g.in_parent - e * g.in_child;
    d.joint_rotation[i] = e;
    d.joint_offset[i] = r;
    d.rotation[i] = d.rotation[p] * e;
    d.position[i] = d.position[p] + d.rotation[p] * r;
    d.body_velocity[i] = spatial::motion_to_child(e, r, d.body_velocity[p]) + vj;
    // S is constant in body axes, so the velocity-product term is v_i x (S qdot).
    d.velocity_bias[i] = spatial::cross_motion(d.body_velocity[i], vj);
  }
  d.angular_velocity[i] = d.rotation[i] * d.body_velocity[i].head<3>();
  d.velocity[i] = d.rotation[i] * d.body_velocity[i].tail<3>();
}

// The limbs four at a time (lanes4.hpp): the upper arms and thighs (ball joints), then the
// forearms and lower legs (hinges), each lane the operations of segment_kinematics for its segment.

template <JointType kType>
void limb_kinematics(const OccupantModel& model, OccupantData& d, const lanes4::Segments& seg) {
  using namespace lanes4;
  Segments par;
  V3 b, ip, jw, ju;  // in_child, in_parent, v_J = S qdot (angular, linear)
  for (int l = 0; l < 4; ++l) {
    const int i = seg[l];
    const SegmentLayout& L = kSegmentLayout[i];
    const JointGeometry& g = model.joints[i - 1];
    par[l] = L.parent;
    for (int k = 0; k < 3; ++k) {
      b.c[k][l] = g.in_child[k];
      ip.c[k][l] = g.in_parent[k];
    }
    Mat6& s = d.motion_subspace[i];
    if constexpr (kType == JointType::kBall) {
      d.joint_rotation[i] = quat_at(d.q, L.q_index).normalized().toRotationMatrix();
      s.block<3, 3>(0, 0).setIdentity();
      s.block<3, 3>(3, 0) = skew(g.in_child);  // rotation about the joint centre b: v = b x w
      for (int k = 0; k < 3; ++k) jw.c[k][l] = d.v[L.v_index + k];
    } else {
      d.joint_rotation[i] = rotation_y(d.q[L.q_index]);
      const Vec3 ey = Vec3::UnitY();
      s.col(0).head<3>() = ey;
      s.col(0).tail<3>() = g.in_child.cross(ey);
      const double qd = d.v[L.v_index];
      for (int k = 0; k < 3; ++k) {
        jw.c[k][l] = s(k, 0) * qd;
        ju.c[k][l] = s(3 + k, 0) * qd;
      }
    }
  }
  if constexpr (kType == JointType::kBall) ju = cross(b, jw);
  const M3 e = gather_m3(d.joint_rotation, seg);
  const V3 r = ip - times(e, b);
  scatter3(d.joint_offset, seg, r);
  const M3 rp = gather_m3(d.rotation, par);
  const M3 ri = times(rp, e);
  scatter_m3(d.rotation, seg, ri);
  scatter3(d.position, seg, gather3(d.position, par) + times(rp, r));
  const V3 wp = gather3(d.body_velocity, par, 0), up = gather3(d.body_velocity, par, 3);
  const V3 wi = transpose_times(e, wp) + jw;
  const V3 ui = transpose_times(e, up - cross(r, wp)) + ju;
  scatter3(d.body_velocity, seg, wi, 0);
  scatter3(d.body_velocity, seg, ui, 3);
  // S is constant in body axes, so the velocity-product term is v_i x (S qdot).
  scatter3(d.velocity_bias, seg, cross(wi, jw), 0);
  scatter3(d.velocity_bias, seg, cross(wi, ju) + cross(ui, jw), 3);
  scatter3(d.angular_velocity, seg, times(ri, wi));
  scatter3(d.velocity, seg, times(ri, ui));
}

}  // namespace

void compute_kinematics(const OccupantModel& model, OccupantData& d) {
  for (int i = 0; i < lanes4::kTrunkSegments; ++i) segment_kinematics(model, d, i);
  limb_kinematics<JointType::kBall>(model, d, lanes4::kLimbBalls);
  limb_kinematics<JointType::kHinge>(model, d, lanes4::kLimbHinges);
}

void compute_position_derivative(const OccupantModel&, const VecQ& q, const VecV& v,
                                 VecQ& qdot) {
  qdot.head<3>() = v.head<3>();
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    if (L.type == JointType::kHinge) {
      qdot[L.q_index] = v[L.v_index];
      continue;
    }
    const int qi = L.type == JointType::kFree ? 3 : L.q_index;
    const int vi = L.type == JointType::kFree ? 3 : L.v_index;
    const Quat a = quat_at(q, qi);
    const Quat w(0.0, v[vi], v[vi + 1], v[vi + 2]);
    const Quat r = a * w;  // q' = 1/2 q (x) (0, w), w in the rotated (child) axes
    qdot[qi] = 0.5 * r.w();
    qdot[qi + 1] = 0.5 * r.x();
    qdot[qi + 2] = 0.5 * r.y();
    qdot[qi + 3] = 0.5 * r.z();
  }
}

void normalize_positions(const OccupantModel&, VecQ& q) {
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    if (L.type == JointType::kHinge) continue;
    const int qi = L.type == JointType::kFree ? 3 : L.q_index;
    q.segment<4>(qi).normalize();
  }
}

void integrate_positions(const OccupantModel&, VecQ& q, const VecV& v, double dt) {
  q.head<3>() += dt * v.head<3>();
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    if (L.type == JointType::kHinge) {
      q[L.q_index] += dt * v[L.v_index];
      continue;
    }
    const int qi = L.type == JointType::kFree ? 3 : L.q_index;
    const int vi = L.type == JointType::kFree ? 3 : L.v_index;
    const Quat r = (quat_at(q, qi) * quat_from_rotation_vector(dt * v.segment<3>(vi))).normalized();
    q[qi] = r.w();
    q[qi + 1] = r.x();
    q[qi + 2] = r.y();
    q[qi + 3] = r.z();
  }
}

void clear_external_wrenches(OccupantData& d) {
  for (int i = 0; i < kNumSegments; ++i) {
    d.external_force[i].setZero();
    d.external_moment[i].setZero();
  }
}

void add_force_at_point(OccupantData& d, int segment, const Vec3& point, const Vec3& force) {
  d.external_force[segment] += force;
  d.external_moment[segment] += (point - d.position[segment]).cross(force);
}

void add_wrench(OccupantData& d, int segment, const Vec3& force, const Vec3& moment) {
  d.external_force[segment] += force;
  d.external_moment[segment] += moment;
}

}  // namespace seatsim
