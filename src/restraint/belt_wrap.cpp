#include "restraint/belt_wrap.hpp"
#include "restraint/belt_wrap_lanes.hpp"

#include "math/pack4.hpp"  // the packs; also turns off -Wpsabi for them (pack4.hpp says why)

#include <algorithm>
#include <cmath>
#include <limits>

#include <utility>

#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace seatsim {
namespace {

// 4-point Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun 25.4.30).
constexpr double kGlNode[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kGlWeight[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
// Panel width of the composite rule: a quarter turn of the cut circle. The integrand
// |sin(psi) u + cos(psi) v| is smooth and pi-periodic, but its complex singularities come closer
// to the real axis as the cut ellipse gets more elongated, so the rule's relative error on a
// full-width panel grows with the aspect ratio: about 3e-8 at 1.2, 5e-7 at 1.5, 4e-6 at 1.85 (the
// torso ellipsoids' largest, data.md §4: 0.23 / 0.125), 1e-4 at 3 (belt_wrap_speed_test measures
// it against composite Simpson). At 4e-6 of a 0.1 m arc the length is off by 0.4 um, ~0.05 N of
// tension at 1.4e5 N/m: small against belt loads, but not the 1e-9 an earlier comment claimed (a
// finer rule would move every belted result by that much: the lead's call, docs/restraint.md §2).
constexpr double kPanel = kPi / 4.0;

// belt_small_angle_sincos, inlined into the quadrature (the same arithmetic).
inline void small_angle_sincos(double x, double* sn, double* cs) {
  const double x2 = x * x;
  *sn = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0 +
        x2 * (-1.0 / 39916800.0 + x2 * (1.0 / 6227020800.0)))))));
  *cs = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0 +
        x2 * (1.0 / 479001600.0 + x2 * (-1.0 / 87178291200.0)))))));
}

// |dX/dpsi|^2 / rho^2 = s^2 uu + c^2 vv + 2 s c uv: the Gram entries of the cut ellipse's u, v.
struct ArcMetric {
  double uu, vv, uv;
};

// small_angle_sincos on four angles at once (the same operations lane by lane, so the same
// results; SSE2 does two lanes per instruction).
[[gnu::always_inline]] inline void small_angle_sincos4(const Eigen::Array4d& x, Eigen::Array4d* sn, Eigen::Array4d* cs) {
  const Eigen::Array4d x2 = x * x;
  *sn = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0 +
        x2 * (-1.0 / 39916800.0 + x2 * (1.0 / 6227020800.0)))))));
  *cs = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0 +
        x2 * (1.0 / 479001600.0 + x2 * (-1.0 / 87178291200.0)))))));
}

// Arc length over [a, b] with cos(a), sin(a) given (composite 4-point Gauss-Legendre, panels of
// at most kPanel), m. The nodes' cos/sin come by angle addition from the start, the half
// panel's and the node offsets' from small_angle_sincos: no libm trigonometric call (the hot
// loop). The four nodes of a panel are evaluated as one 4-lane array; the sum is taken node by
// node in order, as the scalar loop did.
inline double arc_length_rule(const ArcMetric& g, double rho, double a, double ca, double sa, double b) {
  if (!(b > a)) return 0.0;
  const double x = (b - a) / kPanel;  // > 0: panels = ceil(x) (no libm call)
  int panels = static_cast<int>(x);
  if (panels < x) ++panels;
  panels = std::max(1, panels);
  const double h = (b - a) / panels;
  const double hh = 0.5 * h;
  // Lanes: the half panel, the outer and the inner node offsets.
  Eigen::Array4d sn, cs;
  small_angle_sincos4(Eigen::Array4d(hh, hh * kGlNode[0], hh * kGlNode[1], 0.0), &sn, &cs);
  const double shh = sn[0], chh = cs[0];
  const double ch = chh * chh - shh * shh, sh = 2.0 * shh * chh;
  double cm = ca * chh - sa * shh, sm = sa * chh + ca * shh;  // first panel centre, a + h/2
  const Eigen::Array4d co(cs[1], cs[2], cs[2], cs[1]);
  const Eigen::Array4d so(sn[1], sn[2], -sn[2], -sn[1]);
  const Eigen::Array4d w(kGlWeight[0], kGlWeight[1], kGlWeight[2], kGlWeight[3]);
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const Eigen::Array4d s = sm * co + cm * so;
    const Eigen::Array4d c = cm * co - sm * so;
    const Eigen::Array4d f = w * (s * s * g.uu + c * c * g.vv + 2.0 * s * c * g.uv).max(0.0).sqrt();
    sum += f[0];
    sum += f[1];
    sum += f[2];
    sum += f[3];
    const double cn = cm * ch - sm * sh;
    sm = sm * ch + cm * sh;
    cm = cn;
  }
  return rho * 0.5 * h * sum;
}

// `path`: a BeltPath, or anything with its u, v, rho, psi_p, psi_q and their cos and sin (the
// paired wrap's ArcView, read before its BeltPaths are built).
template <class Path>
ArcMetric arc_metric(const Path& path) {
  return ArcMetric{path.u.squaredNorm(), path.v.squaredNorm(), path.u.dot(path.v)};
}

double arc_length_from(const BeltPath& path, double a, double ca, double sa, double b) {
  return arc_length_rule(arc_metric(path), path.rho, a, ca, sa, b);
}

// Both arcs by arc_length_rule (kept out of line: the rarer case of a multi-panel arc).
template <class Path>
[[gnu::noinline]] void arc_lengths_by_panels(const Path& path, const BeltArcParameter& ap, double* arc_p,
                                             double* arc_q) {
  const ArcMetric g = arc_metric(path);
  *arc_p = arc_length_rule(g, path.rho, path.psi_p, path.cos_p, path.sin_p, ap.psi);
  *arc_q = arc_length_rule(g, path.rho, ap.psi, ap.c, ap.s, path.psi_q);
}

