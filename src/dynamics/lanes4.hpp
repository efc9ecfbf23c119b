#pragma once
// Four segments at once: the spatial algebra of spatial.hpp with one segment per lane of a
// four-wide pack (math/pack4.hpp), structure of arrays (a 3-vector is three packs, a 3 x 3 matrix
// nine). The limbs come in fours doing the same thing (the two upper arms and the two thighs:
// ball joints; the two forearms and the two lower legs: hinges), so each scalar operation of the
// per-segment code becomes one packed operation over the four. Every lane gets the products and
// sums of the Eigen expression it replaces, in Eigen's order (kinematics_packed_test.cpp and
// rnea_reference_test.cpp keep those expressions and compare bit for bit):
//   - a plain 3 x 3 matrix times a vector or matrix (Eigen's lazy product into a plain object):
//     rows 0 and 1 (p0 + p1) + p2 (one packet), row 2 p0 + (p1 + p2) (a scalar reduction);
//   - the transpose expression of a matrix (not materialised) times a vector: (p0 + p1) + p2;
//   - the cross product (a1 b2 - a2 b1, a2 b0 - a0 b2, a0 b1 - a1 b0).
#include <array>

#include "dynamics/occupant_data.hpp"
#include "math/pack4.hpp"

namespace seatsim::lanes4 {

using pack4::Pack4;

using Segments = std::array<int, 4>;

// The groups: the trunk (pelvis, chest, neck, head) segment by segment, then the upper arms and
// thighs (ball joints on the trunk), then the forearms and lower legs (a hinge on each of those).
inline constexpr int kTrunkSegments = 4;
inline constexpr Segments kLimbBalls{index(Segment::kUpperArmL), index(Segment::kUpperArmR),
                                     index(Segment::kThighL), index(Segment::kThighR)};
inline constexpr Segments kLimbHinges{index(Segment::kForearmL), index(Segment::kForearmR),
                                      index(Segment::kLegL), index(Segment::kLegR)};
constexpr bool limb_groups_ok() {
  for (int l = 0; l < 4; ++l) {
    const SegmentLayout& b = kSegmentLayout[kLimbBalls[l]];
    const SegmentLayout& h = kSegmentLayout[kLimbHinges[l]];
    if (b.type != JointType::kBall || b.parent >= kTrunkSegments) return false;
    if (h.type != JointType::kHinge || h.parent != kLimbBalls[l]) return false;
    if (l > 0 && !(kLimbBalls[l - 1] < kLimbBalls[l])) return false;  // ascending (the RNEA's sums)
  }
  return kTrunkSegments + 8 == kNumSegments;
}
static_assert(limb_groups_ok(), "the limbs: four ball segments on the trunk, a hinge segment on each");

struct V3 {
  Pack4 c[3];
};
struct M3 {
  Pack4 a[3][3];  // a[row][column]
};

// Element k of four arrays of 3-vectors (or of any fixed-size Eigen type, by coefficient index).
template <typename T, std::size_t N>
inline Pack4 gather(const std::array<T, N>& x, const Segments& s, int k) {
  return Pack4{x[s[0]].data()[k], x[s[1]].data()[k], x[s[2]].data()[k], x[s[3]].data()[k]};
}
template <typename T, std::size_t N>
inline V3 gather3(const std::array<T, N>& x, const Segments& s, int k0 = 0) {
  return {{gather(x, s, k0), gather(x, s, k0 + 1), gather(x, s, k0 + 2)}};
}
template <std::size_t N>
inline M3 gather_m3(const std::array<Mat3, N>& x, const Segments& s) {
  M3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.a[r][c] = gather(x, s, r + 3 * c);
  return m;
}
template <typename T, std::size_t N>
inline void scatter(std::array<T, N>& x, const Segments& s, int k, const Pack4& v) {
  for (int l = 0; l < 4; ++l) x[s[l]].data()[k] = v[l];
}
template <typename T, std::size_t N>
inline void scatter3(std::array<T, N>& x, const Segments& s, const V3& v, int k0 = 0) {
  for (int k = 0; k < 3; ++k) scatter(x, s, k0 + k, v.c[k]);
}
template <std::size_t N>
inline void scatter_m3(std::array<Mat3, N>& x, const Segments& s, const M3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) scatter(x, s, r + 3 * c, m.a[r][c]);
}

