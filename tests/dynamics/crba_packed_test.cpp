// The CRBA of mass_matrix.cpp (packed 3-DOF walks, structured composite-inertia update) against
// the plain fixed-size-Eigen CRBA it replaced (Featherstone 2008, Table 6.2), kept verbatim below
// as the second method: the same matrix bit for bit, full and upper-triangle forms, on random
// asymmetric occupants and states, and on the built-in dummy. (That old CRBA is itself checked
// against the kinetic-energy Hessian in equations_of_motion_test.cpp.)
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

#include "dynamics/mass_matrix.hpp"
#include "dynamics/spatial.hpp"
#include "dynamics/subspace_dot.hpp"
#include "occupant/builtin_occupants.hpp"
#include "test_model.hpp"

namespace seatsim {
namespace crba_packed_test {

// ---- the CRBA before the packed walks (src/dynamics/mass_matrix.cpp at 3eb8806), unchanged ----
// a x B column by column: the skew-matrix product [a]x B without its 9 multiplications by zero
// (each entry is the same two-product sum, so the result is bit-for-bit that of [a]x B).
template <int N, typename Derived>
Eigen::Matrix<double, 3, N> cross_columns(const Vec3& a, const Eigen::MatrixBase<Derived>& b) {
  Eigen::Matrix<double, 3, N> out;
  for (int c = 0; c < N; ++c) out.col(c) = a.cross(b.col(c));
  return out;
}

// The F = Ic_i S_i columns of segment I, carried to the root (Featherstone 2008, Table 6.2),
// with the segment's DOF count NL (1, 3 or 6) and its ancestors compile-time constants so every
// product is a small fixed-size expression and the walk to the root is unrolled.
template <int NL, int J, bool kBothTriangles>
inline void crba_walk(OccupantData& d, MatV& h, int vi, Eigen::Matrix<double, 6, NL>& f) {
  constexpr int p = kSegmentLayout[J].parent;
  if constexpr (p >= 0) {
    // H_ij = S_j^T (jX_i^T F).
    const Mat3& e = d.joint_rotation[J];
    const Vec3& r = d.joint_offset[J];
    const Eigen::Matrix<double, 3, NL> fp = e * f.template bottomRows<3>();
    f.template topRows<3>() = e * f.template topRows<3>() + cross_columns<NL>(r, fp);
    f.template bottomRows<3>() = fp;
    constexpr SegmentLayout P = kSegmentLayout[p];
    const Mat6& sp = d.motion_subspace[p];
    for (int a = 0; a < P.nv; ++a)
      for (int c = 0; c < NL; ++c) {
        const double x = spatial::subspace_dot<P.nv>(sp, a, &f(0, c));
        h(P.v_index + a, vi + c) = x;
        if constexpr (kBothTriangles) h(vi + c, P.v_index + a) = x;
      }
    crba_walk<NL, p, kBothTriangles>(d, h, vi, f);
  }
}

template <int I, bool kBothTriangles>
inline void crba_segment(OccupantData& d, MatV& h, double m, const Vec3& c1, const Mat3& ibar) {
  constexpr SegmentLayout L = kSegmentLayout[I];
  constexpr int NL = L.nv;
  using F = Eigen::Matrix<double, 6, NL>;
  const Mat6& s = d.motion_subspace[I];
  const auto si = s.template leftCols<NL>();
  // F = Ic S: angular rows Ibar w + c1 x v, linear rows m v - c1 x w, column by column.
  F f;
  // The angular rows of S are unit columns (ball 1, hinge e_y, free [0 1]), so Ibar times them is
  // Ibar's own columns, exactly (the dense product only adds zeros).
  if constexpr (NL == 3) {
    f.template topRows<3>() = ibar + cross_columns<3>(c1, si.template bottomRows<3>());
  } else if constexpr (NL == 1) {
    f.template topRows<3>() = ibar.col(1) + cross_columns<1>(c1, si.template bottomRows<3>());
  } else {
    f.template topLeftCorner<3, 3>() = cross_columns<3>(c1, s.template block<3, 3>(3, 0));
    f.template topRightCorner<3, 3>() = ibar;
  }
  if constexpr (NL == 3) {
    // c1 x (unit column) is a column of [c1]x, entry for entry (the cross product's other terms
    // are products with 0).
    Mat3 c1x;
    c1x << 0, -c1.z(), c1.y(), c1.z(), 0, -c1.x(), -c1.y(), c1.x(), 0;
    f.template bottomRows<3>() = m * si.template bottomRows<3>() - c1x;
  } else {
    f.template bottomRows<3>() =
        m * si.template bottomRows<3>() - cross_columns<NL>(c1, si.template topRows<3>());
  }
  // H_ii = S^T F (upper triangle; both for the full matrix).
  for (int c = 0; c < NL; ++c)
    for (int r = 0; r < NL; ++r)
      if (kBothTriangles || r <= c) h(L.v_index + r, L.v_index + c) = spatial::subspace_dot<NL>(s, r, &f(0, c));
  crba_walk<NL, I, kBothTriangles>(d, h, L.v_index, f);
}

// Segment I of the leaves-to-root pass: its columns of A, then its composite body added to its
// parent's: rotated into parent axes, then the origin shifted (parallel-axis theorem in the form
// Ibar_A = Ibar' + m(|r|^2 1 - r r^T) + 2(r.h')1 - r h'^T - h' r^T).
template <int I, bool kBothTriangles>
inline void crba_step(OccupantData& d, MatV& h) {
  constexpr SegmentLayout L = kSegmentLayout[I];
  const double m = d.scratch_mass[I];
  const Vec3 c1 = d.scratch_moment[I];
  const Mat3 ibar = d.scratch_inertia[I];
  crba_segment<I, kBothTriangles>(d, h, m, c1, ibar);
  if constexpr (L.parent >= 0) {
    constexpr int p = L.parent;
    const Mat3& e = d.joint_rotation[I];
    const Vec3& r = d.joint_offset[I];
    const Vec3 hp = e * c1;
    Mat3 ip = e * ibar * e.transpose();
    ip += (m * r.squaredNorm() + 2.0 * r.dot(hp)) * Mat3::Identity() - m * r * r.transpose() -
          r * hp.transpose() - hp * r.transpose();
    d.scratch_mass[p] += m;
    d.scratch_moment[p] += m * r + hp;
    d.scratch_inertia[p] += ip;
  }
}

template <bool kBothTriangles, int... J>
inline void crba_all(OccupantData& d, MatV& h, std::integer_sequence<int, J...>) {
  (crba_step<kNumSegments - 1 - J, kBothTriangles>(d, h), ...);  // leaves (highest index) first
}

template <bool kBothTriangles>
void reference_crba(const OccupantModel& model, OccupantData& d, MatV& h) {
  // Composite inertias start as each segment's own: origin at its CoM, principal axes.
  for (int i = 0; i < kNumSegments; ++i) {
    d.scratch_mass[i] = model.segments[i].mass;
    d.scratch_moment[i].setZero();
    d.scratch_inertia[i] = model.segments[i].inertia.asDiagonal();
  }
  crba_all<kBothTriangles>(d, h, std::make_integer_sequence<int, kNumSegments>{});
}

// ---- end of the old CRBA ----

void expect_bitwise(const OccupantModel& m, OccupantData& d, const char* what) {
  compute_kinematics(m, d);
  MatV reference = MatV::Zero();
  reference_crba<true>(m, d, reference);
  compute_mass_matrix(m, d);
  for (int k = 0; k < kNv; ++k)
    for (int i = 0; i < kNv; ++i)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(d.mass_matrix(i, k)), std::bit_cast<std::uint64_t>(reference(i, k)))
          << what << " A(" << i << "," << k << ")";
  MatV upper_ref = MatV::Constant(-7.0), upper = MatV::Constant(-7.0);
  reference_crba<false>(m, d, upper_ref);
  compute_mass_matrix_upper(m, d, upper);
  for (int k = 0; k < kNv; ++k)
    for (int i = 0; i < kNv; ++i)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(upper(i, k)), std::bit_cast<std::uint64_t>(upper_ref(i, k)))
          << what << " upper(" << i << "," << k << ")";
  EXPECT_GT(reference.norm(), 1.0);  // not vacuous
}

