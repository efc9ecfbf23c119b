// The broad phase of the all-pairs evaluation (contact_broad_phase) must never drop a pair that
// touches. Checked against a second method: every pair evaluated one by one with
// compute_plane_penetration on random scenes (ellipsoids, spheres and cylinders in random poses;
// bounded and unbounded planes on rotated, moving frames, some far from the occupant so that
// whole planes are culled), for both evaluate_contacts and commit_contacts; and the bounding
// ellipsoid of each shape against the exact support function.
#include "contact/contact_broad_phase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "contact/contact_forces.hpp"

namespace seatsim {
namespace broad_phase_test {

Mat3 bp_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}
Vec3 bp_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}
// Support of the bounding ellipsoid along unit d: sqrt(d' R diag(w) R' d).
double form_support(const Vec3& w, const Mat3& r, const Vec3& d) {
  const Vec3 l = r.transpose() * d;
  return std::sqrt(w.dot(l.cwiseProduct(l)));
}

constexpr int kSurfaces = 12;
constexpr int kPlanes = 6;
constexpr int kSegments = 3;
const ForceDeflectionCurve kPad{{0.01, 0.03, 0.05}, {500.0, 2000.0, 8000.0}, 0.1};

struct Scene {
  ContactModel model;
  ContactState state;
  std::array<RigidMotion, kSegments> segments{};
  std::array<RigidMotion, kSurfaces> surfaces{};
  std::array<RigidMotion, 2> frames{};
  std::array<SegmentWrench, kSegments> wrenches{};
  ContactInputs inputs() const { return {segments, frames, {}}; }
};

// Random surfaces on three segments, six planes (half of them bounded; planes 4 and 5 often far
// from every surface), all surface x plane pairs with force (two planes record-only).
Scene make_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> size(0.03, 0.25), pos(-0.3, 0.3), far(-2.0, 2.0), half(0.05, 0.4);
  Scene s;
  ContactModel& m = s.model;
  m.segment_count = kSegments;
  for (int j = 0; j < kSurfaces; ++j) {
    const SurfaceShape shape = j % 3 == 0   ? make_sphere(size(rng))
                               : j % 3 == 1 ? make_ellipsoid(size(rng), size(rng), size(rng))
                                            : make_cylinder(size(rng), size(rng));
    add_surface(m, "s", shape, j % kSegments, Vec3(pos(rng), pos(rng), pos(rng)), bp_rotation(rng));
  }
  for (int i = 0; i < kPlanes; ++i) {
    Plane p;
    p.normal = bp_unit(rng);
    p.point = i < 4 ? Vec3(pos(rng), pos(rng), pos(rng)) : Vec3(far(rng), far(rng), far(rng));
    if (i % 2 == 0) {
      p.bounded = true;
      p.axis_u = p.normal.unitOrthogonal();
      p.axis_v = p.normal.cross(p.axis_u);
      p.half_u = half(rng);
      p.half_v = half(rng);
    }
    add_plane(m, "p", p, i % 2);
  }
  for (int i = 0; i < kPlanes; ++i)
    for (int j = 0; j < kSurfaces; ++j) {
      ContactPair pair;
      pair.surface = j;
      pair.plane = i;
      pair.curve = kPad;
      pair.friction.coefficient = 0.3;
      pair.record_only = i >= 4;
      add_pair(m, pair);
    }
  check_contact_model(m);
  s.state = make_contact_state(m);
  return s;
}

void random_pose(Scene& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-0.3, 0.3), vel(-3.0, 3.0);
  for (RigidMotion& g : s.segments) {
    g.position = Vec3(pos(rng), pos(rng), pos(rng));
    g.rotation = bp_rotation(rng);
    g.velocity = Vec3(vel(rng), vel(rng), vel(rng));
    g.angular_velocity = Vec3(vel(rng), vel(rng), vel(rng));
  }
  s.frames[1].position = Vec3(pos(rng), pos(rng), pos(rng));
  s.frames[1].rotation = bp_rotation(rng);
  s.frames[1].velocity = Vec3(vel(rng), 0.0, 0.0);
  compute_surface_motions(s.model, s.segments, s.surfaces);
}