// Packs kept in OccupantData::limb_packs ([pack][lane] doubles).
inline Pack4 load(const double (&x)[4]) { return pack4::load_pack<Pack4>(x); }
inline V3 load3(const double (*x)[4]) { return {{load(x[0]), load(x[1]), load(x[2])}}; }
inline M3 load_m3(const double (*x)[4]) {
  M3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.a[r][c] = load(x[3 * r + c]);
  return m;
}
inline void store(double (&x)[4], const Pack4& v) { pack4::store_pack(x, v); }
inline void store3(double (*x)[4], const V3& v) {
  for (int k = 0; k < 3; ++k) store(x[k], v.c[k]);
}
inline void store_m3(double (*x)[4], const M3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) store(x[3 * r + c], m.a[r][c]);
}

inline V3 operator*(const Pack4& a, const V3& b) { return {{a * b.c[0], a * b.c[1], a * b.c[2]}}; }
inline V3 operator+(const V3& a, const V3& b) { return {{a.c[0] + b.c[0], a.c[1] + b.c[1], a.c[2] + b.c[2]}}; }
inline V3 operator-(const V3& a, const V3& b) { return {{a.c[0] - b.c[0], a.c[1] - b.c[1], a.c[2] - b.c[2]}}; }

// Row i of A x, A plain, in Eigen's order (above).
inline Pack4 times_row(const M3& m, int i, const Pack4& x0, const Pack4& x1, const Pack4& x2) {
  const Pack4 p0 = m.a[i][0] * x0, p1 = m.a[i][1] * x1, p2 = m.a[i][2] * x2;
  return i < 2 ? (p0 + p1) + p2 : p0 + (p1 + p2);
}
inline V3 times(const M3& m, const V3& x) {
  return {{times_row(m, 0, x.c[0], x.c[1], x.c[2]), times_row(m, 1, x.c[0], x.c[1], x.c[2]),
           times_row(m, 2, x.c[0], x.c[1], x.c[2])}};
}
inline M3 times(const M3& a, const M3& b) {
  M3 out;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out.a[r][c] = times_row(a, r, b.a[0][c], b.a[1][c], b.a[2][c]);
  return out;
}
// A^T x, A.transpose() an expression.
inline V3 transpose_times(const M3& m, const V3& x) {
  V3 out;
  for (int i = 0; i < 3; ++i) out.c[i] = (m.a[0][i] * x.c[0] + m.a[1][i] * x.c[1]) + m.a[2][i] * x.c[2];
  return out;
}
// A^T x with A^T materialised (a plain matrix: the plain order on the rows of A).
inline V3 transpose_times_plain(const M3& m, const V3& x) {
  V3 out;
  for (int i = 0; i < 3; ++i) {
    const Pack4 p0 = m.a[0][i] * x.c[0], p1 = m.a[1][i] * x.c[1], p2 = m.a[2][i] * x.c[2];
    out.c[i] = i < 2 ? (p0 + p1) + p2 : p0 + (p1 + p2);
  }
  return out;
}
// The rotation matrix of four unit quaternions (w, x, y, z): Eigen's toRotationMatrix.
inline M3 quat_rotation(const Pack4& w, const Pack4& x, const Pack4& y, const Pack4& z) {
  const Pack4 two = pack4::broadcast(2.0), one = pack4::broadcast(1.0);
  const Pack4 tx = two * x, ty = two * y, tz = two * z;
  const Pack4 twx = tx * w, twy = ty * w, twz = tz * w;
  const Pack4 txx = tx * x, txy = ty * x, txz = tz * x;
  const Pack4 tyy = ty * y, tyz = tz * y, tzz = tz * z;
  M3 m;
  m.a[0][0] = one - (tyy + tzz);
  m.a[0][1] = txy - twz;
  m.a[0][2] = txz + twy;
  m.a[1][0] = txy + twz;
  m.a[1][1] = one - (txx + tzz);
  m.a[1][2] = tyz - twx;
  m.a[2][0] = txz - twy;
  m.a[2][1] = tyz + twx;
  m.a[2][2] = one - (txx + tyy);
  return m;
}
inline V3 cross(const V3& a, const V3& b) {
  return {{a.c[1] * b.c[2] - a.c[2] * b.c[1], a.c[2] * b.c[0] - a.c[0] * b.c[2], a.c[0] * b.c[1] - a.c[1] * b.c[0]}};
}

}  // namespace seatsim::lanes4