// The wrapped path's two arcs, lift_p -> application parameter -> lift_q, m. When each is a
// single panel (the usual case: a torso belt section turns well under a half turn), arc_length_rule's
// nodes and weights for both at once: their four node offsets in one 4-lane small_angle_sincos,
// and each half panel's cos and sin from its ends' (angle subtraction gives the arc's; it is at
// most a quarter turn, so its cosine is >= 0.7 and the half's comes from its root) instead of the
// series. Differs from two arc_length_rule calls by round-off.
template <class Path>
void arc_lengths(const Path& path, const BeltArcParameter& ap, double* arc_p, double* arc_q) {
  const ArcMetric g = arc_metric(path);
  const double h1 = ap.psi - path.psi_p, h2 = path.psi_q - ap.psi;
  if (h1 > 0.0 && h2 > 0.0 && h1 <= kPanel && h2 <= kPanel) {
    // Both single panels: straight-line code.
    const double hh1 = 0.5 * h1, hh2 = 0.5 * h2;
    Eigen::Array4d sn, cs;
    small_angle_sincos4(Eigen::Array4d(hh1 * kGlNode[0], hh1 * kGlNode[1], hh2 * kGlNode[0], hh2 * kGlNode[1]), &sn,
                        &cs);
    const double c1 = path.cos_p * ap.c + path.sin_p * ap.s, s1 = path.cos_p * ap.s - path.sin_p * ap.c;
    const double c2 = ap.c * path.cos_q + ap.s * path.sin_q, s2 = ap.c * path.sin_q - ap.s * path.cos_q;
    // Both roots as one 2-lane packet sqrt (correctly rounded, as std::sqrt): GCC had compiled
    // these two std::sqrt as unconditional libm calls, with the wrap's live registers spilled
    // around each.
    const Eigen::Array2d chh = (0.5 * (1.0 + Eigen::Array2d(c1, c2))).sqrt();
    const double chh1 = chh[0], chh2 = chh[1];
    const double shh1 = s1 / (2.0 * chh1), shh2 = s2 / (2.0 * chh2);
    const double cm1 = path.cos_p * chh1 - path.sin_p * shh1, sm1 = path.sin_p * chh1 + path.cos_p * shh1;
    const double cm2 = ap.c * chh2 - ap.s * shh2, sm2 = ap.s * chh2 + ap.c * shh2;
    const Eigen::Array4d co1(cs[0], cs[1], cs[1], cs[0]), so1(sn[0], sn[1], -sn[1], -sn[0]);
    const Eigen::Array4d co2(cs[2], cs[3], cs[3], cs[2]), so2(sn[2], sn[3], -sn[3], -sn[2]);
    const Eigen::Array4d w(kGlWeight[0], kGlWeight[1], kGlWeight[2], kGlWeight[3]);
    const Eigen::Array4d sa = sm1 * co1 + cm1 * so1, ca = cm1 * co1 - sm1 * so1;
    const Eigen::Array4d sb = sm2 * co2 + cm2 * so2, cb = cm2 * co2 - sm2 * so2;
    const Eigen::Array4d fa = w * (sa * sa * g.uu + ca * ca * g.vv + 2.0 * sa * ca * g.uv).max(0.0).sqrt();
    const Eigen::Array4d fb = w * (sb * sb * g.uu + cb * cb * g.vv + 2.0 * sb * cb * g.uv).max(0.0).sqrt();
    double sum1 = 0.0, sum2 = 0.0;
    sum1 += fa[0];
    sum1 += fa[1];
    sum1 += fa[2];
    sum1 += fa[3];
    sum2 += fb[0];
    sum2 += fb[1];
    sum2 += fb[2];
    sum2 += fb[3];
    *arc_p = path.rho * 0.5 * h1 * sum1;
    *arc_q = path.rho * 0.5 * h2 * sum2;
    return;
  }
  arc_lengths_by_panels(path, ap, arc_p, arc_q);
}

// Tangent point on a circle of radius rho about O seen from an end at (x, y) = r (cos alpha,
// sin alpha) from O: it lies at the angle alpha + g, cos g = rho / r (the right triangle O, end,
// tangent point). Gives cos and sin of alpha + g by angle addition, with sin g =
// sqrt((r - rho)(r + rho)) / r (well conditioned near tangency); an end on or inside the circle
// (r <= rho) has no tangent: g = 0.
[[gnu::always_inline]] inline void tangent_angle(double x, double y, double r, double rho, double* c, double* s) {
  // One reciprocal for the four quotients (a division costs several multiplications).
  const double ir = r > 0.0 ? 1.0 / r : 0.0;
  const double ca = r > 0.0 ? x * ir : 1.0, sa = r > 0.0 ? y * ir : 0.0;
  const double cg = r > rho ? rho * ir : 1.0;
  const double sg = r > rho ? std::sqrt((r - rho) * (r + rho)) * ir : 0.0;
  *c = ca * cg - sa * sg;
  *s = sa * cg + ca * sg;
}

// Frame algebra of the wrap written out in scalars: R^T x and R x for the segment rotation, and
// 3-vector dot products (Eigen's small fixed-size products were compiled as out-of-line loops here,
// about a tenth of the evaluation; docs/restraint.md §2 "speed").
[[gnu::always_inline]] inline Vec3 rotate_to_body(const Mat3& r, const Vec3& x) {
  return Vec3(r(0, 0) * x.x() + r(1, 0) * x.y() + r(2, 0) * x.z(), r(0, 1) * x.x() + r(1, 1) * x.y() + r(2, 1) * x.z(),
              r(0, 2) * x.x() + r(1, 2) * x.y() + r(2, 2) * x.z());
}
[[gnu::always_inline]] inline Vec3 rotate_to_world(const Mat3& r, const Vec3& x) {
  return Vec3(r(0, 0) * x.x() + r(0, 1) * x.y() + r(0, 2) * x.z(), r(1, 0) * x.x() + r(1, 1) * x.y() + r(1, 2) * x.z(),
              r(2, 0) * x.x() + r(2, 1) * x.y() + r(2, 2) * x.z());
}
[[gnu::always_inline]] inline double dot3(const Vec3& a, const Vec3& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}
// alpha x + beta y, coefficient by coefficient.
[[gnu::always_inline]] inline Vec3 combine(double alpha, const Vec3& x, double beta, const Vec3& y) {
  return Vec3(alpha * x.x() + beta * y.x(), alpha * x.y() + beta * y.y(), alpha * x.z() + beta * y.z());
}
// The cut ellipse's point origin + rho (-c u + s v).
[[gnu::always_inline]] inline Vec3 arc_point(const BeltPath& path, double c, double s) {
  const double a = -path.rho * c, b = path.rho * s;
  return Vec3(path.origin.x() + (a * path.u.x() + b * path.v.x()), path.origin.y() + (a * path.u.y() + b * path.v.y()),
              path.origin.z() + (a * path.u.z() + b * path.v.z()));
}

// belt_atan2, inlined into the wrap (a call there costs the caller its live registers: every
// xmm register is caller-saved).
[[gnu::always_inline]] inline double atan2_fast(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  // Both zero (atan2's signed-zero conventions), infinities and NaN: libm.
  if (!(ax > 0.0 || ay > 0.0) || !std::isfinite(ax + ay)) return std::atan2(y, x);
  // t = min / max in [0, 1]; Cephes atan (S. L. Moshier, Cephes Mathematical Library, atan.c):
  // above 0.66 reduced by atan t = pi/4 + atan((t - 1)/(t + 1)), then the rational
  // r + r z P(z) / Q(z), z = r^2, relative error about 1e-16 on |r| <= 0.66. The quadrant is put
  // back with pi/2 - a and pi - a, each with the rounding remainder of pi/2 (6.123e-17) added.
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - double(pi/2)
  const bool swap = ay > ax;
  const double t = swap ? ax / ay : ay / ax;
  const bool big = t > 0.66;
  const double r = big ? (t - 1.0) / (t + 1.0) : t;
  const double z = r * r;
  const double pz = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z - 7.500855792314704667340e1) * z -
                     1.228866684490136173410e2) * z - 6.485021904942025371773e1;
  const double qz = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z + 4.328810604912902668951e2) * z +
                     4.853903996359136964868e2) * z + 1.945506571482613964425e2;
  double a = r + r * z * pz / qz;
  if (big) a = 0.25 * kPi + (a + 0.5 * kMoreBits);
  if (swap) a = (0.5 * kPi - a) + kMoreBits;
  if (x < 0.0) a = (kPi - a) + 2.0 * kMoreBits;
  return std::signbit(y) ? -a : a;
}

// Two lanes of doubles (one SSE2 register), four (one AVX register; two SSE2 ones in a build
// without AVX) and their comparison masks (GCC/Clang vector extensions: the same operations as
// scalar code, lane by lane, so the same results).
using BeltLanes2 = pack4::Pack2;
typedef long long BeltMask2 __attribute__((vector_size(16)));
using BeltLanes4 = pack4::Pack4;
typedef long long BeltMask4 __attribute__((vector_size(32)));

