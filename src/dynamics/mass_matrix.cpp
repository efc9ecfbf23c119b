#include "dynamics/mass_matrix.hpp"

#include "dynamics/spatial.hpp"

namespace seatsim {

void compute_mass_matrix(const OccupantModel& model, OccupantData& d) {
  // Composite inertias start as each segment's own: origin at its CoM, principal axes.
  for (int i = 0; i < kNumSegments; ++i) {
    d.scratch_mass[i] = model.segments[i].mass;
    d.scratch_moment[i].setZero();
    d.scratch_inertia[i] = model.segments[i].inertia.asDiagonal();
  }
  MatV& h = d.mass_matrix;
  h.setZero();  // pairs on different branches (an arm and a leg) stay structurally zero
  for (int i = kNumSegments - 1; i >= 0; --i) {
    const SegmentLayout& L = kSegmentLayout[i];
    const double m = d.scratch_mass[i];
    const Vec3 c1 = d.scratch_moment[i];
    const Mat3 ibar = d.scratch_inertia[i];
    // F = Ic_i S_i, then H_ii = S_i^T F.
    Mat6 f;
    for (int k = 0; k < L.nv; ++k) f.col(k) = spatial::inertia_times(m, c1, ibar, d.motion_subspace[i].col(k));
    for (int a = 0; a < L.nv; ++a)
      for (int b = 0; b < L.nv; ++b)
        h(L.v_index + a, L.v_index + b) = d.motion_subspace[i].col(a).dot(f.col(b));
    // Walk to the root: H_ij = S_j^T (jX_i^T F).
    int j = i;
    while (kSegmentLayout[j].parent >= 0) {
      for (int k = 0; k < L.nv; ++k)
        f.col(k) = spatial::force_to_parent(d.joint_rotation[j], d.joint_offset[j], f.col(k));
      j = kSegmentLayout[j].parent;
      const SegmentLayout& P = kSegmentLayout[j];
      for (int a = 0; a < P.nv; ++a)
        for (int b = 0; b < L.nv; ++b) {
          const double x = d.motion_subspace[j].col(a).dot(f.col(b));
          h(P.v_index + a, L.v_index + b) = x;
          h(L.v_index + b, P.v_index + a) = x;
        }
    }
    // Add this composite body to its parent's: rotate into parent axes, then shift the origin
    // (parallel-axis theorem in the form Ibar_A = Ibar' + m(|r|^2 1 - r r^T) + 2(r.h')1 - r h'^T - h' r^T).
    if (L.parent >= 0) {
      const int p = L.parent;
      const Mat3& e = d.joint_rotation[i];
      const Vec3& r = d.joint_offset[i];
      const Vec3 hp = e * c1;
      Mat3 ip = e * ibar * e.transpose();
      ip += (m * r.squaredNorm() + 2.0 * r.dot(hp)) * Mat3::Identity() - m * r * r.transpose() -
            r * hp.transpose() - hp * r.transpose();
      d.scratch_mass[p] += m;
      d.scratch_moment[p] += m * r + hp;
      d.scratch_inertia[p] += ip;
    }
  }
}

}  // namespace seatsim