// Brute force, pair by pair: the surface crosses the plane (depth > 0) and, if so, within bounds.
struct Expected {
  bool crossing = false;
  bool inside = false;
  double depth = 0.0;
};
Expected brute_force(const Scene& s, std::size_t k) {
  const ContactPair& p = s.model.pairs[k];
  const ContactPlane& plane = s.model.planes[static_cast<std::size_t>(p.plane)];
  const RigidMotion& frame = s.frames[static_cast<std::size_t>(plane.frame)];
  const PlanePenetration r = compute_plane_penetration(s.model.surfaces[static_cast<std::size_t>(p.surface)].shape,
                                                       s.surfaces[static_cast<std::size_t>(p.surface)],
                                                       to_world(plane.plane, frame), frame);
  return {r.depth > 0.0, r.inside_bounds, r.depth};
}

}  // namespace broad_phase_test

TEST(BroadPhase, BoundingEllipsoidHoldsEachShape) {
  // Independent answer: support_distance, the exact support function of each shape. The form is
  // exact for ellipsoids and spheres and an upper bound (at most sqrt 2 too large) for cylinders.
  std::mt19937 rng(7);
  const std::array<SurfaceShape, 4> shapes = {make_ellipsoid(0.24, 0.08, 0.05), make_sphere(0.045),
                                              make_cylinder(0.055, 0.06), make_cylinder(0.2, 0.01)};
  for (const SurfaceShape& shape : shapes) {
    const Vec3 w = bounding_ellipsoid_axes2(shape);
    for (int trial = 0; trial < 500; ++trial) {
      const Mat3 r = broad_phase_test::bp_rotation(rng);
      const Vec3 d = broad_phase_test::bp_unit(rng);
      const double exact = support_distance(shape, r, d);
      const double bound = broad_phase_test::form_support(w, r, d);
      EXPECT_GE(bound, exact - 1e-15);
      if (shape.kind != SurfaceKind::cylinder) {
        EXPECT_NEAR(bound, exact, 1e-14);
      } else {
        EXPECT_LE(bound, std::sqrt(2.0) * exact + 1e-15);
      }
    }
  }
  // The cylinder's rim corner (r, 0, L) lies on its bounding ellipsoid: r^2/2r^2 + L^2/2L^2 = 1.
  const SurfaceShape c = make_cylinder(0.05, 0.12);
  const Vec3 w = bounding_ellipsoid_axes2(c);
  EXPECT_NEAR(0.05 * 0.05 / w.x() + 0.12 * 0.12 / w.z(), 1.0, 1e-15);
}

TEST(BroadPhase, EvaluationFindsEveryPairThatBruteForceFinds) {
  std::mt19937 rng(2024);
  int contacts = 0, crossings_outside = 0;
  for (int scene = 0; scene < 20; ++scene) {
    broad_phase_test::Scene s = broad_phase_test::make_scene(rng);
    for (int pose = 0; pose < 50; ++pose) {
      broad_phase_test::random_pose(s, rng);
      evaluate_contacts(s.model, s.state, 0.0, s.inputs(), s.wrenches);
      std::vector<std::uint32_t> touching;
      for (std::size_t k = 0; k < s.model.pairs.size(); ++k) {
        const broad_phase_test::Expected e = broad_phase_test::brute_force(s, k);
        const bool expected = e.crossing && e.inside;  // fresh state: every pair in front
        ASSERT_EQ(s.state.results[k].in_contact, expected) << "scene " << scene << " pose " << pose << " pair " << k;
        if (expected) {
          EXPECT_NEAR(s.state.results[k].penetration, e.depth, 1e-12);
          touching.push_back(static_cast<std::uint32_t>(k));
        }
        contacts += expected ? 1 : 0;
        crossings_outside += e.crossing && !e.inside ? 1 : 0;
      }
      // The touching list: exactly the pairs in contact, ascending (the order forces are summed in).
      ASSERT_EQ(s.state.touching_count, touching.size());
      EXPECT_TRUE(std::equal(touching.begin(), touching.end(), s.state.touching.begin()));
    }
  }
  // The scenes exercise both outcomes (not a test that cannot fail by having no contacts).
  EXPECT_GT(contacts, 500);
  EXPECT_GT(crossings_outside, 500);
}