// Bit k set when lane k of a comparison mask is true (one movemask instruction, where testing the
// lanes one by one extracts each).
[[gnu::always_inline]] inline int lane_bits(BeltMask2 m) {
#if defined(__SSE2__)
  return _mm_movemask_pd((__m128d)m);
#else
  return (m[0] != 0 ? 1 : 0) | (m[1] != 0 ? 2 : 0);
#endif
}
[[gnu::always_inline]] inline int lane_bits(BeltMask4 m) {
#if defined(__AVX__)
  return _mm256_movemask_pd((__m256d)m);
#else
  return lane_bits(BeltMask2{m[0], m[1]}) | (lane_bits(BeltMask2{m[2], m[3]}) << 2);
#endif
}
template <class M>
[[gnu::always_inline]] inline bool all_lanes(M m) {
  return lane_bits(m) == (1 << (sizeof(M) / sizeof(long long))) - 1;
}
template <class M>
[[gnu::always_inline]] inline bool any_lane(M m) {
  return lane_bits(m) != 0;
}

// atan2_fast on two (or four) independent arguments at once: both branches of each of
// atan2_fast's conditions are computed and the lane's one selected, so each lane gets
// atan2_fast's result bit for bit; wrap_planar's four angles go through it in two pairs (psi_p
// with psi_q; the wrap angle with the application parameter), about the cost of one scalar call
// per pair, and wrap_belts' angles four strands at a time. Lanes where atan2_fast defers to libm
// (both zero, infinite or NaN) are redone by it.
template <class V, class M>
[[gnu::always_inline]] inline V atan2_lanes_impl(V y, V x) {
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // as in atan2_fast
  const M sign = M{} | static_cast<long long>(0x8000000000000000ULL);
  const V ax = (V)((M)x & ~sign), ay = (V)((M)y & ~sign);
  const M swap = ay > ax;
  const V t = (swap ? ax : ay) / (swap ? ay : ax);
  const M big = t > 0.66;
  const V r = big ? (t - 1.0) / (t + 1.0) : t;
  const V z = r * r;
  const V pz = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z - 7.500855792314704667340e1) * z -
                         1.228866684490136173410e2) * z - 6.485021904942025371773e1;
  const V qz = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z + 4.328810604912902668951e2) * z +
                         4.853903996359136964868e2) * z + 1.945506571482613964425e2;
  V a = r + r * z * pz / qz;
  a = big ? 0.25 * kPi + (a + 0.5 * kMoreBits) : a;
  a = swap ? (0.5 * kPi - a) + kMoreBits : a;
  a = x < 0.0 ? (kPi - a) + 2.0 * kMoreBits : a;
  a = (V)((M)a ^ ((M)y & sign));  // signbit(y) ? -a : a
  // atan2_fast's libm lanes: s = |x| + |y| is > 0 and finite exactly when it computes.
  const V s = ax + ay;
  const M ok = (s > 0.0) & (s < std::numeric_limits<double>::infinity());
  constexpr int kLanes = static_cast<int>(sizeof(V) / sizeof(double));
  if (!all_lanes(ok)) [[unlikely]] {
    for (int i = 0; i < kLanes; ++i) a[i] = atan2_fast(y[i], x[i]);
  }
  return a;
}
[[gnu::always_inline]] inline BeltLanes2 atan2_fast2(BeltLanes2 y, BeltLanes2 x) {
  return atan2_lanes_impl<BeltLanes2, BeltMask2>(y, x);
}

// std::round (halves away from zero) without the libm call, for the small quotients below; the
// difference x - trunc(x) is exact, so the result is std::round's.
inline double round_half_away(double x) {
  if (!(std::abs(x) < 1e9)) return std::round(x);
  double k = static_cast<double>(static_cast<long long>(x));
  const double f = x - k;
  if (f >= 0.5) k += 1.0;
  else if (f <= -0.5) k -= 1.0;
  return k;
}

// belt_application, inlined into the wrap.
// From F.u, F.v and atan2(-F.v, F.u) (the wrap pairs that atan2 with another).
// `path`: a BeltPath, or anything with its psi_p, psi_q and their cos and sin.
template <class ArcEnds>
[[gnu::always_inline]] inline BeltArcParameter application_parameter_from(const ArcEnds& path, double fu, double fv,
                                                                         double psi) {
  BeltArcParameter a;
  a.psi = psi;
  const double n = std::sqrt(fu * fu + fv * fv);
  if (n > 0.0) {
    const double in = 1.0 / n;
    a.c = fu * in;
    a.s = -fv * in;
  } else {  // no in-plane load: atan2's convention for the zeros decides
    a.c = std::cos(a.psi);
    a.s = std::sin(a.psi);
  }
  // Of the two roots (psi, psi + pi) take the one where the outward radial direction opposes F
  // (the belt pushes into the body): radial . F = -cos psi F.u + sin psi F.v.
  if (-a.c * fu + a.s * fv > 0.0) {
    a.psi += kPi;
    a.c = -a.c;
    a.s = -a.s;
  }
  // Bring it next to the arc interval and clamp into it (with the ends' cos and sin).
  const double mid = 0.5 * (path.psi_p + path.psi_q);
  a.psi -= 2.0 * kPi * round_half_away((a.psi - mid) * (0.5 / kPi));
  if (a.psi < path.psi_p) a = BeltArcParameter{path.psi_p, path.cos_p, path.sin_p};
  else if (path.psi_q < a.psi) a = BeltArcParameter{path.psi_q, path.cos_q, path.sin_q};
  return a;
}

[[gnu::always_inline]] inline BeltArcParameter application_parameter(const BeltPath& path, const Vec3& force) {
  // X'(psi).F = rho (sin psi F.u + cos psi F.v) = 0 -> the in-plane normal is along F there.
  const double fu = dot3(force, path.u);
  const double fv = dot3(force, path.v);
  return application_parameter_from(path, fu, fv, atan2_fast(-fv, fu));
}

// alpha + g of tangent_angle as a number, on the branch of atan2(y, x) + g, which lies in
// (-pi, 3 pi / 2): with y >= 0 alpha is in [0, pi], so a negative atan2 of the sum means it
// passed pi; with y < 0 alpha + g lies in (-pi, pi / 2) and atan2 has it.
[[gnu::always_inline]] inline double tangent_angle_value(double y, double angle) {
  if (!std::signbit(y) && angle < 0.0) angle += 2.0 * kPi;
  return angle;
}

