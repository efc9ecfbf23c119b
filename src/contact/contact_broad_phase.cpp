#include "contact/contact_broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace seatsim {

namespace contact_broad_phase {

// Rounding margin of the tests, m: the narrow phase computes the depth in another order of
// operations (differences ~1e-16 m at coordinates ~1 m, and an ellipsoid's support |A R'n| may
// exceed its largest semi-axis by an ulp); 1 nm keeps the candidates a strict superset of the
// pairs with depth > 0.
constexpr double kMargin = 1e-9;

// Surface centres and bounding radii as contiguous columns (x, y, z, r), for the row loops.
struct Columns {
  const double* x;
  const double* y;
  const double* z;
  const double* r;
};

// The centres c_j = p + R o of the ns surfaces from their segments' motions, to columns x, y, z,
// and the box [lo, hi] that holds every bounding sphere (radius r_j). For the tests only: the
// sums may associate otherwise than surface_centre's (a few ulps, well inside kMargin); the exact
// centres are computed for the candidates. With AVX one surface per instruction: the three
// components in four lanes (masked loads: lane 3 reads nothing and is 0).
void surface_centres(const ContactSurface* surfaces, std::size_t ns, const RigidMotion* segments, const double* r,
                     double* __restrict x, double* __restrict y, double* __restrict z, Vec3& lo, Vec3& hi) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
#if defined(__AVX__)
  const __m256i three = _mm256_setr_epi64x(-1, -1, -1, 0);
  __m256d low = _mm256_set1_pd(kInf), high = _mm256_set1_pd(-kInf);
  for (std::size_t j = 0; j < ns; ++j) {
    const ContactSurface& s = surfaces[j];
    const RigidMotion& g = segments[static_cast<std::size_t>(s.segment)];
    const double* rot = g.rotation.data();  // column-major
    __m256d c = _mm256_maskload_pd(g.position.data(), three);
    c = _mm256_add_pd(c, _mm256_mul_pd(_mm256_maskload_pd(rot, three), _mm256_broadcast_sd(&s.offset.x())));
    c = _mm256_add_pd(c, _mm256_mul_pd(_mm256_maskload_pd(rot + 3, three), _mm256_broadcast_sd(&s.offset.y())));
    c = _mm256_add_pd(c, _mm256_mul_pd(_mm256_maskload_pd(rot + 6, three), _mm256_broadcast_sd(&s.offset.z())));
    const __m128d xy = _mm256_castpd256_pd128(c);
    _mm_storel_pd(x + j, xy);
    _mm_storeh_pd(y + j, xy);
    _mm_store_sd(z + j, _mm256_extractf128_pd(c, 1));
    const __m256d rj = _mm256_broadcast_sd(r + j);
    low = _mm256_min_pd(low, _mm256_sub_pd(c, rj));
    high = _mm256_max_pd(high, _mm256_add_pd(c, rj));
  }
  alignas(32) double l[4], h[4];
  _mm256_store_pd(l, low);
  _mm256_store_pd(h, high);
  lo = Vec3(l[0], l[1], l[2]);
  hi = Vec3(h[0], h[1], h[2]);
#else
  lo = Vec3::Constant(kInf);
  hi = Vec3::Constant(-kInf);
  for (std::size_t j = 0; j < ns; ++j) {
    const ContactSurface& s = surfaces[j];
    const RigidMotion& g = segments[static_cast<std::size_t>(s.segment)];
    const Vec3 c = g.position + g.rotation * s.offset;
    x[j] = c.x();
    y[j] = c.y();
    z[j] = c.z();
    const Vec3 rj = Vec3::Constant(r[j]);
    lo = lo.cwiseMin(c - rj);
    hi = hi.cwiseMax(c + rj);
  }
#endif
}

// row[j] = n.c_j - h - r_j: each surface's bounding-sphere clearance from one plane (vectorised:
// the restrict-qualified pointers spare the compiler its aliasing checks). Spheres, not the
// surfaces' world boxes |R| a: in the sled case (3 planes, most surfaces far from all of them)
// the boxes cost more per evaluation (a 3 x 3 product per surface) than the few extra candidates
// they would reject, which the bounding-ellipsoid test (surely_apart) rejects next anyway.
// Both row loops are given the padded column length (padded_surface_count, a multiple of four):
// the compiler's vector loops then leave no scalar tail for the sled's 23 surfaces.
void row_clearances(const Vec3& n, double h, const Columns& c, std::size_t ns, double* __restrict row) {
  const double* __restrict x = c.x;
  const double* __restrict y = c.y;
  const double* __restrict z = c.z;
  const double* __restrict r = c.r;
  const double nx = n.x(), ny = n.y(), nz = n.z();
  for (std::size_t j = 0; j < ns; ++j) row[j] = nx * x[j] + ny * y[j] + nz * z[j] - h - r[j];
}

// row[j] = max(row[j], |u.c_j - hu| - bu - r_j, |v.c_j - hv| - bv - r_j): beyond an edge of the
// rectangle (half-extents bu, bv about the point where u.x = hu, v.x = hv) the sphere cannot touch.
void row_edge_clearances(const Vec3& u, double hu, double bu, const Vec3& v, double hv, double bv, const Columns& c,
                         std::size_t ns, double* __restrict row) {
  const double* __restrict x = c.x;
  const double* __restrict y = c.y;
  const double* __restrict z = c.z;
  const double* __restrict r = c.r;
  const double ux = u.x(), uy = u.y(), uz = u.z(), vx = v.x(), vy = v.y(), vz = v.z();
  for (std::size_t j = 0; j < ns; ++j) {
    const double eu = std::abs(ux * x[j] + uy * y[j] + uz * z[j] - hu) - bu - r[j];
    const double ev = std::abs(vx * x[j] + vy * y[j] + vz * z[j] - hv) - bv - r[j];
    row[j] = std::max(row[j], std::max(eu, ev));
  }
}

