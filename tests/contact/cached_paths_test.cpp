// The shortcuts of the per-evaluation contact work against the plain computations they replace,
// bit for bit (the run's outputs must not change):
// - compute_surface_motions for identity-oriented, zero-offset surfaces against the plain
//   Eigen products p + R o and R O (rotations with +0 and -0 entries, random rotations);
// - static_force from the constants commit_deflection caches (curve_force, turn_force) against
//   the same Fig. 4 element evaluated from the committed state alone (the formulas as they were
//   before the cache, copied here), along random deflection histories through every branch.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "../same_bits.hpp"
#include "contact/contact_forces.hpp"
#include "contact/force_deflection.hpp"
#include "random_histories.hpp"

namespace seatsim {
namespace cached_paths_test {

using test::same_bits;

Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}
// Rotations with exact zeros of both signs: about one axis (the sled's plane motion), signs
// flipped entry by entry, and the identity with -0 entries.
std::vector<Mat3> zero_entry_rotations(std::mt19937& rng) {
  std::vector<Mat3> out;
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  for (int k = 0; k < 40; ++k) {
    const double a = angle(rng);
    const double c = std::cos(a), s = std::sin(a);
    Mat3 ry;
    ry << c, 0.0, s, -0.0, 1.0, 0.0, -s, -0.0, c;  // pitch with signed zeros
    Mat3 rx;
    rx << 1.0, -0.0, -0.0, 0.0, c, -s, -0.0, s, c;
    out.push_back(ry);
    out.push_back(rx);
    out.push_back(-ry);  // every zero becomes -0 or +0 in turn
  }
  Mat3 id = Mat3::Identity();
  out.push_back(id);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) id(i, j) = -0.0;
  out.push_back(id);
  out.push_back(-id);
  return out;
}

}  // namespace cached_paths_test

TEST(CachedPaths, SurfaceMotionsMatchThePlainProductsBitForBit) {
  using namespace cached_paths_test;
  std::mt19937 rng(8);
  ContactModel m;
  m.segment_count = 1;
  // Identity + zero offset (the built-in occupants' head, chest, arms), identity + offset,
  // a rotated surface, and offsets/orientations with -0 entries (not taken as exact zeros).
  add_surface(m, "a", make_sphere(0.05), 0);
  add_surface(m, "b", make_ellipsoid(0.1, 0.2, 0.3), 0, Vec3(0.01, -0.2, 0.3));
  add_surface(m, "c", make_cylinder(0.05, 0.1), 0, Vec3(0.0, 0.1, 0.0), random_rotation(rng));
  add_surface(m, "d", make_sphere(0.05), 0, Vec3(-0.0, 0.0, -0.0));
  Mat3 odd = Mat3::Identity();
  odd(0, 1) = -0.0;
  add_surface(m, "e", make_sphere(0.05), 0, Vec3::Zero(), odd);
  ASSERT_TRUE(m.surfaces[0].identity_orientation && m.surfaces[0].zero_offset);
  ASSERT_TRUE(m.surfaces[1].identity_orientation && !m.surfaces[1].zero_offset);
  ASSERT_FALSE(m.surfaces[2].identity_orientation);
  ASSERT_FALSE(m.surfaces[3].zero_offset);
  ASSERT_FALSE(m.surfaces[4].identity_orientation);
  check_contact_model(m);

  std::vector<Mat3> rotations = zero_entry_rotations(rng);
  for (int k = 0; k < 200; ++k) rotations.push_back(random_rotation(rng));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<RigidMotion, 1> seg{};
  std::array<RigidMotion, 5> out{};
  int checked = 0;
  for (const Mat3& r : rotations)
    for (const Vec3& p : {Vec3(u(rng), u(rng), u(rng)), Vec3(0.0, -0.0, 0.5), Vec3(-0.0, 0.0, -0.0)}) {
      seg[0].position = p;
      seg[0].rotation = r;
      seg[0].velocity = Vec3(u(rng), 0.0, -0.0);
      seg[0].angular_velocity = Vec3(u(rng), u(rng), u(rng));
      compute_surface_motions(m, seg, out);
      for (std::size_t i = 0; i < m.surfaces.size(); ++i) {
        const ContactSurface& s = m.surfaces[i];
        // The plain computation (independent of the shortcuts' flags).
        const Vec3 position = p + r * s.offset;
        const Mat3 rotation = r * s.orientation;
        const Vec3 velocity = seg[0].velocity + seg[0].angular_velocity.cross(position - p);
        EXPECT_TRUE(same_bits(out[i].position, position)) << "surface " << i;
        EXPECT_TRUE(same_bits(out[i].rotation, rotation)) << "surface " << i << "\n" << r;
        EXPECT_TRUE(same_bits(out[i].velocity, velocity)) << "surface " << i;
        EXPECT_TRUE(same_bits(out[i].angular_velocity, seg[0].angular_velocity));
        ++checked;
      }
    }
  EXPECT_GT(checked, 1000);
}