// The planar wrap of wrap_belt (only_if_line_cuts) and wrap_belt_toward. application_geometry:
// also the equal-tension application point and its normal (the parameter, with its cos and sin,
// is always found: the length split needs it).
BeltPath wrap_planar(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& p, const Vec3& q,
                     const Vec3& side, bool only_if_line_cuts, bool application_geometry = true) {
  BeltPath out;
  const Vec3 pq = q - p;
  const double lpq = std::sqrt(dot3(pq, pq));
  // Straight strand: the default when the plane misses the body or the line clears it.
  out.length = lpq;
  out.length_p = 0.5 * lpq;
  out.straight_p = lpq;
  out.dir_p = lpq > 0.0 ? Vec3(-pq * (1.0 / lpq)) : Vec3::Zero();
  out.dir_q = -out.dir_p;
  out.lift_p = q;
  out.lift_q = p;
  out.application_point = 0.5 * (p + q);
  if (!(lpq > 0.0)) return out;

  // Affine image in which the ellipsoid is the unit sphere: x' = S^-1 R^T (x - c). Planes map to
  // planes and tangency is preserved, so the tangent construction can be done on a circle.
  const Mat3& r = body.rotation;
  const Vec3 center = body.position + rotate_to_world(r, e.center);
  const Vec3& a = e.semi_axes;
  const Vec3 ia = a.cwiseInverse();  // S^-1: three divisions instead of one per coordinate mapped
  Vec3 ps = rotate_to_body(r, p - center).cwiseProduct(ia);
  Vec3 qs = rotate_to_body(r, q - center).cwiseProduct(ia);
  if (only_if_line_cuts) {
    // The belt lies on the body only where its straight line would cut into it. (A belt hanging
    // over a body with both ends beyond it, its line clear, is not represented: for torso belts
    // the anchor-buckle line always passes through the torso while the belt bears on it, and the
    // rule cannot be fooled by a body far away.) Checked first: a clear line needs no wrap.
    const Vec3 d = qs - ps;
    const double t = std::clamp(-dot3(ps, d) / dot3(d, d), 0.0, 1.0);
    const Vec3 closest = ps + t * d;
    if (!(dot3(closest, closest) < 1.0)) return out;
  }
  // An end inside the body (a buckle pressed into the pelvis, a guide on the surface) is taken
  // on the surface: the belt then leaves it tangentially and the path stays continuous as the end
  // crosses the surface (a radial lift-off would turn the belt direction abruptly).
  const double nps2 = dot3(ps, ps), nqs2 = dot3(qs, qs);
  if (nps2 < 1.0 && nps2 > 0.0) ps /= std::sqrt(nps2);
  if (nqs2 < 1.0 && nqs2 > 0.0) qs /= std::sqrt(nqs2);
  const Vec3 sides = rotate_to_body(r, side).cwiseProduct(ia);
  Vec3 ea = qs - ps;
  ea *= 1.0 / std::sqrt(dot3(ea, ea));
  Vec3 ev = sides - dot3(sides, ea) * ea;
  const double evn = std::sqrt(dot3(ev, ev));
  if (!(evn > 1e-12)) return out;
  ev *= 1.0 / evn;
  const Vec3 n = ea.cross(ev);
  const double h = dot3(n, ps);
  if (std::abs(h) >= 1.0) return out;  // the plane misses the ellipsoid
  const double rho = std::sqrt(1.0 - h * h);
  const Vec3 m = h * n;

  // 2-D coordinates in the cut plane (u along PQ, v to the belt's side).
  const Vec3 pm = ps - m, qm = qs - m;
  const double up = dot3(pm, ea), vp = dot3(pm, ev);
  const double uq = dot3(qm, ea), vq = dot3(qm, ev);
  // psi runs over the top (+v) from the -u end (psi = 0) to the +u end (psi = pi):
  // psi_p = atan2(vp, -up) + g_p and psi_q = pi - (atan2(vq, uq) + g_q), g the tangent angles.
  // Their cos and sin are algebraic (tangent_angle); one atan2 each gives the numbers.
  const double rp = std::sqrt(up * up + vp * vp), rq = std::sqrt(uq * uq + vq * vq);
  double cp = 1.0, sp = 0.0, cw = 1.0, sw = 0.0;
  tangent_angle(-up, vp, rp, rho, &cp, &sp);
  tangent_angle(uq, vq, rq, rho, &cw, &sw);
  const BeltLanes2 angles = atan2_fast2(BeltLanes2{sp, sw}, BeltLanes2{cp, cw});
  const double psi_p = tangent_angle_value(vp, angles[0]);
  const double psi_q = kPi - tangent_angle_value(vq, angles[1]);
  if (!(psi_q > psi_p)) return out;  // the straight line clears the body on this side

  out.wrapped = true;
  out.rho = rho;
  out.cut_center = m;
  out.cut_u = ea;
  out.cut_v = ev;
  out.psi_p = psi_p;
  out.psi_q = psi_q;
  out.cos_p = cp;
  out.sin_p = sp;
  out.cos_q = -cw;  // cos(pi - w)
  out.sin_q = sw;   // sin(pi - w)
  out.origin = center + rotate_to_world(r, m.cwiseProduct(a));
  out.u = rotate_to_world(r, ea.cwiseProduct(a));
  out.v = rotate_to_world(r, ev.cwiseProduct(a));
  out.lift_p = arc_point(out, out.cos_p, out.sin_p);
  out.lift_q = arc_point(out, out.cos_q, out.sin_q);
  // Along the tangent dX/dpsi = rho (sin psi u + cos psi v) (rho > 0 drops out of the unit vectors).
  const Vec3 tp = combine(out.sin_p, out.u, out.cos_p, out.v);
  const Vec3 tq = combine(out.sin_q, out.u, out.cos_q, out.v);
  out.dir_p = tp * (-1.0 / std::sqrt(dot3(tp, tp)));
  out.dir_q = tq * (1.0 / std::sqrt(dot3(tq, tq)));
  const Vec3 lp = p - out.lift_p, lq = q - out.lift_q;
  out.straight_p = std::sqrt(dot3(lp, lp));
  out.straight_q = std::sqrt(dot3(lq, lq));
  // Turning angle of the belt direction (-dir_p -> dir_q). An affine map keeps a turn below or
  // above a half turn on the same side of it, so the sphere-image arc decides the branch.
  const Vec3 t1 = -out.dir_p;
  const Vec3 t1xq = t1.cross(out.dir_q);
  // Application point for equal tensions on both sides (the frictionless case): its atan2 is
  // paired with the turn's.
  const Vec3 f = out.dir_p + out.dir_q;
  const double fu = dot3(f, out.u), fv = dot3(f, out.v);
  const BeltLanes2 turn_app =
      atan2_fast2(BeltLanes2{std::sqrt(dot3(t1xq, t1xq)), -fv}, BeltLanes2{dot3(t1, out.dir_q), fu});
  const double turn = turn_app[0];
  out.wrap_angle = (psi_q - psi_p) > kPi ? 2.0 * kPi - turn : turn;
  const BeltArcParameter ap = application_parameter_from(out, fu, fv, turn_app[1]);
  out.psi_application = ap.psi;
  out.cos_application = ap.c;
  out.sin_application = ap.s;
  if (application_geometry) {
    out.application_point = arc_point(out, ap.c, ap.s);
    // Outward normal there from its unit-sphere image x' (the gradient of |S^-1 x'|: R S^-1 x').
    const Vec3 xs = m + combine(-rho * ap.c, ea, rho * ap.s, ev);
    const Vec3 g = rotate_to_world(r, xs.cwiseProduct(ia));
    out.normal = g * (1.0 / std::sqrt(dot3(g, g)));
  }
  double arc_p = 0.0, arc_q = 0.0;
  arc_lengths(out, ap, &arc_p, &arc_q);
  out.length_p = out.straight_p + arc_p;
  out.length = out.length_p + arc_q + out.straight_q;
  return out;
}

