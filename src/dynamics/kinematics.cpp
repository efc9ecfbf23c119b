#include "dynamics/kinematics.hpp"

#include <utility>

#include "dynamics/hinge_rotation.hpp"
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
    // (Halves assigned: a comma initializer writes through out-of-line dynamic-size blocks.)
    d.velocity_bias[0].head<3>().setZero();
    d.velocity_bias[0].tail<3>() = -w.cross(u);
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
      double sn, cs;
      sine_cosine(d.q[L.q_index], sn, cs);
      set_hinge_rotation(cs, sn, e);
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

// The limbs four at a time (lanes4.hpp): the upper arms and thighs (ball joints on the trunk),
// then the forearm or lower leg on each of them (hinges), each lane the operations of
// segment_kinematics for its segment, in its order; the hinges' parents are the ball lanes
// themselves, so their motion is used straight from the packs.
struct LimbMotion {
  lanes4::M3 rotation;
  lanes4::V3 position, w, u;  // CoM position (world), spatial velocity (body axes)
};

// Everything of segment_kinematics after E and S for four segments: r = in_parent - E b;
// R = R_p E; x = x_p + R_p r; v = [E^T w_p; E^T (u_p - r x w_p)] + v_J; c = v x v_J; R w, R u.
// Each also kept packed in `packs` (OccupantData::limb_packs) for the RNEA.
[[gnu::always_inline]] inline LimbMotion limb_motion(OccupantData& d, LimbKinematicsPacks& packs,
                                                     const lanes4::Segments& seg, const lanes4::M3& e,
                                                     const lanes4::V3& b, const lanes4::V3& in_parent,
                                                     const lanes4::V3& jw, const lanes4::V3& ju,
                                                     const LimbMotion& parent) {
  using namespace lanes4;
  store_m3(packs.joint_rotation, e);
  store3(packs.in_child, b);
  const V3 r = in_parent - times(e, b);
  scatter3(d.joint_offset, seg, r);
  store3(packs.joint_offset, r);
  LimbMotion m;
  m.rotation = times(parent.rotation, e);
  scatter_m3(d.rotation, seg, m.rotation);
  store_m3(packs.rotation, m.rotation);
  m.position = parent.position + times(parent.rotation, r);
  scatter3(d.position, seg, m.position);
  m.w = transpose_times(e, parent.w) + jw;
  m.u = transpose_times(e, parent.u - cross(r, parent.w)) + ju;
  scatter3(d.body_velocity, seg, m.w, 0);
  scatter3(d.body_velocity, seg, m.u, 3);
  store3(packs.body_velocity, m.w);
  store3(packs.body_velocity + 3, m.u);
  // S is constant in body axes, so the velocity-product term is v_i x (S qdot).
  const V3 cw = cross(m.w, jw), cu = cross(m.w, ju) + cross(m.u, jw);
  scatter3(d.velocity_bias, seg, cw, 0);
  scatter3(d.velocity_bias, seg, cu, 3);
  store3(packs.velocity_bias, cw);
  store3(packs.velocity_bias + 3, cu);
  scatter3(d.angular_velocity, seg, times(m.rotation, m.w));
  scatter3(d.velocity, seg, times(m.rotation, m.u));
  return m;
}

// Four lanes' scalars, gathered lane by lane into arrays and then loaded as packs: filling a
// pack's lanes in a loop compiles to a broadcast and a masked blend per lane (a variable lane
// index), four instructions where a store is one.
struct LaneArrays3 {
  double c[3][4];
  lanes4::V3 packs() const {
    return {{pack4::load_pack<lanes4::Pack4>(c[0]), pack4::load_pack<lanes4::Pack4>(c[1]),
             pack4::load_pack<lanes4::Pack4>(c[2])}};
  }
};