TEST(BroadPhase, CommitRecordsTheSideOfEveryCrossingPair) {
  // A commit from a fresh state: a crossing within the bounds engages, a crossing beyond an edge
  // is behind, a pair clear of the plane stays in front. Brute force decides which.
  std::mt19937 rng(99);
  for (int scene = 0; scene < 10; ++scene) {
    broad_phase_test::Scene s = broad_phase_test::make_scene(rng);
    for (int pose = 0; pose < 20; ++pose) {
      broad_phase_test::random_pose(s, rng);
      s.state = make_contact_state(s.model);
      commit_contacts(s.model, s.state, 0.0, s.inputs());
      for (std::size_t k = 0; k < s.model.pairs.size(); ++k) {
        const broad_phase_test::Expected e = broad_phase_test::brute_force(s, k);
        const PairSide expected = !e.crossing ? PairSide::front : e.inside ? PairSide::engaged : PairSide::behind;
        ASSERT_EQ(s.state.side[k], expected) << "scene " << scene << " pose " << pose << " pair " << k;
      }
    }
  }
}

TEST(BroadPhase, GrazingContactsAreFound) {
  // An elongated ellipsoid in a random pose, its lowest point 1 nm below a plane (and, for a
  // bounded plane, 1 nm inside or outside its edge): the exact support h(-n) of
  // support_distance places it. The broad phase must keep it, and the bounds decide.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    ContactModel m;
    m.segment_count = 1;
    const SurfaceShape shape = make_ellipsoid(0.3, 0.05, 0.02);
    add_surface(m, "rod", shape, 0, Vec3::Zero(), broad_phase_test::bp_rotation(rng));
    Plane p;
    p.normal = Vec3::UnitZ();
    p.bounded = true;
    p.axis_u = Vec3::UnitX();
    p.axis_v = Vec3::UnitY();
    p.half_u = 1.0;
    p.half_v = 1.0;
    add_plane(m, "floor", p);
    ContactPair pair;
    pair.surface = 0;
    pair.plane = 0;
    pair.curve = broad_phase_test::kPad;
    add_pair(m, pair);
    ContactState state = make_contact_state(m);
    std::array<RigidMotion, 1> segments{};
    segments[0].rotation = broad_phase_test::bp_rotation(rng);
    std::array<RigidMotion, 1> surfaces{};
    compute_surface_motions(m, segments, surfaces);
    // Lift the segment so the lowest point is 1 nm below z = 0, then slide it so the deepest point
    // is 1 nm inside (even trials) or outside (odd) the edge u = half_u.
    const Vec3 low = support_point(shape, surfaces[0].rotation, surfaces[0].position, -Vec3::UnitZ());
    const bool inside = trial % 2 == 0;
    segments[0].position = Vec3(1.0 - low.x() + (inside ? -1e-9 : 1e-9), -low.y(), -low.z() - 1e-9);
    compute_surface_motions(m, segments, surfaces);
    std::array<RigidMotion, 1> frames{};
    std::array<SegmentWrench, 1> wrenches{};
    evaluate_contacts(m, state, 0.0, {segments, frames, {}}, wrenches);
    ASSERT_EQ(state.results[0].in_contact, inside) << "trial " << trial;
    if (inside) {
      EXPECT_NEAR(state.results[0].penetration, 1e-9, 1e-12);
    }
  }
}

TEST(BroadPhase, CompactionKeepsExactlyTheNegativeEntries) {
  // Independent answer: a plain filter over the row. Lengths 0..70 (the vector part and every
  // tail length), entries negative, zero of both signs, positive and NaN.
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> kind(0, 5);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  for (std::size_t ns = 0; ns <= 70; ++ns)
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> row(ns);
      for (double& x : row) {
        const int k = kind(rng);
        x = k == 0 ? -value(rng) : k == 1 ? 0.0 : k == 2 ? -0.0 : k == 3 ? std::nan("") : k == 4 ? -1e-300 : value(rng);
      }
      std::vector<std::uint32_t> want;
      for (std::size_t j = 0; j < ns; ++j)
        if (row[j] < 0.0) want.push_back(static_cast<std::uint32_t>(j));
      std::vector<std::uint32_t> got(ns + 1, 0xffffffffu);
      const std::size_t count = contact_broad_phase::compact_candidates(row.data(), ns, got.data());
      got.resize(count);
      EXPECT_EQ(got, want) << "ns " << ns;
    }
}

}  // namespace seatsim