TEST(CachedPaths, StaleDerivedSurfaceFlagsAreRejected) {
  ContactModel m;
  m.segment_count = 1;
  add_surface(m, "a", make_sphere(0.05), 0);
  m.surfaces[0].offset = Vec3(0.1, 0.0, 0.0);  // changed after add_surface: zero_offset is stale
  EXPECT_THROW(check_contact_model(m), std::invalid_argument);
}

namespace cached_paths_test {

// The Fig. 4 element computed from the committed state alone, as static_force did before the
// cached constants (force_deflection.cpp, same operations in the same order).
double ref_unloading(const ForceDeflectionCurve& c, double du, double fu, double d) {
  if (d <= 0.0 || du <= 0.0) return 0.0;
  const double r = d / du;
  const double r2 = r * r;
  return std::min(fu * r2 * r2, loading_force(c, d));
}
double ref_reloading(const ForceDeflectionCurve& c, const ForceDeflectionState& s, double d) {
  const double dc = s.curve_deflection;
  if (d >= dc || dc <= s.reload_deflection) return loading_force(c, d);
  const double fc = loading_force(c, dc);
  const double line = s.reload_force + (fc - s.reload_force) * (d - s.reload_deflection) / (dc - s.reload_deflection);
  return std::min(std::max(line, 0.0), loading_force(c, d));
}
double ref_static(const ForceDeflectionCurve& c, const ForceDeflectionState& s, double d) {
  if (d <= 0.0) return 0.0;
  const bool decreasing = d < s.deflection;
  switch (s.branch) {
    case FdBranch::loading:
      if (decreasing && s.deflection > c.deflection[1])
        return ref_unloading(c, s.deflection, loading_force(c, s.deflection), d);
      return loading_force(c, d);
    case FdBranch::unloading:
      if (decreasing || d == s.deflection) return ref_unloading(c, s.unload_deflection, s.unload_force, d);
      {
        ForceDeflectionState r = s;
        r.reload_deflection = s.deflection;
        r.reload_force = ref_unloading(c, s.unload_deflection, s.unload_force, s.deflection);
        return ref_reloading(c, r, d);
      }
    case FdBranch::reloading:
      if (decreasing) return ref_unloading(c, s.deflection, ref_reloading(c, s, s.deflection), d);
      return ref_reloading(c, s, d);
  }
  return 0.0;
}

}  // namespace cached_paths_test

TEST(CachedPaths, StaticForceFromCachedConstantsMatchesTheCommittedStateBitForBit) {
  using namespace cached_paths_test;
  const std::array<ForceDeflectionCurve, 3> curves = {
      ForceDeflectionCurve{{0.010, 0.050, 0.065}, {200.0, 1200.0, 10000.0}, 0.1},  // convex cushion
      ForceDeflectionCurve{{0.01, 0.02, 0.04}, {1000.0, 1500.0, 2000.0}, 0.0},     // concave pad
      ForceDeflectionCurve{{0.002, 0.005, 0.010}, {200.0, 1000.0, 10000.0}, 0.0}};  // floor
  std::mt19937 rate_rng(89);
  int checked = 0;
  const auto branch_seen = test::for_random_histories(
      curves, 88, [&](const ForceDeflectionCurve& c, const ForceDeflectionState& s, double d, const auto& probe) {
        const double span = 1.3 * c.deflection[2];
        std::uniform_real_distribution<double> rate_dist(-7.5 * span, 7.5 * span);  // 50 x the history's steps
        // Trial deflections about the committed one: below, equal, above, and random.
        for (double x : {d, 0.999 * d, 1.001 * d, d - 1e-6, d + 1e-6, probe(), probe()}) {
          const double got = static_force(c, s, x), want = ref_static(c, s, x);
          ASSERT_TRUE(same_bits(got, want)) << "branch " << static_cast<int>(s.branch) << " at " << x << ": " << got
                                            << " vs " << want;
          const double rate = rate_dist(rate_rng);
          ASSERT_TRUE(same_bits(contact_force(c, s, x, rate), std::max(0.0, want * (1.0 + c.rate_coefficient * rate))));
          ++checked;
        }
      });
  EXPECT_GT(checked, 50000);
  for (int n : branch_seen) EXPECT_GT(n, 100);  // every branch exercised
}

}  // namespace seatsim
