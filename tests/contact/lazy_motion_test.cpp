// The evaluation's own shortcuts against the computations they replace, bit for bit (the run's
// outputs must not change):
// - the surface motions evaluate_contacts and commit_contacts derive from the segments, only for
//   the surfaces with candidates, against compute_surface_motions (all surfaces, as step.cpp
//   computed them before);
// - commit_contacts skipping the pairs at rest (ContactState::idle) against the same commits
//   processing every pair (idle cleared before each), along moving scenes with contacts that
//   begin, end, cross edges and meet a plane deployed late;
// - the contact hint that lets a pair in contact skip surely_apart: hints all set and all clear
//   against the run's own, same results bit for bit;
// - commit_contacts reusing the evaluation at its inputs against the full commit;
// - the broad phase's padded columns: surface counts 1..9 against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../same_bits.hpp"
#include "contact/contact_forces.hpp"

namespace seatsim {
namespace lazy_motion_test {

using test::same_bits;
bool same_motion(const RigidMotion& a, const RigidMotion& b) {
  return same_bits(a.position, b.position) && same_bits(a.rotation, b.rotation) && same_bits(a.velocity, b.velocity) &&
         same_bits(a.angular_velocity, b.angular_velocity);
}

Mat3 lm_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}
// A pitch with signed zeros (the sled's plane motion): the shortcuts' +0/-0 cases.
Mat3 lm_pitch(double a) {
  Mat3 r;
  r << std::cos(a), 0.0, std::sin(a), -0.0, 1.0, 0.0, -std::sin(a), -0.0, std::cos(a);
  return r;
}

constexpr int kSegments = 3;
const ForceDeflectionCurve kPad{{0.01, 0.03, 0.05}, {500.0, 2000.0, 8000.0}, 0.1};

struct Scene {
  ContactModel model;
  ContactState state;
  std::vector<RigidMotion> segments = std::vector<RigidMotion>(kSegments);
  std::vector<RigidMotion> frames = std::vector<RigidMotion>(2);
  std::vector<SegmentWrench> wrenches = std::vector<SegmentWrench>(kSegments);
  ContactInputs inputs() const { return {segments, frames, {}}; }
};

// ns surfaces on three segments (zero offsets and identity orientations among them), four
// planes: floor (unbounded), a bounded wall on a moving frame, a record-only plane, and a bounded
// plane deployed at t = 0.05 s (an inflatable restraint).
Scene make_scene(std::mt19937& rng, int ns) {
  std::uniform_real_distribution<double> size(0.03, 0.15), pos(-0.2, 0.2);
  Scene s;
  ContactModel& m = s.model;
  m.segment_count = kSegments;
  for (int j = 0; j < ns; ++j) {
    const SurfaceShape shape = j % 3 == 0   ? make_sphere(size(rng))
                               : j % 3 == 1 ? make_ellipsoid(size(rng), size(rng), size(rng))
                                            : make_cylinder(size(rng), size(rng));
    const Vec3 offset = j % 4 == 0 ? Vec3::Zero() : Vec3(pos(rng), pos(rng), pos(rng));
    const Mat3 orientation = j % 2 == 0 ? Mat3::Identity() : lm_rotation(rng);
    add_surface(m, "s", shape, j % kSegments, offset, orientation);
  }
  Plane floor;  // z = -0.3, facing up
  floor.point = Vec3(0.0, 0.0, -0.3);
  add_plane(m, "floor", floor, 0);
  Plane wall;  // x = 0.3 facing -x, 0.5 x 0.3 m
  wall.point = Vec3(0.3, 0.0, 0.0);
  wall.normal = -Vec3::UnitX();
  wall.bounded = true;
  wall.axis_u = Vec3::UnitY();
  wall.axis_v = Vec3::UnitZ();
  wall.half_u = 0.25;
  wall.half_v = 0.15;
  add_plane(m, "wall", wall, 1);
  Plane cabin;  // y = 0.25 facing -y
  cabin.point = Vec3(0.0, 0.25, 0.0);
  cabin.normal = -Vec3::UnitY();
  const int cabin_plane = add_plane(m, "cabin", cabin, 0);
  Plane bag = wall;  // x = 0.2, deployed late
  bag.point = Vec3(0.2, 0.0, 0.1);
  add_plane(m, "bag", bag, 0, 0.05);
  for (int i = 0; i < static_cast<int>(m.planes.size()); ++i) {
    if (i == cabin_plane) continue;
    for (int j = 0; j < ns; ++j) {
      ContactPair pair;
      pair.surface = j;
      pair.plane = i;
      pair.curve = kPad;
      pair.friction.coefficient = 0.3;
      add_pair(m, pair);
    }
  }
  add_record_only_pairs(m, cabin_plane);
  check_contact_model(m);
  s.state = make_contact_state(m);
  return s;
}

// The segments swing through the planes: smooth in t, so contacts load, unload and separate.
void pose_at(Scene& s, double t, const std::vector<double>& phase) {
  for (int g = 0; g < kSegments; ++g) {
    const double a = phase[static_cast<std::size_t>(g)];
    RigidMotion& seg = s.segments[static_cast<std::size_t>(g)];
    const double w = 30.0 + 10.0 * g;
    seg.position = Vec3(0.15 * std::sin(w * t + a), 0.1 * std::cos(w * t + 2 * a), -0.1 + 0.15 * std::sin(w * t + 3 * a));
    seg.velocity = Vec3(0.15 * w * std::cos(w * t + a), -0.1 * w * std::sin(w * t + 2 * a), 0.15 * w * std::cos(w * t + 3 * a));
    seg.rotation = g == 0 ? lm_pitch(3.0 * t + a) : Mat3(Eigen::AngleAxisd(4.0 * t + a, Vec3(1.0, a, 0.5).normalized()));
    seg.angular_velocity = Vec3(0.0, 3.0, 0.0);
  }
  s.frames[1].position = Vec3(0.02 * std::sin(50.0 * t), 0.0, 0.0);
  s.frames[1].velocity = Vec3(std::cos(50.0 * t), 0.0, 0.0);
}

bool same_state(const ContactState& a, const ContactState& b) {
  if (a.side != b.side || a.open_event != b.open_event || a.deployed_behind != b.deployed_behind ||
      a.events.size() != b.events.size() || a.dropped_events != b.dropped_events ||
      a.plane_was_active != b.plane_was_active)
    return false;
  for (std::size_t k = 0; k < a.elements.size(); ++k) {
    const ForceDeflectionState &x = a.elements[k], &y = b.elements[k];
    if (x.branch != y.branch || !same_bits(x.deflection, y.deflection) || !same_bits(x.max_deflection, y.max_deflection) ||
        !same_bits(x.unload_deflection, y.unload_deflection) || !same_bits(x.unload_force, y.unload_force) ||
        !same_bits(x.reload_deflection, y.reload_deflection) || !same_bits(x.reload_force, y.reload_force) ||
        !same_bits(x.curve_deflection, y.curve_deflection) || !same_bits(x.curve_force, y.curve_force) ||
        !same_bits(x.turn_force, y.turn_force))
      return false;
  }
  for (std::size_t e = 0; e < a.events.size(); ++e) {
    const ContactEvent &x = a.events[e], &y = b.events[e];
    if (x.surface != y.surface || x.plane != y.plane || !same_bits(x.start_time, y.start_time) ||
        !same_bits(x.end_time, y.end_time) || !same_bits(x.impact_velocity, y.impact_velocity) ||
        !same_bits(x.impact_point, y.impact_point) || !same_bits(x.peak_force, y.peak_force) ||
        !same_bits(x.peak_penetration, y.peak_penetration))
      return false;
  }
  return true;
}

}  // namespace lazy_motion_test