// Several wraps at once (wrap_belts: the lap halves and the shoulder strap(s) of one evaluation,
// each over its own ellipsoid and body motion; wrap_belt_pair), lane k for strand k: wrap_planar's
// operations in wrap_planar's order on 2- or 4-lane vectors (one SSE2 or AVX instruction where the
// scalar code takes two or four), so each lane's numbers are wrap_planar's bit for bit.
// Branches become per-lane selects; a lane that would leave wrap_planar early (a straight strand)
// is redone by wrap_planar alone. No FMA can enter (the build has no -mfma; and the source states
// every product and sum as wrap_planar does).
template <class V>
struct LaneMask;
template <>
struct LaneMask<BeltLanes2> {
  using type = BeltMask2;
};
template <>
struct LaneMask<BeltLanes4> {
  using type = BeltMask4;
};
template <class V>
using MaskOf = typename LaneMask<V>::type;
template <class V>
inline constexpr int kLaneCount = static_cast<int>(sizeof(V) / sizeof(double));
template <class V>
[[gnu::always_inline]] inline V atan2_lanes(V y, V x) {
  return atan2_lanes_impl<V, MaskOf<V>>(y, x);
}

template <class V>
struct Lanes3 {
  V x, y, z;
};
// A rotation matrix lane by lane: r[i][j] is R(i, j).
template <class V>
struct LaneRotation {
  V r[3][3];
};

