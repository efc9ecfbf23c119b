#include "dynamics/mass_matrix.hpp"

#include "dynamics/spatial.hpp"

namespace seatsim {

namespace {

// The F = Ic_i S_i columns of one segment, carried to the root (Featherstone 2008, Table 6.2),
// with the segment's DOF count NL (1, 3 or 6) as a compile-time size so every product is a small
// fixed-size Eigen expression rather than a loop over dynamic columns.
template <int NL>
void crba_segment(OccupantData& d, int i, double m, const Vec3& c1, const Mat3& ibar) {
  using F = Eigen::Matrix<double, 6, NL>;
  const SegmentLayout& L = kSegmentLayout[i];
  const auto si = d.motion_subspace[i].template leftCols<NL>();
  // F = Ic S: angular rows Ibar w + c1 x v, linear rows m v - c1 x w, column by column.
  F f;
  Mat3 c1x;
  c1x << 0, -c1.z(), c1.y(), c1.z(), 0, -c1.x(), -c1.y(), c1.x(), 0;
  f.template topRows<3>() = ibar * si.template topRows<3>() + c1x * si.template bottomRows<3>();
  f.template bottomRows<3>() = m * si.template bottomRows<3>() - c1x * si.template topRows<3>();
  MatV& h = d.mass_matrix;
  h.template block<NL, NL>(L.v_index, L.v_index) = si.transpose() * f;
  // Walk to the root: H_ij = S_j^T (jX_i^T F).
  int j = i;
  while (kSegmentLayout[j].parent >= 0) {
    const Mat3& e = d.joint_rotation[j];
    const Vec3& r = d.joint_offset[j];
    Mat3 rx;
    rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    const Eigen::Matrix<double, 3, NL> fp = e * f.template bottomRows<3>();
    f.template topRows<3>() = e * f.template topRows<3>() + rx * fp;
    f.template bottomRows<3>() = fp;
    j = kSegmentLayout[j].parent;
    const SegmentLayout& P = kSegmentLayout[j];
    for (int a = 0; a < P.nv; ++a) {
      const Eigen::Matrix<double, 1, NL> row = d.motion_subspace[j].col(a).transpose() * f;
      h.template block<1, NL>(P.v_index + a, L.v_index) = row;
      h.template block<NL, 1>(L.v_index, P.v_index + a) = row.transpose();
    }
  }
}

}  // namespace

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
    switch (L.nv) {
      case 1: crba_segment<1>(d, i, m, c1, ibar); break;
      case 3: crba_segment<3>(d, i, m, c1, ibar); break;
      default: crba_segment<6>(d, i, m, c1, ibar); break;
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