void limb_kinematics(const OccupantModel& model, OccupantData& d) {
  using namespace lanes4;
  using pack4::load_pack;
  // The hinges' sines and cosines first, while no pack is live across the calls (each call would
  // spill and reload them all).
  const Segments& sh = kLimbHinges;
  double hsin[4], hcos[4];
  for (int l = 0; l < 4; ++l) sine_cosine(d.q[kSegmentLayout[sh[l]].q_index], hsin[l], hcos[l]);

  // Ball joints: E from the normalised quaternion (Eigen's toRotationMatrix, lane by lane).
  const Segments& sb = kLimbBalls;
  Segments par;
  LaneArrays3 b, ip, jw;
  double quat[4][4];  // w, x, y, z by lane
  for (int l = 0; l < 4; ++l) {
    const int i = sb[l];
    const SegmentLayout& L = kSegmentLayout[i];
    const JointGeometry& g = model.joints[i - 1];
    par[l] = L.parent;
    const Quat qn = quat_at(d.q, L.q_index).normalized();
    quat[0][l] = qn.w();
    quat[1][l] = qn.x();
    quat[2][l] = qn.y();
    quat[3][l] = qn.z();
    for (int k = 0; k < 3; ++k) {
      b.c[k][l] = g.in_child[k];
      ip.c[k][l] = g.in_parent[k];
      jw.c[k][l] = d.v[L.v_index + k];
    }
    Mat6& s = d.motion_subspace[i];
    s.block<3, 3>(0, 0).setIdentity();
    s.block<3, 3>(3, 0) = skew(g.in_child);  // rotation about the joint centre b: v = b x w
  }
  const M3 e = quat_rotation(load_pack<Pack4>(quat[0]), load_pack<Pack4>(quat[1]), load_pack<Pack4>(quat[2]),
                             load_pack<Pack4>(quat[3]));
  scatter_m3(d.joint_rotation, sb, e);
  LimbMotion trunk;  // the parents' motion
  trunk.rotation = gather_m3(d.rotation, par);
  trunk.position = gather3(d.position, par);
  trunk.w = gather3(d.body_velocity, par, 0);
  trunk.u = gather3(d.body_velocity, par, 3);
  const V3 bp = b.packs(), jwp = jw.packs();
  const Pack4 zero = pack4::broadcast(0.0), one = pack4::broadcast(1.0);
  {
    // S's lower rows packed: skew(b)'s columns (0, bz, -by), (-bz, 0, bx), (by, -bx, 0), the
    // same +0 and negations as skew's entries.
    double (*sl)[4] = d.limb_packs[0].subspace_lower;
    store(sl[0], zero), store(sl[1], bp.c[2]), store(sl[2], -bp.c[1]);
    store(sl[3], -bp.c[2]), store(sl[4], zero), store(sl[5], bp.c[0]);
    store(sl[6], bp.c[1]), store(sl[7], -bp.c[0]), store(sl[8], zero);
  }
  const LimbMotion upper = limb_motion(d, d.limb_packs[0], sb, e, bp, ip.packs(), jwp, cross(bp, jwp), trunk);

  // Hinges about y: E = [c 0 s; 0 1 0; -s 0 c] (set_hinge_rotation, stored lane by lane: a pack store
  // of its zeros is a register vmovq that valgrind 3.19 cannot decode), S = [e_y; b x e_y].
  LaneArrays3 bh, iph, jwh, juh;
  for (int l = 0; l < 4; ++l) {
    const int i = sh[l];
    const SegmentLayout& L = kSegmentLayout[i];
    const JointGeometry& g = model.joints[i - 1];
    set_hinge_rotation(hcos[l], hsin[l], d.joint_rotation[i]);
    Mat6& s = d.motion_subspace[i];
    const Vec3 ey = Vec3::UnitY();
    s.col(0).head<3>() = ey;
    s.col(0).tail<3>() = g.in_child.cross(ey);
    const double qd = d.v[L.v_index];
    for (int k = 0; k < 3; ++k) {
      bh.c[k][l] = g.in_child[k];
      iph.c[k][l] = g.in_parent[k];
      jwh.c[k][l] = s(k, 0) * qd;
      juh.c[k][l] = s(3 + k, 0) * qd;
    }
  }
  const Pack4 cs = load_pack<Pack4>(hcos), sn = load_pack<Pack4>(hsin);
  const V3 bhp = bh.packs();
  store3(d.limb_packs[1].subspace_lower, cross(bhp, V3{{zero, one, zero}}));  // b x e_y, as Eigen's cross
  M3 eh;
  eh.a[0][0] = cs, eh.a[0][1] = zero, eh.a[0][2] = sn;
  eh.a[1][0] = zero, eh.a[1][1] = one, eh.a[1][2] = zero;
  eh.a[2][0] = -sn, eh.a[2][1] = zero, eh.a[2][2] = cs;
  limb_motion(d, d.limb_packs[1], sh, eh, bhp, iph.packs(), jwh.packs(), juh.packs(), upper);
}

}  // namespace

void compute_kinematics(const OccupantModel& model, OccupantData& d) {
  for (int i = 0; i < lanes4::kTrunkSegments; ++i) segment_kinematics(model, d, i);
  limb_kinematics(model, d);
}

namespace {

// Segment I's position rates, its layout a compile-time constant (no per-segment branches).
template <int I>
inline void segment_position_derivative(const VecQ& q, const VecV& v, VecQ& qdot) {
  constexpr SegmentLayout L = kSegmentLayout[I];
  if constexpr (L.type == JointType::kHinge) {
    qdot[L.q_index] = v[L.v_index];
  } else {
    constexpr int qi = L.type == JointType::kFree ? 3 : L.q_index;
    constexpr int vi = L.type == JointType::kFree ? 3 : L.v_index;
    const Quat a = quat_at(q, qi);
    const Quat w(0.0, v[vi], v[vi + 1], v[vi + 2]);
    const Quat r = a * w;  // q' = 1/2 q (x) (0, w), w in the rotated (child) axes
    qdot[qi] = 0.5 * r.w();
    qdot[qi + 1] = 0.5 * r.x();
    qdot[qi + 2] = 0.5 * r.y();
    qdot[qi + 3] = 0.5 * r.z();
  }
}

template <int... I>
inline void position_derivative_all(const VecQ& q, const VecV& v, VecQ& qdot, std::integer_sequence<int, I...>) {
  (segment_position_derivative<I>(q, v, qdot), ...);
}

}  // namespace

void compute_position_derivative(const OccupantModel&, const VecQ& q, const VecV& v,
                                 VecQ& qdot) {
  qdot.head<3>() = v.head<3>();
  position_derivative_all(q, v, qdot, std::make_integer_sequence<int, kNumSegments>{});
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

void add_force_at_point(OccupantData& d, int segment, const Vec3& point, const Vec3& force) {
  d.external_force[segment] += force;
  d.external_moment[segment] += (point - d.position[segment]).cross(force);
}

}  // namespace seatsim