[[gnu::always_inline]] inline BeltLanes2 sqrt_lanes(BeltLanes2 v) {
#if defined(__SSE2__)
  return (BeltLanes2)_mm_sqrt_pd((__m128d)v);  // correctly rounded, as std::sqrt
#else
  return BeltLanes2{std::sqrt(v[0]), std::sqrt(v[1])};
#endif
}
[[gnu::always_inline]] inline BeltLanes4 sqrt_lanes(BeltLanes4 v) {
#if defined(__AVX__)
  return (BeltLanes4)_mm256_sqrt_pd((__m256d)v);  // correctly rounded, as std::sqrt
#else
  const BeltLanes2 lo = sqrt_lanes(BeltLanes2{v[0], v[1]}), hi = sqrt_lanes(BeltLanes2{v[2], v[3]});
  return BeltLanes4{lo[0], lo[1], hi[0], hi[1]};
#endif
}
template <class V>
[[gnu::always_inline]] inline V select_lanes(MaskOf<V> m, V a, V b) {
  return m ? a : b;
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> select3(MaskOf<V> m, const Lanes3<V>& a, const Lanes3<V>& b) {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
template <class V>
[[gnu::always_inline]] inline Vec3 lane_of(const Lanes3<V>& v, int k) {
  return Vec3(v.x[k], v.y[k], v.z[k]);
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> sub3(const Lanes3<V>& a, const Lanes3<V>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> add3(const Lanes3<V>& a, const Lanes3<V>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> neg3(const Lanes3<V>& a) {
  return {-a.x, -a.y, -a.z};
}
// x s (Eigen's v * s and s * v: coefficient times scalar).
template <class V>
[[gnu::always_inline]] inline Lanes3<V> scale3(const Lanes3<V>& a, V s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> div3(const Lanes3<V>& a, V s) {
  return {a.x / s, a.y / s, a.z / s};
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> cwise3(const Lanes3<V>& a, const Lanes3<V>& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
template <class V>
[[gnu::always_inline]] inline V dot3(const Lanes3<V>& a, const Lanes3<V>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
// Eigen's cross (Geometry/OrthoMethods.h), coefficient by coefficient.
template <class V>
[[gnu::always_inline]] inline Lanes3<V> cross3(const Lanes3<V>& a, const Lanes3<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> rotate_to_body(const LaneRotation<V>& m, const Lanes3<V>& x) {
  const auto& r = m.r;
  return {r[0][0] * x.x + r[1][0] * x.y + r[2][0] * x.z, r[0][1] * x.x + r[1][1] * x.y + r[2][1] * x.z,
          r[0][2] * x.x + r[1][2] * x.y + r[2][2] * x.z};
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> rotate_to_world(const LaneRotation<V>& m, const Lanes3<V>& x) {
  const auto& r = m.r;
  return {r[0][0] * x.x + r[0][1] * x.y + r[0][2] * x.z, r[1][0] * x.x + r[1][1] * x.y + r[1][2] * x.z,
          r[2][0] * x.x + r[2][1] * x.y + r[2][2] * x.z};
}
template <class V>
[[gnu::always_inline]] inline Lanes3<V> combine(V alpha, const Lanes3<V>& x, V beta, const Lanes3<V>& y) {
  return {alpha * x.x + beta * y.x, alpha * x.y + beta * y.y, alpha * x.z + beta * y.z};
}
// arc_point: origin + rho (-c u + s v).
template <class V>
[[gnu::always_inline]] inline Lanes3<V> arc_point(const Lanes3<V>& origin, const Lanes3<V>& u, const Lanes3<V>& v,
                                                  V rho, V c, V s) {
  const V a = -rho * c, b = rho * s;
  return {origin.x + (a * u.x + b * v.x), origin.y + (a * u.y + b * v.y), origin.z + (a * u.z + b * v.z)};
}
// tangent_angle lane by lane (its branches as selects).
template <class V>
[[gnu::always_inline]] inline void tangent_angle(V x, V y, V r, V rho, V* c, V* s) {
  using M = MaskOf<V>;
  const V zero = V{}, one = V{} + 1.0;
  const M pos = r > 0.0, out = r > rho;
  const V ir = select_lanes<V>(pos, 1.0 / r, zero);
  const V ca = select_lanes<V>(pos, x * ir, one), sa = select_lanes<V>(pos, y * ir, zero);
  const V cg = select_lanes<V>(out, rho * ir, one);
  const V sg = select_lanes<V>(out, sqrt_lanes((r - rho) * (r + rho)) * ir, zero);
  *c = ca * cg - sa * sg;
  *s = sa * cg + ca * sg;
}
template <class V>
[[gnu::always_inline]] inline MaskOf<V> sign_bits() {
  return MaskOf<V>{} | static_cast<long long>(0x8000000000000000ULL);
}
// tangent_angle_value lane by lane.
template <class V>
[[gnu::always_inline]] inline V tangent_angle_value(V y, V angle) {
  using M = MaskOf<V>;
  const M y_nonneg = ((M)y & sign_bits<V>()) == 0;
  return select_lanes<V>(y_nonneg & (angle < 0.0), angle + 2.0 * kPi, angle);
}

// x rounded toward zero lane by lane (static_cast<double>(static_cast<long long>(x)) for |x| < 1e9).
[[gnu::always_inline]] inline BeltLanes2 trunc_lanes(BeltLanes2 x) {
#if defined(__SSE4_1__)
  return (BeltLanes2)_mm_round_pd((__m128d)x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
#else
  for (int k = 0; k < 2; ++k) x[k] = std::abs(x[k]) < 1e9 ? static_cast<double>(static_cast<long long>(x[k])) : x[k];
  return x;
#endif
}
[[gnu::always_inline]] inline BeltLanes4 trunc_lanes(BeltLanes4 x) {
#if defined(__AVX__)
  return (BeltLanes4)_mm256_round_pd((__m256d)x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
#else
  const BeltLanes2 lo = trunc_lanes(BeltLanes2{x[0], x[1]}), hi = trunc_lanes(BeltLanes2{x[2], x[3]});
  return BeltLanes4{lo[0], lo[1], hi[0], hi[1]};
#endif
}

// application_parameter_from lane by lane, its branches as selects (the same operations, so each
// lane's parameter, cosine and sine are application_parameter_from's bit for bit); a wanted lane
// where it takes a rare branch (no in-plane load: libm cos and sin; a parameter beyond 1e9
// turns, or NaN: libm round) is redone by it.
template <class V>
[[gnu::always_inline]] inline void application_parameter_lanes(V psi_p, V psi_q, V cos_p, V sin_p, V cos_q, V sin_q,
                                                               V fu, V fv, V psi0, MaskOf<V> wanted, V* out_psi,
                                                               V* out_c, V* out_s) {
  using M = MaskOf<V>;
  const V n = sqrt_lanes(fu * fu + fv * fv);
  const V in = 1.0 / n;
  V c = fu * in, s = -fv * in;
  // The root where the belt pushes into the body.
  const M flip = (-c * fu + s * fv) > 0.0;
  V psi = select_lanes<V>(flip, psi0 + kPi, psi0);
  c = select_lanes<V>(flip, -c, c);
  s = select_lanes<V>(flip, -s, s);
  // round_half_away((psi - mid) / 2 pi): the truncation (+ 0.0: the cast's +0 for -1 < x <= -0),
  // then the half away from zero.
  const V mid = 0.5 * (psi_p + psi_q);
  const V x = (psi - mid) * (0.5 / kPi);
  const M fast = (n > 0.0) & ((V)((M)x & ~sign_bits<V>()) < 1e9);
  V k = trunc_lanes(x) + 0.0;
  const V f = x - k;
  k = select_lanes<V>(f >= 0.5, k + 1.0, select_lanes<V>(f <= -0.5, k - 1.0, k));
  psi -= 2.0 * kPi * k;
  // Clamped into the arc (with the ends' cos and sin).
  const M below = psi < psi_p, above = psi_q < psi;
  *out_psi = select_lanes<V>(below, psi_p, select_lanes<V>(above, psi_q, psi));
  *out_c = select_lanes<V>(below, cos_p, select_lanes<V>(above, cos_q, c));
  *out_s = select_lanes<V>(below, sin_p, select_lanes<V>(above, sin_q, s));
  const int redo = lane_bits(wanted & ~fast);
  if (redo != 0) [[unlikely]] {
    struct ArcEnds {
      double psi_p, psi_q, cos_p, sin_p, cos_q, sin_q;
    };
    for (int j = 0; j < kLaneCount<V>; ++j) {
      if (((redo >> j) & 1) == 0) continue;
      const BeltArcParameter a = application_parameter_from(
          ArcEnds{psi_p[j], psi_q[j], cos_p[j], sin_p[j], cos_q[j], sin_q[j]}, fu[j], fv[j], psi0[j]);
      (*out_psi)[j] = a.psi;
      (*out_c)[j] = a.c;
      (*out_s)[j] = a.s;
    }
  }
}

// What arc_lengths reads of one strand's wrapped path.
struct ArcView {
  Vec3 u, v;
  double rho, psi_p, psi_q, cos_p, sin_p, cos_q, sin_q;
};

// wrap_planar(*s.e, *s.body, *s.p, *s.q, *s.c - *s.p, true, s.application_geometry) for the
// strands of the first `count` lanes (at least one), in one pass of V's lanes; lanes from count
// on repeat the last strand and are returned as default BeltPaths.
template <class V, std::size_t... K>
std::array<BeltPath, sizeof...(K)> wrap_lanes(const std::array<BeltStrand, sizeof...(K)>& strands, int count,
                                             std::index_sequence<K...>) {
  using M = MaskOf<V>;
  constexpr int kN = kLaneCount<V>;
  static_assert(kN == static_cast<int>(sizeof...(K)));
  const int last = std::clamp(count, 1, kN) - 1;
  const auto strand = [&](int k) -> const BeltStrand& { return strands[static_cast<std::size_t>(std::min(k, last))]; };
  const auto gather = [&](auto value) { return V{value(strand(static_cast<int>(K)))...}; };
  const auto gather3 = [&](auto vec) {
    return Lanes3<V>{gather([&](const BeltStrand& s) { return vec(s).x(); }),
                     gather([&](const BeltStrand& s) { return vec(s).y(); }),
                     gather([&](const BeltStrand& s) { return vec(s).z(); })};
  };
  const Lanes3<V> p2 = gather3([](const BeltStrand& s) -> const Vec3& { return *s.p; });
  const Lanes3<V> q2 = gather3([](const BeltStrand& s) -> const Vec3& { return *s.q; });
  const Lanes3<V> side = sub3(gather3([](const BeltStrand& s) -> const Vec3& { return *s.c; }), p2);  // c - p
  const Lanes3<V> pq = sub3(q2, p2);
  const V lpq = sqrt_lanes(dot3(pq, pq));
  M ok = lpq > 0.0;
  // The frame, as in wrap_planar, lane by lane.
  LaneRotation<V> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.r[i][j] = gather([&](const BeltStrand& s) { return s.body->rotation(i, j); });
  const Lanes3<V> center = add3(gather3([](const BeltStrand& s) -> const Vec3& { return s.body->position; }),
                                rotate_to_world(r, gather3([](const BeltStrand& s) -> const Vec3& { return s.e->center; })));
  const Lanes3<V> a = gather3([](const BeltStrand& s) -> const Vec3& { return s.e->semi_axes; });
  const Lanes3<V> ia = {1.0 / a.x, 1.0 / a.y, 1.0 / a.z};  // Eigen's cwiseInverse
  Lanes3<V> ps = cwise3(rotate_to_body(r, sub3(p2, center)), ia);
  Lanes3<V> qs = cwise3(rotate_to_body(r, sub3(q2, center)), ia);
  {
    // only_if_line_cuts; std::clamp(t, 0, 1) as selects (NaN passes through, as there).
    const Lanes3<V> d = sub3(qs, ps);
    const V t0 = -dot3(ps, d) / dot3(d, d);
    const V t1 = select_lanes<V>(t0 < 0.0, V{}, t0);
    const V t = select_lanes<V>(1.0 < t1, V{} + 1.0, t1);
    const Lanes3<V> closest = add3(ps, scale3(d, t));
    ok &= dot3(closest, closest) < 1.0;
  }
  // An end inside the body is taken onto the surface (as in wrap_planar). Rare (a buckle or plate
  // edge a hair inside the pelvis): the square root and three divisions only when a lane needs them.
  const V nps2 = dot3(ps, ps), nqs2 = dot3(qs, qs);
  const M inside_p = (nps2 < 1.0) & (nps2 > 0.0), inside_q = (nqs2 < 1.0) & (nqs2 > 0.0);
  if (any_lane(inside_p)) ps = select3<V>(inside_p, div3(ps, sqrt_lanes(nps2)), ps);
  if (any_lane(inside_q)) qs = select3<V>(inside_q, div3(qs, sqrt_lanes(nqs2)), qs);
  const Lanes3<V> sides = cwise3(rotate_to_body(r, side), ia);
  Lanes3<V> ea = sub3(qs, ps);
  ea = scale3(ea, 1.0 / sqrt_lanes(dot3(ea, ea)));
  Lanes3<V> ev = sub3(sides, scale3(ea, dot3(sides, ea)));
  const V evn = sqrt_lanes(dot3(ev, ev));
  ok &= evn > 1e-12;
  ev = scale3(ev, 1.0 / evn);
  const Lanes3<V> n = cross3(ea, ev);
  const V h = dot3(n, ps);
  ok &= ~((V)((M)h & ~sign_bits<V>()) >= 1.0);  // the plane misses the ellipsoid
  const V rho = sqrt_lanes(1.0 - h * h);
  const Lanes3<V> m = scale3(n, h);
  const Lanes3<V> pm = sub3(ps, m), qm = sub3(qs, m);
  const V up = dot3(pm, ea), vp = dot3(pm, ev);
  const V uq = dot3(qm, ea), vq = dot3(qm, ev);
  const V rp = sqrt_lanes(up * up + vp * vp), rq = sqrt_lanes(uq * uq + vq * vq);
  V cp, sp, cw, sw;
  tangent_angle(-up, vp, rp, rho, &cp, &sp);
  tangent_angle(uq, vq, rq, rho, &cw, &sw);
  const V psi_p = tangent_angle_value(vp, atan2_lanes(sp, cp));
  const V psi_q = kPi - tangent_angle_value(vq, atan2_lanes(sw, cw));
  ok &= psi_q > psi_p;
  const int wraps = lane_bits(ok);  // bit k: lane k wraps
  const V cq = -cw, sq = sw;  // cos and sin of pi - w
  const Lanes3<V> origin = add3(center, rotate_to_world(r, cwise3(m, a)));
  const Lanes3<V> u = rotate_to_world(r, cwise3(ea, a));
  const Lanes3<V> v = rotate_to_world(r, cwise3(ev, a));
  const Lanes3<V> lift_p = arc_point(origin, u, v, rho, cp, sp);
  const Lanes3<V> lift_q = arc_point(origin, u, v, rho, cq, sq);
  const Lanes3<V> tp = combine(sp, u, cp, v);
  const Lanes3<V> tq = combine(sq, u, cq, v);
  const Lanes3<V> dir_p = scale3(tp, -1.0 / sqrt_lanes(dot3(tp, tp)));
  const Lanes3<V> dir_q = scale3(tq, 1.0 / sqrt_lanes(dot3(tq, tq)));
  const Lanes3<V> lp = sub3(p2, lift_p), lq = sub3(q2, lift_q);
  const V straight_p = sqrt_lanes(dot3(lp, lp)), straight_q = sqrt_lanes(dot3(lq, lq));
  const Lanes3<V> t1 = neg3(dir_p);
  const Lanes3<V> t1xq = cross3(t1, dir_q);
  const Lanes3<V> f = add3(dir_p, dir_q);
  const V fu = dot3(f, u), fv = dot3(f, v);
  const V turn = atan2_lanes(sqrt_lanes(dot3(t1xq, t1xq)), dot3(t1, dir_q));
  const V psi_app = atan2_lanes(-fv, fu);
  const V wrap_angle = select_lanes<V>((psi_q - psi_p) > kPi, 2.0 * kPi - turn, turn);
  // The equal-tension application parameter (its branches as selects; a lane that does not wrap
  // gets numbers nobody reads), then its point and normal for all (a lane that does not want them
  // gets wrap_planar's defaults).
  V ap_psi, ac, as;
  application_parameter_lanes<V>(psi_p, psi_q, cp, sp, cq, sq, fu, fv, psi_app, ok, &ap_psi, &ac, &as);
  const Lanes3<V> x = arc_point(origin, u, v, rho, ac, as);
  const Lanes3<V> xs = add3(m, combine(-rho * ac, ea, rho * as, ev));
  const Lanes3<V> g = rotate_to_world(r, cwise3(xs, ia));
  const Lanes3<V> normal = scale3(g, 1.0 / sqrt_lanes(dot3(g, g)));
  // Each strand's path built in place (designated initialisers, every field once: no cleared
  // BeltPath to overwrite), its arc lengths first from the lanes.
  const auto make = [&](int k) {
    const BeltStrand& sk = strand(k);
    const ArcView arc{lane_of(u, k), lane_of(v, k), rho[k], psi_p[k], psi_q[k], cp[k], sp[k], cq[k], sq[k]};
    double arc_p = 0.0, arc_q = 0.0;
    const BeltArcParameter ap{ap_psi[k], ac[k], as[k]};
    arc_lengths(arc, ap, &arc_p, &arc_q);
    const double length_p = straight_p[k] + arc_p;
    return BeltPath{.wrapped = true,
                    .length = length_p + arc_q + straight_q[k],
                    .length_p = length_p,
                    .straight_p = straight_p[k],
                    .straight_q = straight_q[k],
                    .wrap_angle = wrap_angle[k],
                    .lift_p = lane_of(lift_p, k),
                    .lift_q = lane_of(lift_q, k),
                    .dir_p = lane_of(dir_p, k),
                    .dir_q = lane_of(dir_q, k),
                    .application_point = sk.application_geometry ? lane_of(x, k) : Vec3(0.5 * (*sk.p + *sk.q)),
                    .normal = sk.application_geometry ? lane_of(normal, k) : Vec3(Vec3::Zero()),
                    .origin = lane_of(origin, k),
                    .u = arc.u,
                    .v = arc.v,
                    .rho = rho[k],
                    .cut_center = lane_of(m, k),
                    .cut_u = lane_of(ea, k),
                    .cut_v = lane_of(ev, k),
                    .psi_p = psi_p[k],
                    .psi_q = psi_q[k],
                    .psi_application = ap.psi,
                    .cos_p = cp[k],
                    .sin_p = sp[k],
                    .cos_q = cq[k],
                    .sin_q = sq[k],
                    .cos_application = ap.c,
                    .sin_application = ap.s};
  };
  // A lane that does not wrap: wrap_planar's own early returns (a straight strand).
  const auto path = [&](int k) {
    if (k >= count) return BeltPath{};
    if ((wraps >> k) & 1) [[likely]]
      return make(k);
    const BeltStrand& sk = strand(k);
    return wrap_planar(*sk.e, *sk.body, *sk.p, *sk.q, *sk.c - *sk.p, true, sk.application_geometry);
  };
  return {path(static_cast<int>(K))...};
}

// belt_application_direction and belt_arc_normal, inlined into their public forms and into
// belt_application_geometry (one call for the application point and its normal).
[[gnu::always_inline]] inline BeltArcParameter application_direction(const BeltPath& path, const Vec3& force) {
  const double fu = dot3(force, path.u);
  const double fv = dot3(force, path.v);
  const double n = std::sqrt(fu * fu + fv * fv);
  if (!(n > 0.0)) {
    const BeltArcParameter a = application_parameter(path, force);
    return BeltArcParameter{0.0, a.c, a.s};
  }
  // The root (cos, sin) of belt_application, and on the side where the belt pushes into the body.
  const double in = 1.0 / n;
  double c = fu * in, s = -fv * in;
  if (-c * fu + s * fv > 0.0) {
    c = -c;
    s = -s;
  }
  // On the arc psi_p -> psi_q (counter-clockwise, span in (0, 2 pi))? With sin(X - P) and
  // sin(Q - X) from cross products: a span up to a half turn holds X where both are >= 0; a
  // longer one misses only where both are < 0.
  const double after_p = path.cos_p * s - path.sin_p * c;
  const double before_q = c * path.sin_q - s * path.cos_q;
  const bool on_arc = (path.psi_q - path.psi_p) > kPi ? !(after_p < 0.0 && before_q < 0.0)
                                                      : (after_p >= 0.0 && before_q >= 0.0);
  if (!on_arc) {
    // Off the arc: the nearer end (the larger cosine of the angle to it), as belt_application's clamp.
    if (c * path.cos_p + s * path.sin_p >= c * path.cos_q + s * path.sin_q) {
      c = path.cos_p;
      s = path.sin_p;
    } else {
      c = path.cos_q;
      s = path.sin_q;
    }
  }
  return BeltArcParameter{0.0, c, s};
}

[[gnu::always_inline]] inline Vec3 arc_normal(const BeltEllipsoid& e, const RestraintBodyMotion& body,
                                              const BeltPath& path, const BeltArcParameter& a) {
  // The gradient of |S^-1 x'| at the image point x' (unit): R S^-1 x' (as in the wrap).
  const Vec3 xs = path.cut_center + combine(-path.rho * a.c, path.cut_u, path.rho * a.s, path.cut_v);
  const Vec3 g = rotate_to_world(body.rotation, xs.cwiseQuotient(e.semi_axes));
  return g * (1.0 / std::sqrt(dot3(g, g)));
}

}  // namespace

double belt_atan2(double y, double x) { return atan2_fast(y, x); }

std::array<double, 2> belt_atan2_pair(double y0, double x0, double y1, double x1) {
  const BeltLanes2 a = atan2_fast2(BeltLanes2{y0, y1}, BeltLanes2{x0, x1});
  return {a[0], a[1]};
}

void belt_small_angle_sincos(double x, double* sn, double* cs) { small_angle_sincos(x, sn, cs); }

Vec3 ellipsoid_center_world(const BeltEllipsoid& e, const RestraintBodyMotion& body) {
  return body.position + body.rotation * e.center;
}

Vec3 body_point_velocity(const RestraintBodyMotion& body, const Vec3& x) {
  return body.velocity + body.angular_velocity.cross(x - body.position);
}

double ellipsoid_level(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& x, Vec3* gradient) {
  const Vec3 local = body.rotation.transpose() * (x - ellipsoid_center_world(e, body));
  const Vec3 s = local.cwiseQuotient(e.semi_axes);
  const double r = s.norm();
  if (gradient != nullptr) {
    // d|s|/dx = R (s / a) / |s|
    *gradient = r > 0.0 ? Vec3(body.rotation * s.cwiseQuotient(e.semi_axes) / r) : Vec3(body.rotation.col(0));
  }
  return r - 1.0;
}

Vec3 ellipsoid_normal(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& x) {
  const Mat3& r = body.rotation;
  const Vec3 local = rotate_to_body(r, x - (body.position + rotate_to_world(r, e.center)));
  const Vec3& a = e.semi_axes;
  const Vec3 g(local.x() / (a.x() * a.x()), local.y() / (a.y() * a.y()), local.z() / (a.z() * a.z()));
  const double n = std::sqrt(dot3(g, g));
  return n > 0.0 ? Vec3(rotate_to_world(r, g) * (1.0 / n)) : Vec3(r.col(0));
}

Vec3 belt_arc_point(const BeltPath& path, double psi) {
  return path.origin + path.rho * (-std::cos(psi) * path.u + std::sin(psi) * path.v);
}

Vec3 belt_arc_point(const BeltPath& path, const BeltArcParameter& a) { return arc_point(path, a.c, a.s); }

Vec3 belt_arc_tangent(const BeltPath& path, double psi) {
  return path.rho * (std::sin(psi) * path.u + std::cos(psi) * path.v);
}

double belt_arc_length(const BeltPath& path, double a, double b) {
  return arc_length_from(path, a, std::cos(a), std::sin(a), b);
}


BeltArcParameter belt_application(const BeltPath& path, const Vec3& force) { return application_parameter(path, force); }

Vec3 belt_application_point(const BeltPath& path, const Vec3& force) {
  return belt_arc_point(path, belt_application_direction(path, force));
}

Vec3 belt_arc_normal(const BeltEllipsoid& e, const RestraintBodyMotion& body, const BeltPath& path,
                     const BeltArcParameter& a) {
  return arc_normal(e, body, path, a);
}

BeltArcParameter belt_application_direction(const BeltPath& path, const Vec3& force) {
  return application_direction(path, force);
}

BeltArcGeometry belt_arc_geometry(const BeltEllipsoid& e, const RestraintBodyMotion& body, const BeltPath& path,
                                  const BeltArcParameter& a) {
  return BeltArcGeometry{arc_point(path, a.c, a.s), arc_normal(e, body, path, a)};
}

BeltArcGeometry belt_application_geometry(const BeltEllipsoid& e, const RestraintBodyMotion& body,
                                          const BeltPath& path, const Vec3& force) {
  const BeltArcParameter a = application_direction(path, force);
  return BeltArcGeometry{arc_point(path, a.c, a.s), arc_normal(e, body, path, a)};
}

double belt_application_parameter(const BeltPath& path, const Vec3& force) { return belt_application(path, force).psi; }

BeltPath wrap_belt(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& p, const Vec3& q,
                   const Vec3& c, bool application_geometry) {
  return wrap_planar(e, body, p, q, c - p, true, application_geometry);
}

BeltPath wrap_belt_toward(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& p, const Vec3& q,
                          const Vec3& side) {
  return wrap_planar(e, body, p, q, side, false);
}

std::array<BeltPath, 2> wrap_belt_pair(const BeltEllipsoid& e, const RestraintBodyMotion& body,
                                       const BeltStrandEnds& s0, const BeltStrandEnds& s1) {
  const std::array<BeltStrand, 2> strands = {BeltStrand{&e, &body, s0.p, s0.q, s0.c, s0.application_geometry},
                                             BeltStrand{&e, &body, s1.p, s1.q, s1.c, s1.application_geometry}};
  return wrap_lanes<BeltLanes2>(strands, 2, std::make_index_sequence<2>{});
}

std::array<BeltArcParameter, 4> belt_application4(const std::array<const BeltPath*, 4>& paths,
                                                  const std::array<Vec3, 4>& forces) {
  BeltLanes4 fu, fv, psi_p, psi_q, cp, sp, cq, sq;
  for (int k = 0; k < 4; ++k) {
    const BeltPath& path = *paths[k];
    fu[k] = dot3(forces[k], path.u);
    fv[k] = dot3(forces[k], path.v);
    psi_p[k] = path.psi_p;
    psi_q[k] = path.psi_q;
    cp[k] = path.cos_p;
    sp[k] = path.sin_p;
    cq[k] = path.cos_q;
    sq[k] = path.sin_q;
  }
  const BeltLanes4 psi = atan2_lanes(-fv, fu);  // as application_parameter
  BeltLanes4 a, c, s;
  application_parameter_lanes<BeltLanes4>(psi_p, psi_q, cp, sp, cq, sq, fu, fv, psi, BeltMask4{} == 0, &a, &c, &s);
  return {BeltArcParameter{a[0], c[0], s[0]}, BeltArcParameter{a[1], c[1], s[1]}, BeltArcParameter{a[2], c[2], s[2]},
          BeltArcParameter{a[3], c[3], s[3]}};
}

std::array<BeltPath, 4> wrap_belts(const std::array<BeltStrand, 4>& strands, int count) {
  return wrap_lanes<BeltLanes4>(strands, count, std::make_index_sequence<4>{});
}

}  // namespace seatsim
