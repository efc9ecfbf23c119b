#include "dynamics/mass_matrix.hpp"

#include <array>
#include <utility>

#include "dynamics/spatial.hpp"
#include "dynamics/subspace_dot.hpp"
#include "math/pack4.hpp"

namespace seatsim {

namespace {

// a x B column by column: the skew-matrix product [a]x B without its 9 multiplications by zero
// (each entry is the same two-product sum, so the result is bit-for-bit that of [a]x B).
template <int N, typename Derived>
Eigen::Matrix<double, 3, N> cross_columns(const Vec3& a, const Eigen::MatrixBase<Derived>& b) {
  Eigen::Matrix<double, 3, N> out;
  // Eigen's cross product written out (a1 b2 - a2 b1, a2 b0 - a0 b2, a0 b1 - a1 b0): the same
  // results without its out-of-line temporaries.
  for (int c = 0; c < N; ++c) {
    out(0, c) = a[1] * b(2, c) - a[2] * b(1, c);
    out(1, c) = a[2] * b(0, c) - a[0] * b(2, c);
    out(2, c) = a[0] * b(1, c) - a[1] * b(0, c);
  }
  return out;
}

// e x for a 3 x N block x, column by column in the order of Eigen's lazy 3 x 3 times 3 x N
// product (rows 0 and 1 (p0 + p1) + p2, row 2 p0 + (p1 + p2)), without its temporaries.
template <int N, typename Derived>
Eigen::Matrix<double, 3, N> rotate_columns(const Mat3& e, const Eigen::MatrixBase<Derived>& x) {
  Eigen::Matrix<double, 3, N> out;
  for (int c = 0; c < N; ++c) {
    const double x0 = x(0, c), x1 = x(1, c), x2 = x(2, c);
    out(0, c) = (e(0, 0) * x0 + e(0, 1) * x1) + e(0, 2) * x2;
    out(1, c) = (e(1, 0) * x0 + e(1, 1) * x1) + e(1, 2) * x2;
    out(2, c) = e(2, 0) * x0 + (e(2, 1) * x1 + e(2, 2) * x2);
  }
  return out;
}

// The F = Ic_i S_i columns of segment I, carried to the root (Featherstone 2008, Table 6.2),
// with the segment's DOF count NL (1, 3 or 6) and its ancestors compile-time constants so every
// product is a small fixed-size expression and the walk to the root is unrolled.
template <int NL, int J, bool kBothTriangles, int kLevels = kNumSegments>
inline void crba_walk(OccupantData& d, MatV& h, int vi, Eigen::Matrix<double, 6, NL>& f) {
  constexpr int p = kSegmentLayout[J].parent;
  if constexpr (p >= 0 && kLevels > 0) {
    // H_ij = S_j^T (jX_i^T F).
    const Mat3& e = d.joint_rotation[J];
    const Vec3& r = d.joint_offset[J];
    const Eigen::Matrix<double, 3, NL> fp = rotate_columns<NL>(e, f.template bottomRows<3>());
    f.template topRows<3>() = rotate_columns<NL>(e, f.template topRows<3>()) + cross_columns<NL>(r, fp);
    f.template bottomRows<3>() = fp;
    constexpr SegmentLayout P = kSegmentLayout[p];
    const Mat6& sp = d.motion_subspace[p];
    for (int a = 0; a < P.nv; ++a)
      for (int c = 0; c < NL; ++c) {
        const double x = spatial::subspace_dot<P.nv>(sp, a, &f(0, c));
        h(P.v_index + a, vi + c) = x;
        if constexpr (kBothTriangles) h(vi + c, P.v_index + a) = x;
      }
    crba_walk<NL, p, kBothTriangles, kLevels - 1>(d, h, vi, f);
  }
}

// The walk of a 3-DOF segment (ball joint) packed: F's six rows, each one pack over the three
// columns (lane 3 unused), so a level costs about 40 packed operations instead of 3 x 60 scalar
// ones. Every entry gets exactly the operations of the Eigen expressions of crba_walk above, in
// their order: Eigen's 3 x 3 times 3 x N lazy product sums rows 0 and 1 as packets,
// (p0 + p1) + p2, and row 2 as a scalar reduction, p0 + (p1 + p2); the cross product is
// Eigen's (a1 b2 - a2 b1, a2 b0 - a0 b2, a0 b1 - a1 b0); subspace_dot's sums as in
// subspace_dot.hpp. tests/dynamics/crba_packed_test.cpp holds the unpacked walk to compare with.
using pack4::broadcast;
using pack4::column_pack;
using pack4::Pack4;
using pack4::vec3_pack;

// Lane 3: the F column of the segment's hinge child (the neck on the chest, a forearm on its upper
// arm, a lower leg on its thigh), which from the parent's frame on walks the same path to the root
// with the same transforms: one walk for four columns (kV3 = its DOF). Without one it repeats
// lane 2 and is never read.
struct Rows3 {
  Pack4 row[6];
};

// (e x)_i for the three-row block x[0..2] in Eigen's order (above).
inline void rotate_rows(const Mat3& e, const Pack4* x, Pack4* out) {
  for (int i = 0; i < 2; ++i)
    out[i] = (broadcast(e(i, 0)) * x[0] + broadcast(e(i, 1)) * x[1]) + broadcast(e(i, 2)) * x[2];
  out[2] = broadcast(e(2, 0)) * x[0] + (broadcast(e(2, 1)) * x[1] + broadcast(e(2, 2)) * x[2]);
}

// subspace_dot<NV>(s, a, column c of F) for the three columns at once.
template <int NV>
inline Pack4 subspace_dot_rows(const Mat6& s, int a, const Rows3& f) {
  const double* c = &s(0, a);
  const Pack4* x = f.row;
  if constexpr (NV == 6) {
    if (a >= 3) return x[a - 3];
    return broadcast(c[4]) * x[4] + (broadcast(c[3]) * x[3] + broadcast(c[5]) * x[5]);
  } else if constexpr (NV == 3) {
    if (a == 0) return (x[0] + broadcast(c[4]) * x[4]) + broadcast(c[5]) * x[5];
    if (a == 1) return x[1] + (broadcast(c[3]) * x[3] + broadcast(c[5]) * x[5]);
    return (x[2] + broadcast(c[4]) * x[4]) + broadcast(c[3]) * x[3];
  } else {
    static_assert(NV == 1, "joint DOF count 1, 3 or 6");
    return x[1] + (broadcast(c[3]) * x[3] + broadcast(c[5]) * x[5]);
  }
}

template <int J, bool kBothTriangles, int kV3>
inline void crba_walk3(OccupantData& d, MatV& h, int vi, Rows3& f) {
  constexpr int p = kSegmentLayout[J].parent;
  if constexpr (p >= 0) {
    const Mat3& e = d.joint_rotation[J];
    const Vec3& r = d.joint_offset[J];
    Pack4 fp[3], top[3];
    rotate_rows(e, f.row + 3, fp);
    rotate_rows(e, f.row, top);
    const Pack4 r0 = broadcast(r.x()), r1 = broadcast(r.y()), r2 = broadcast(r.z());
    f.row[0] = top[0] + (r1 * fp[2] - r2 * fp[1]);
    f.row[1] = top[1] + (r2 * fp[0] - r0 * fp[2]);
    f.row[2] = top[2] + (r0 * fp[1] - r1 * fp[0]);
    f.row[3] = fp[0];
    f.row[4] = fp[1];
    f.row[5] = fp[2];
    constexpr SegmentLayout P = kSegmentLayout[p];
    const Mat6& sp = d.motion_subspace[p];
    for (int a = 0; a < P.nv; ++a) {
      const Pack4 x = subspace_dot_rows<P.nv>(sp, a, f);
      for (int c = 0; c < 3; ++c) {
        h(P.v_index + a, vi + c) = x[c];
        if constexpr (kBothTriangles) h(vi + c, P.v_index + a) = x[c];
      }
      if constexpr (kV3 >= 0) {
        h(P.v_index + a, kV3) = x[3];
        if constexpr (kBothTriangles) h(kV3, P.v_index + a) = x[3];
      }
    }
    crba_walk3<p, kBothTriangles, kV3>(d, h, vi, f);
  }
}

// crba_segment for a 3-DOF (ball) segment straight in the row form of the packed walk: the same
// entries as the Eigen expressions of crba_segment, entry for entry,
//   F_top = Ibar + c1 x S_bot (column by column), F_bot = m S_bot - [c1]x, H_ii = S^T F,
// with the cross product in Eigen's order and S^T F through subspace_dot_rows.
// The hinge child of a segment (-1: none); at most one per segment in this tree.
constexpr int hinge_child(int parent) {
  int child = -1;
  for (int i = 0; i < kNumSegments; ++i)
    if (kSegmentLayout[i].parent == parent && kSegmentLayout[i].type == JointType::kHinge) {
      if (child >= 0) return -2;
      child = i;
    }
  return child;
}
constexpr bool hinge_children_ok() {
  for (int i = 0; i < kNumSegments; ++i) {
    if (hinge_child(i) == -2) return false;
    // A hinge's column joins its parent's packed walk: the parent must be a ball segment.
    if (kSegmentLayout[i].type == JointType::kHinge && kSegmentLayout[kSegmentLayout[i].parent].nv != 3) return false;
  }
  return true;
}
static_assert(hinge_children_ok(), "hinge columns ride in lane 3 of their ball parent's walk");

// A leaf (no children): its composite body is its own, first moment +0.
constexpr bool has_children(int i) {
  for (int k = i + 1; k < kNumSegments; ++k)
    if (kSegmentLayout[k].parent == i) return true;
  return false;
}

// A hinge segment's F column after its first level (in its parent's axes), waiting for the
// parent's walk; indexed by the parent.
using PendingColumns = std::array<Vec6, kNumSegments>;

template <int I, bool kBothTriangles>
inline void crba_segment3(OccupantData& d, MatV& h, double m, const Vec3& c1, const Mat3& ibar,
                          const PendingColumns& pending) {
  constexpr SegmentLayout L = kSegmentLayout[I];
  const Mat6& s = d.motion_subspace[I];
  auto row_of = [](const auto& a, int r0) { return Pack4{a(r0, 0), a(r0, 1), a(r0, 2), a(r0, 2)}; };
  const Pack4 b0 = row_of(s, 3), b1 = row_of(s, 4), b2 = row_of(s, 5);  // rows of S_bot
  const Pack4 cx = broadcast(c1.x()), cy = broadcast(c1.y()), cz = broadcast(c1.z());
  Rows3 f;
  f.row[0] = row_of(ibar, 0) + (cy * b2 - cz * b1);
  f.row[1] = row_of(ibar, 1) + (cz * b0 - cx * b2);
  f.row[2] = row_of(ibar, 2) + (cx * b1 - cy * b0);
  // Rows of [c1]x: (0, -cz, cy), (cz, 0, -cx), (-cy, cx, 0). Where [c1]x has its zero the lane
  // keeps m S_bot unchanged (x - (+0) = x exactly), blended in rather than subtracted: a pack
  // literal with a 0.0 lane makes GCC emit a register vmovq that valgrind 3.19 cannot decode.
  const Pack4 mm = broadcast(m);
  const Pack4 t0 = mm * b0, t1 = mm * b1, t2 = mm * b2;
  f.row[3] = __builtin_shufflevector(t0 - Pack4{-c1.z(), -c1.z(), c1.y(), c1.y()}, t0, 4, 1, 2, 3);
  f.row[4] = __builtin_shufflevector(t1 - Pack4{c1.z(), c1.z(), -c1.x(), -c1.x()}, t1, 0, 5, 2, 3);
  f.row[5] = __builtin_shufflevector(t2 - Pack4{-c1.y(), c1.x(), c1.x(), c1.x()}, t2, 0, 1, 6, 7);
  for (int r = 0; r < 3; ++r) {
    const Pack4 x = subspace_dot_rows<3>(s, r, f);
    for (int c = 0; c < 3; ++c)
      if (kBothTriangles || r <= c) h(L.v_index + r, L.v_index + c) = x[c];
  }
  constexpr int child = hinge_child(I);
  if constexpr (child >= 0) {
    for (int k = 0; k < 6; ++k) f.row[k][3] = pending[I][k];
    crba_walk3<I, kBothTriangles, kSegmentLayout[child].v_index>(d, h, L.v_index, f);
  } else {
    crba_walk3<I, kBothTriangles, -1>(d, h, L.v_index, f);
  }
}

template <int I, bool kBothTriangles>
inline void crba_segment(OccupantData& d, MatV& h, double m, const Vec3& c1, const Mat3& ibar,
                         PendingColumns& pending) {
  constexpr SegmentLayout L = kSegmentLayout[I];
  constexpr int NL = L.nv;
  using F = Eigen::Matrix<double, 6, NL>;
  const Mat6& s = d.motion_subspace[I];
  const auto si = s.template leftCols<NL>();
  // F = Ic S: angular rows Ibar w + c1 x v, linear rows m v - c1 x w, column by column.
  F f;
  // The angular rows of S are unit columns (ball 1, hinge e_y, free [0 1]), so Ibar times them is
  // Ibar's own columns, exactly (the dense product only adds zeros).
  static_assert(NL != 3, "3-DOF segments: crba_segment3");
  if constexpr (NL == 1 && !has_children(I)) {
    // A leaf hinge: c1 = +0, so c1 x (anything finite) is signed zeros and c1 x e_y is +0s (e_y's
    // zeros are +0); Ibar's column (+0, I_y, +0) plus signed zeros is itself, and m S_bot - (+0)
    // is m S_bot: the same F without the two cross products.
    f.template topRows<3>() = ibar.col(1);
    f.template bottomRows<3>() = m * si.template bottomRows<3>();
  } else {
    if constexpr (NL == 1) {
      f.template topRows<3>() = ibar.col(1) + cross_columns<1>(c1, si.template bottomRows<3>());
    } else {
      f.template topLeftCorner<3, 3>() = cross_columns<3>(c1, s.template block<3, 3>(3, 0));
      f.template topRightCorner<3, 3>() = ibar;
    }
    f.template bottomRows<3>() =
        m * si.template bottomRows<3>() - cross_columns<NL>(c1, si.template topRows<3>());
  }
  // H_ii = S^T F (upper triangle; both for the full matrix).
  for (int c = 0; c < NL; ++c)
    for (int r = 0; r < NL; ++r)
      if (kBothTriangles || r <= c) h(L.v_index + r, L.v_index + c) = spatial::subspace_dot<NL>(s, r, &f(0, c));
  if constexpr (NL == 1) {
    // One level to the (ball) parent, then the rest in lane 3 of the parent's walk.
    crba_walk<NL, I, kBothTriangles, 1>(d, h, L.v_index, f);
    pending[L.parent] = f;
  } else {
    crba_walk<NL, I, kBothTriangles>(d, h, L.v_index, f);
  }
}

// Column c of a 3 x 3 product, lanes = rows: the three products x_k b_k summed in Eigen's order
// for a 3 x 3 lazy product (rows 0 and 1 ((x0 + x1) + x2), row 2 x0 + (x1 + x2); see above).
inline Pack4 product_column(const Pack4& a0, const Pack4& a1, const Pack4& a2, double b0, double b1,
                            double b2) {
  const Pack4 x0 = a0 * broadcast(b0), x1 = a1 * broadcast(b1), x2 = a2 * broadcast(b2);
  const Pack4 rows01 = (x0 + x1) + x2;
  const Pack4 row2 = x0 + (x1 + x2);
  return __builtin_shufflevector(rows01, row2, 0, 1, 6, 3);
}
// (column_pack and vec3_pack: lane 3 repeats lane 2, math/pack4.hpp.)
constexpr Pack4 kUnitColumn[3] = {{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}};

// out += E Ibar E^T + shift 1 - m r r^T - r hp^T - hp r^T, column by column in packs, each entry
// bit-for-bit the Eigen expression it replaces:
//   Mat3 ip = e * ibar * e.transpose();
//   ip += shift * Mat3::Identity() - m * r * r.transpose() - r * hp.transpose() - hp * r.transpose();
//   out += ip;
// (the double product as two lazy 3 x 3 products, product_column; the outer products entry by
// entry (m r_i) r_j, r_i hp_j, hp_i r_j; shift times the identity's 1 and 0).
// `base` is what out held (out itself, or the parent's own inertia for its first child).
//
// kLeaf: a leaf's composite body is its own, first moment c1 = +0, so hp = e c1 is signed zeros and
// the two hp terms can be left out exactly: shift times 1 or +0 is never -0 (shift = m |r|^2 plus
// the zero 2 r.hp is m |r|^2 >= +0), so neither is shift - (m r_i) r_j (a difference is -0 only
// from -0 - +0), and subtracting a signed zero from a number other than -0 leaves it unchanged.
template <bool kLeaf = false>
inline void add_shifted_inertia(const Mat3& e, const Mat3& ibar, const Vec3& r, const Vec3& hp,
                                double m, double shift, const Mat3& base, Mat3& out) {
  const Pack4 e0 = column_pack(e, 0), e1 = column_pack(e, 1), e2 = column_pack(e, 2);
  Pack4 t[3];  // e * ibar
  if constexpr (kLeaf) {
    // A leaf's ibar is its diagonal inertia (+0 off the diagonal): the product's other two terms
    // are signed zeros, which can change only the sign of a zero entry of e ibar, and the sign of
    // a zero there reaches nothing (below, a zero sum is added to the base, never -0: it holds the
    // parent's own inertia, +0 off the diagonal, plus sums from it).
    t[0] = e0 * broadcast(ibar(0, 0)), t[1] = e1 * broadcast(ibar(1, 1)), t[2] = e2 * broadcast(ibar(2, 2));
  } else {
    for (int c = 0; c < 3; ++c) t[c] = product_column(e0, e1, e2, ibar(0, c), ibar(1, c), ibar(2, c));
  }
  const Pack4 rv = vec3_pack(r), mr = broadcast(m) * rv;
  [[maybe_unused]] const Pack4 hv = vec3_pack(hp);
  for (int c = 0; c < 3; ++c) {
    const Pack4 rirt = product_column(t[0], t[1], t[2], e(c, 0), e(c, 1), e(c, 2));
    Pack4 shifted = broadcast(shift) * kUnitColumn[c] - mr * broadcast(r[c]);
    if constexpr (!kLeaf) shifted = (shifted - rv * broadcast(hp[c])) - hv * broadcast(r[c]);
    const Pack4 col = column_pack(base, c) + (rirt + shifted);
    out(0, c) = col[0];
    out(1, c) = col[1];
    out(2, c) = col[2];
  }
}

// Composite inertias start as each segment's own (origin at its CoM, principal axes: mass m, first
// moment +0, inertia diag(I) with +0 off the diagonal). Not copied into the scratch up front: a
// leaf's is read from the model, and a parent's is the base its first child (the highest index:
// leaves first) adds to, so the scratch holds only sums.
constexpr bool is_first_child(int i) {
  for (int k = i + 1; k < kNumSegments; ++k)
    if (kSegmentLayout[k].parent == kSegmentLayout[i].parent) return false;
  return true;
}

// Segment I of the leaves-to-root pass: its columns of A, then its composite body added to its
// parent's: rotated into parent axes, then the origin shifted (parallel-axis theorem in the form
// Ibar_A = Ibar' + m(|r|^2 1 - r r^T) + 2(r.h')1 - r h'^T - h' r^T).
template <int I, bool kBothTriangles>
inline void crba_step(const OccupantModel& model, OccupantData& d, MatV& h, PendingColumns& pending) {
  constexpr SegmentLayout L = kSegmentLayout[I];
  double m;
  Vec3 c1;
  Mat3 ibar;
  if constexpr (has_children(I)) {
    m = d.scratch_mass[I];
    c1 = d.scratch_moment[I];
    ibar = d.scratch_inertia[I];
  } else {
    m = model.segments[I].mass;
    c1.setZero();
    ibar = model.segments[I].inertia.asDiagonal();
  }
  if constexpr (L.nv == 3)
    crba_segment3<I, kBothTriangles>(d, h, m, c1, ibar, pending);
  else
    crba_segment<I, kBothTriangles>(d, h, m, c1, ibar, pending);
  if constexpr (L.parent >= 0) {
    constexpr int p = L.parent;
    const Mat3& e = d.joint_rotation[I];
    const Vec3& r = d.joint_offset[I];
    // hp = e c1, shift = m |r|^2 + 2 r.hp and the moment's m r + hp written out in Eigen's orders
    // (a plain 3 x 3 matrix times a vector: rows 0 and 1 (p0 + p1) + p2, row 2 p0 + (p1 + p2);
    // squaredNorm and dot (p0 + p1) + p2): the same results as those expressions, without their
    // out-of-line calls.
    constexpr bool kLeaf = !has_children(I);
    // A leaf's c1 is +0: hp is signed zeros, 2 r.hp a signed zero that leaves m |r|^2 (>= +0)
    // unchanged, and m r + hp is m r but for a zero's sign, which the moment's sums drop (it starts
    // as 0 + x, never -0, so adding a signed zero leaves it unchanged): all left out, exactly.
    Vec3 hp = Vec3::Zero();
    double shift;
    const double rr = (r[0] * r[0] + r[1] * r[1]) + r[2] * r[2];
    if constexpr (kLeaf) {
      shift = m * rr;
    } else {
      hp = Vec3((e(0, 0) * c1[0] + e(0, 1) * c1[1]) + e(0, 2) * c1[2],
                (e(1, 0) * c1[0] + e(1, 1) * c1[1]) + e(1, 2) * c1[2],
                e(2, 0) * c1[0] + (e(2, 1) * c1[1] + e(2, 2) * c1[2]));
      const double rh = (r[0] * hp[0] + r[1] * hp[1]) + r[2] * hp[2];
      shift = m * rr + 2.0 * rh;
    }
    Vec3& moment = d.scratch_moment[p];
    if constexpr (is_first_child(I)) {
      // The parent's own body plus this first contribution (0 + x, as the sums from zero: -0 -> +0).
      const Mat3 own = model.segments[p].inertia.asDiagonal();
      add_shifted_inertia<kLeaf>(e, ibar, r, hp, m, shift, own, d.scratch_inertia[p]);
      d.scratch_mass[p] = model.segments[p].mass + m;
      for (int k = 0; k < 3; ++k) moment[k] = 0.0 + (kLeaf ? m * r[k] : m * r[k] + hp[k]);
    } else {
      add_shifted_inertia<kLeaf>(e, ibar, r, hp, m, shift, d.scratch_inertia[p], d.scratch_inertia[p]);
      d.scratch_mass[p] += m;
      for (int k = 0; k < 3; ++k) moment[k] += kLeaf ? m * r[k] : m * r[k] + hp[k];
    }
  }
}

template <bool kBothTriangles, int... J>
inline void crba_all(const OccupantModel& model, OccupantData& d, MatV& h, std::integer_sequence<int, J...>) {
  PendingColumns pending;
  (crba_step<kNumSegments - 1 - J, kBothTriangles>(model, d, h, pending), ...);  // leaves (highest index) first
}

template <bool kBothTriangles>
void crba(const OccupantModel& model, OccupantData& d, MatV& h) {
  crba_all<kBothTriangles>(model, d, h, std::make_integer_sequence<int, kNumSegments>{});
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