TEST(LazyMotion, SurfaceMotionsOfTheEvaluationEqualTheFullOnesBitForBit) {
  using namespace lazy_motion_test;
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(0.0, 6.3);
  long compared = 0;
  for (int scene = 0; scene < 10; ++scene) {
    Scene s = make_scene(rng, 5 + 2 * scene);
    std::vector<RigidMotion> full(s.model.surfaces.size());
    const std::vector<double> phase = {u(rng), u(rng), u(rng)};
    for (int step = 0; step < 100; ++step) {
      const double t = 1e-3 * step;
      pose_at(s, t, phase);
      compute_surface_motions(s.model, s.segments, full);
      for (int pass = 0; pass < 2; ++pass) {
        if (pass == 0) evaluate_contacts(s.model, s.state, t, s.inputs(), s.wrenches);
        else commit_contacts(s.model, s.state, t, s.inputs());
        for (std::size_t j = 0; j < full.size(); ++j) {
          if (!s.state.surface_ready[j]) continue;
          ASSERT_TRUE(same_motion(s.state.surface_motion[j], full[j])) << "scene " << scene << " step " << step << " surface " << j;
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 3000);
}

TEST(LazyMotion, CommitSkippingPairsAtRestEqualsCommittingEveryPair) {
  using namespace lazy_motion_test;
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(0.0, 6.3);
  long skipped = 0, events = 0, behind = 0;
  for (int scene = 0; scene < 12; ++scene) {
    Scene s = make_scene(rng, 4 + scene);
    ContactState every = s.state;  // committed with idle cleared: every pair processed
    const std::vector<double> phase = {u(rng), u(rng), u(rng)};
    for (int step = 0; step < 200; ++step) {
      const double t = 1e-3 * step;
      pose_at(s, t, phase);
      for (std::size_t k = 0; k < s.state.idle.size(); ++k) skipped += s.state.idle[k];
      commit_contacts(s.model, s.state, t, s.inputs());
      std::fill(every.idle.begin(), every.idle.end(), std::uint8_t{0});
      commit_contacts(s.model, every, t, s.inputs());
      ASSERT_TRUE(same_state(s.state, every)) << "scene " << scene << " step " << step;
      for (const PairSide side : s.state.side) behind += side == PairSide::behind ? 1 : 0;
      // Every pair committed clear of its plane is at rest (what committing it does), and the
      // pairs marked at rest are those.
      for (std::size_t k = 0; k < s.state.idle.size(); ++k) {
        ASSERT_EQ(s.state.idle[k], s.state.geometry[k] == 0 ? 1 : 0) << "scene " << scene << " step " << step << " pair " << k;
        if (s.state.geometry[k] != 0) continue;
        const ForceDeflectionState& e = s.state.elements[k];
        ASSERT_TRUE(s.state.side[k] == PairSide::front && s.state.open_event[k] == -1 && e.branch == FdBranch::loading &&
                    same_bits(e.deflection, 0.0) && same_bits(e.curve_deflection, 0.0) && same_bits(e.curve_force, 0.0) &&
                    same_bits(e.turn_force, 0.0))
            << "scene " << scene << " step " << step << " pair " << k;
      }
    }
    events += static_cast<long>(s.state.events.size());
  }
  // The scenes exercise the skip, contacts and the behind side (not a test that cannot fail).
  EXPECT_GT(skipped, 10000);
  EXPECT_GT(events, 100);
  EXPECT_GT(behind, 100);
}

// commit_contacts told that the last evaluation was at its inputs (`evaluated`, what accept_step
// vouches) measures only the pairs that evaluation did not: the planes not yet deployed and the
// pairs beyond an edge. Against the full commit after the same evaluation: the same committed
// state, geometry and touching pairs bit for bit, along scenes whose pairs cross the edges of the
// wall and the late bag, and meet the bag before it deploys.
TEST(LazyMotion, CommitReusingTheEvaluationEqualsTheFullCommit) {
  using namespace lazy_motion_test;
  std::mt19937 rng(59);
  std::uniform_real_distribution<double> u(0.0, 6.3);
  long beyond_edge = 0, undeployed = 0, touching = 0;
  for (int scene = 0; scene < 10; ++scene) {
    Scene s = make_scene(rng, 5 + scene);
    ContactState full = s.state;
    const std::vector<double> phase = {u(rng), u(rng), u(rng)};
    std::vector<SegmentWrench> w(kSegments);
    for (int step = 0; step < 150; ++step) {
      const double t = 1e-3 * step;
      pose_at(s, t, phase);
      evaluate_contacts(s.model, s.state, t, s.inputs(), s.wrenches);
      evaluate_contacts(s.model, full, t, s.inputs(), w);
      commit_contacts(s.model, s.state, t, s.inputs(), true);
      commit_contacts(s.model, full, t, s.inputs(), false);
      ASSERT_TRUE(same_state(s.state, full)) << "scene " << scene << " step " << step;
      ASSERT_EQ(s.state.geometry, full.geometry) << "scene " << scene << " step " << step;
      ASSERT_EQ(s.state.contact_hint, full.contact_hint) << "scene " << scene << " step " << step;
      ASSERT_EQ(s.state.touching_count, full.touching_count);
      for (std::size_t i = 0; i < full.touching_count; ++i) ASSERT_EQ(s.state.touching[i], full.touching[i]);
      for (std::size_t k = 0; k < full.geometry.size(); ++k) {
        const bool bag = s.model.pairs[k].plane == 3;  // make_scene: floor, wall, cabin, bag
        beyond_edge += full.geometry[k] == 1;           // kOutsideBounds
        undeployed += bag && t < 0.05 && full.geometry[k] != 0;
      }
      touching += static_cast<long>(full.touching_count);
    }
  }
  // The commit's own measurements are exercised (not a test that cannot fail).
  EXPECT_GT(beyond_edge, 100);
  EXPECT_GT(undeployed, 50);
  EXPECT_GT(touching, 1000);
}

TEST(LazyMotion, ContactHintsChangeNoResult) {
  using namespace lazy_motion_test;
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> u(0.0, 6.3);
  long touching = 0;
  for (int scene = 0; scene < 8; ++scene) {
    Scene s = make_scene(rng, 6 + scene);
    const std::vector<double> phase = {u(rng), u(rng), u(rng)};
    for (int step = 0; step < 150; ++step) {
      const double t = 1e-3 * step;
      pose_at(s, t, phase);
      for (std::uint8_t hint : {std::uint8_t{0}, std::uint8_t{1}}) {
        ContactState forced = s.state;
        std::fill(forced.contact_hint.begin(), forced.contact_hint.end(), hint);
        std::vector<SegmentWrench> w(kSegments);
        evaluate_contacts(s.model, forced, t, s.inputs(), w);
        evaluate_contacts(s.model, s.state, t, s.inputs(), s.wrenches);
        ASSERT_EQ(forced.touching_count, s.state.touching_count);
        for (std::size_t i = 0; i < s.state.touching_count; ++i) {
          const std::size_t k = s.state.touching[i];
          ASSERT_EQ(forced.touching[i], k);
          const PairResult &a = forced.results[k], &b = s.state.results[k];
          ASSERT_TRUE(same_bits(a.penetration, b.penetration) && same_bits(a.rate, b.rate) &&
                      same_bits(a.normal_force, b.normal_force) && same_bits(a.friction_force, b.friction_force) &&
                      same_bits(a.application_point, b.application_point) && same_bits(a.contact_point, b.contact_point))
              << "scene " << scene << " step " << step << " pair " << k;
        }
        for (int g = 0; g < kSegments; ++g)
          ASSERT_TRUE(same_bits(w[g].force, s.wrenches[g].force) && same_bits(w[g].moment, s.wrenches[g].moment));
        touching += static_cast<long>(s.state.touching_count);
      }
      commit_contacts(s.model, s.state, t, s.inputs());
    }
  }
  EXPECT_GT(touching, 1000);
}

TEST(LazyMotion, PaddedColumnsKeepEveryContactForAnySurfaceCount) {
  // Surface counts 1..9 (padded to 4, 8, 12): the in-contact pairs against brute force
  // (compute_plane_penetration, every pair one by one, fresh state).
  using namespace lazy_motion_test;
  std::mt19937 rng(47);
  std::uniform_real_distribution<double> u(0.0, 6.3);
  int contacts = 0;
  for (int ns = 1; ns <= 9; ++ns)
    for (int trial = 0; trial < 10; ++trial) {
      Scene s = make_scene(rng, ns);
      const std::vector<double> phase = {u(rng), u(rng), u(rng)};
      pose_at(s, 0.06, phase);
      std::vector<RigidMotion> full(s.model.surfaces.size());
      compute_surface_motions(s.model, s.segments, full);
      evaluate_contacts(s.model, s.state, 0.06, s.inputs(), s.wrenches);
      for (std::size_t k = 0; k < s.model.pairs.size(); ++k) {
        const ContactPair& p = s.model.pairs[k];
        const ContactPlane& plane = s.model.planes[static_cast<std::size_t>(p.plane)];
        const RigidMotion& frame = s.frames[static_cast<std::size_t>(plane.frame)];
        const PlanePenetration r = compute_plane_penetration(s.model.surfaces[static_cast<std::size_t>(p.surface)].shape,
                                                             full[static_cast<std::size_t>(p.surface)],
                                                             to_world(plane.plane, frame), frame);
        const bool expected = r.depth > 0.0 && r.inside_bounds;
        ASSERT_EQ(s.state.results[k].in_contact, expected) << "ns " << ns << " trial " << trial << " pair " << k;
        contacts += expected ? 1 : 0;
      }
    }
  EXPECT_GT(contacts, 50);
}

}  // namespace seatsim