TEST(MassMatrixPacked, EqualsTheUnpackedCrbaBitForBit) {
  for (unsigned seed = 1; seed <= 25; ++seed) {
    const OccupantModel m = testing::make_random_model(seed);
    OccupantData d;
    testing::set_random_state(d, seed + 500, 1.5);
    expect_bitwise(m, d, "random");
  }
  const OccupantModel dummy = make_occupant(OccupantKind::kHybrid2Dummy50, JointKind::kDummy);
  OccupantData d;
  SeatedPosture p;
  p.chest_pitch = 0.1;
  p.head_pitch = 0.2;
  place_seated(dummy, p, d);
  expect_bitwise(dummy, d, "hybrid2");
}

// States full of exact zeros (every joint at rest angle, signed-zero quaternion parts, the leaves'
// offsets with zero components) where the leaves' shortened inertia shift must still give every
// bit, the signs of zeros included.
TEST(MassMatrixPacked, EqualsTheUnpackedCrbaOnZeroRotations) {
  const OccupantModel dummy = make_occupant(OccupantKind::kHybrid2Dummy50, JointKind::kDummy);
  for (int variant = 0; variant < 4; ++variant) {
    OccupantModel m = variant < 2 ? dummy : testing::make_random_model(7u + static_cast<unsigned>(variant));
    if (variant == 3)
      for (JointGeometry& g : m.joints) g.in_child.x() = 0.0, g.in_parent.y() = -0.0;
    OccupantData d;
    d.q.setZero();
    d.v.setZero();
    for (int i = 0; i < kNumSegments; ++i) {
      const SegmentLayout& L = kSegmentLayout[i];
      if (L.type == JointType::kHinge) {
        d.q[L.q_index] = variant == 1 ? -0.0 : 0.0;
      } else {
        const int qi = L.type == JointType::kFree ? 3 : L.q_index;
        d.q[qi] = 1.0;
        if (variant % 2 == 1)
          for (int k = 1; k < 4; ++k) d.q[qi + k] = -0.0;
      }
    }
    expect_bitwise(m, d, "zero rotations");
  }
}

}  // namespace crba_packed_test
}  // namespace seatsim