// The surfaces with row[j] < 0, ascending, written to near; returns their count. With AVX four
// at a time: one compare and a sign mask per four (most rows have no candidate among them), then
// the set bits; the rest branch-free one by one.
std::size_t compact_candidates(const double* row, std::size_t ns, std::uint32_t* near) {
  std::size_t count = 0;
  std::size_t j = 0;
#if defined(__AVX__)
  const __m256d zero = _mm256_setzero_pd();
  for (; j + 4 <= ns; j += 4) {
    auto mask = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(_mm256_loadu_pd(row + j), zero, _CMP_LT_OQ)));
    for (; mask != 0; mask &= mask - 1)
      near[count++] = static_cast<std::uint32_t>(j + static_cast<std::size_t>(__builtin_ctz(mask)));
  }
#endif
  for (; j < ns; ++j) {
    near[count] = static_cast<std::uint32_t>(j);
    count += row[j] < 0.0 ? 1 : 0;
  }
  return count;
}

}  // namespace contact_broad_phase

std::size_t find_candidate_pairs(const ContactModel& m, ContactState& s, double t, const ContactInputs& in, bool all_planes,
                                 std::uint32_t* list) {
  using namespace contact_broad_phase;
  const std::size_t ns = m.surfaces.size();
  const std::size_t padded = padded_surface_count(ns);  // the row loops' length: no scalar tails
  double* x = s.surface_x.data();
  double* y = s.surface_y.data();
  double* z = s.surface_z.data();
  const double* radius = s.surface_radius.data();
  // Surface centres from the segments' motions, and the box that holds every surface's bounding
  // sphere.
  Vec3 lo, hi;
  surface_centres(m.surfaces.data(), ns, in.segments.data(), radius, x, y, z, lo, hi);
  const Vec3 box_centre = 0.5 * (lo + hi), box_half = 0.5 * (hi - lo);
  const Columns xyzr{x, y, z, radius};
  double* row = s.cell_test.data();

  std::size_t candidates = 0;
  for (std::size_t i = 0; i < m.planes.size(); ++i) {
    const ContactPlane& plane = m.planes[i];
    if (t < plane.active_from && !all_planes) continue;
    // Only the normal and offset for the box test: n = R n_l and n.q = n.o + n_l.q_l (rotation
    // keeps dot products); the full world plane for the planes that pass it.
    const RigidMotion& f = in.frames[static_cast<std::size_t>(plane.frame)];
    const Vec3 n = f.rotation * plane.plane.normal;
    const double h = n.dot(f.position) + s.plane_local_offset[i];
    // The whole occupant clear of the plane: the box's support along -n is |n|.half.
    if (n.dot(box_centre) - h - n.cwiseAbs().dot(box_half) > kMargin) continue;
    // The world plane for the narrow phase (its axes serve the edge test too).
    const Plane& local = plane.plane;
    Plane& w = s.world_planes[i];
    w.point = f.position + f.rotation * local.point;
    w.normal = n;
    w.bounded = local.bounded;
    w.half_u = local.half_u;
    w.half_v = local.half_v;
    if (local.bounded) {
      w.axis_u = f.rotation * local.axis_u;
      w.axis_v = f.rotation * local.axis_v;
    }
    // Per surface: the clearance n.(c - q) - R_bound of its bounding sphere.
    row_clearances(n, h + kMargin, xyzr, padded, row);
    if (local.bounded && !all_planes) {
      // Evaluation only (a commit records the geometry of every crossing pair, beyond the edges
      // too): a bounding sphere wholly beyond an edge, |u.(c - q)| > half_u + R_bound, cannot
      // touch. Kept branch-free as the larger of the three clearances.
      const Vec3& u = w.axis_u;
      const Vec3& v = w.axis_v;
      const double hu = u.dot(f.position) + local.axis_u.dot(local.point);
      const double hv = v.dot(f.position) + local.axis_v.dot(local.point);
      row_edge_clearances(u, hu, local.half_u + kMargin, v, hv, local.half_v + kMargin, xyzr, padded, row);
    }
    // Compaction of the candidate surfaces (most are far from most planes), then their pairs
    // with this plane.
    std::uint32_t* near = s.candidate_surfaces.data();
    const std::size_t count = compact_candidates(row, padded, near);
    const std::uint32_t* begin = s.cell_pair_begin.data() + i * ns;
    for (std::size_t c = 0; c < count; ++c)
      for (std::uint32_t e = begin[near[c]]; e < begin[near[c] + 1]; ++e) list[candidates++] = s.cell_pairs[e];
  }
  return candidates;
}

bool surely_apart(const Plane& w, const RigidMotion& surface, const Vec3& axes2, bool beyond_edges) {
  using contact_broad_phase::kMargin;
  const Vec3 offset = surface.position - w.point;
  // Clear by e > 0 along a unit axis a when e^2 > a'R diag(axes2) R'a, the squared reach along a.
  const auto clear = [&](const Vec3& axis, double e) {
    if (!(e > 0.0)) return false;
    const Vec3 local = surface.rotation.transpose() * axis;
    return e * e > axes2.dot(local.cwiseProduct(local));
  };
  if (clear(w.normal, w.normal.dot(offset) - kMargin)) return true;
  if (!beyond_edges || !w.bounded) return false;
  return clear(w.axis_u, std::abs(w.axis_u.dot(offset)) - w.half_u - kMargin) ||
         clear(w.axis_v, std::abs(w.axis_v.dot(offset)) - w.half_v - kMargin);
}

}  // namespace seatsim
