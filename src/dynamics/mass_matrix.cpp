#include "dynamics/mass_matrix.hpp"

#include "dynamics/spatial.hpp"

namespace seatsim {

namespace {

// a x B column by column: the skew-matrix product [a]x B without its 9 multiplications by zero
// (each entry is the same two-product sum, so the result is bit-for-bit that of [a]x B).
template <int N, typename Derived>
Eigen::Matrix<double, 3, N> cross_columns(const Vec3& a, const Eigen::MatrixBase<Derived>& b) {
  Eigen::Matrix<double, 3, N> out;
  for (int c = 0; c < N; ++c) out.col(c) = a.cross(b.col(c));
  return out;
}

// The F = Ic_i S_i columns of one segment, carried to the root (Featherstone 2008, Table 6.2),
// with the segment's DOF count NL (1, 3 or 6) as a compile-time size so every product is a small
// fixed-size Eigen expression rather than a loop over dynamic columns.
template <int NL, bool kBothTriangles>
void crba_segment(OccupantData& d, MatV& h, int i, double m, const Vec3& c1, const Mat3& ibar) {
  using F = Eigen::Matrix<double, 6, NL>;
  const SegmentLayout& L = kSegmentLayout[i];
  const auto si = d.motion_subspace[i].template leftCols<NL>();
  // F = Ic S: angular rows Ibar w + c1 x v, linear rows m v - c1 x w, column by column.
  F f;
  f.template topRows<3>() =
      ibar * si.template topRows<3>() + cross_columns<NL>(c1, si.template bottomRows<3>());
  f.template bottomRows<3>() =
      m * si.template bottomRows<3>() - cross_columns<NL>(c1, si.template topRows<3>());
  const Eigen::Matrix<double, NL, NL> hii = si.transpose() * f;
  if constexpr (kBothTriangles) {
    h.template block<NL, NL>(L.v_index, L.v_index) = hii;
  } else {
    for (int c = 0; c < NL; ++c)
      for (int r = 0; r <= c; ++r) h(L.v_index + r, L.v_index + c) = hii(r, c);
  }
  // Walk to the root: H_ij = S_j^T (jX_i^T F).
  int j = i;
  while (kSegmentLayout[j].parent >= 0) {
    const Mat3& e = d.joint_rotation[j];
    const Vec3& r = d.joint_offset[j];
    const Eigen::Matrix<double, 3, NL> fp = e * f.template bottomRows<3>();
    f.template topRows<3>() = e * f.template topRows<3>() + cross_columns<NL>(r, fp);
    f.template bottomRows<3>() = fp;
    j = kSegmentLayout[j].parent;
    const SegmentLayout& P = kSegmentLayout[j];
    for (int a = 0; a < P.nv; ++a) {
      const Eigen::Matrix<double, 1, NL> row = d.motion_subspace[j].col(a).transpose() * f;
      h.template block<1, NL>(P.v_index + a, L.v_index) = row;
      if constexpr (kBothTriangles) h.template block<NL, 1>(L.v_index, P.v_index + a) = row.transpose();
    }
  }
}

template <bool kBothTriangles>
void crba(const OccupantModel& model, OccupantData& d, MatV& h) {
  // Composite inertias start as each segment's own: origin at its CoM, principal axes.
  for (int i = 0; i < kNumSegments; ++i) {
    d.scratch_mass[i] = model.segments[i].mass;
    d.scratch_moment[i].setZero();
    d.scratch_inertia[i] = model.segments[i].inertia.asDiagonal();
  }
  for (int i = kNumSegments - 1; i >= 0; --i) {
    const SegmentLayout& L = kSegmentLayout[i];
    const double m = d.scratch_mass[i];
    const Vec3 c1 = d.scratch_moment[i];
    const Mat3 ibar = d.scratch_inertia[i];
    switch (L.nv) {
      case 1: crba_segment<1, kBothTriangles>(d, h, i, m, c1, ibar); break;
      case 3: crba_segment<3, kBothTriangles>(d, h, i, m, c1, ibar); break;
      default: crba_segment<6, kBothTriangles>(d, h, i, m, c1, ibar); break;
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

}  // namespace

void compute_mass_matrix(const OccupantModel& model, OccupantData& d) {
  d.mass_matrix.setZero();  // pairs on different branches (an arm and a leg) stay structurally zero
  crba<true>(model, d, d.mass_matrix);
}

void compute_mass_matrix_upper(const OccupantModel& model, OccupantData& d, MatV& h) {
  crba<false>(model, d, h);
}

}  // namespace seatsim
