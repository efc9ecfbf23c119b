// same_restraint_state (restraint_system.hpp): bit-for-bit equality of restraint states, the test a
// fit loop uses to stop at a fixed point.
#include "restraint/restraint_system.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "test_support.hpp"

namespace seatsim {
namespace restraint_state_identity_test {

// A state with every field set to something other than its default.
RestraintState busy_state() {
  RestraintState s;
  for (int i = 0; i < kBeltSectionCount; ++i) {
    BeltSectionState& ss = s.sections[i];
    ss.contact = Vec3(0.1 + i, 0.2, 0.3);
    ss.contact_origin = Vec3(0.4, 0.5 + i, 0.6);
    ss.split = 0.7 + i;
    for (ForceDeflectionState* w : {&ss.webbing[0], &ss.webbing[1], &ss.reel.spool}) {
      w->max_deflection = 0.01;
      w->unload_deflection = 0.02;
      w->unload_force = 30.0;
      w->reload_deflection = 0.015;
      w->reload_force = 20.0;
      w->deflection = 0.012;
      w->branch = FdBranch::reloading;
      w->curve_deflection = 0.02;
      w->curve_force = 31.0;
      w->turn_force = 25.0;
    }
    ss.reel.locked = true;
    ss.reel.lock_time = 0.01;
    ss.reel.payout = 0.02;
    ss.reel.payout_at_lock = 0.015;
    ss.reel.last_rate = 1.5;
  }
  s.buckle_position = Vec3(0.1, 0.0, -0.2);
  s.buckle_on_pelvis = true;
  s.buckle_on_pelvis_at = Vec3(0.12, 0.0, -0.01);
  s.buckle_origin = Vec3(0.11, 0.001, -0.01);
  s.buckle_slide = Vec3(0.01, -0.001, 0.0);
  s.submarining.occurred = true;
  s.submarining.time = 0.08;
  s.submarining.margin_at_onset = 0.001;
  s.submarining.max_margin = 0.02;
  return s;
}

}  // namespace restraint_state_identity_test

using namespace restraint_state_identity_test;

TEST(RestraintStateIdentity, AStateIsTheSameAsItsCopy) {
  const RestraintState a = busy_state();
  const RestraintState b = a;
  EXPECT_TRUE(same_restraint_state(a, b));
  EXPECT_TRUE(same_restraint_state(RestraintState{}, RestraintState{}));
  EXPECT_FALSE(same_restraint_state(a, RestraintState{}));
}

TEST(RestraintStateIdentity, EveryFieldCounts) {
  // One change at a time, each of a single field (in every section slot for the per-section ones).
  std::vector<std::function<void(RestraintState&)>> changes = {
      [](RestraintState& s) { s.buckle_position.z() = std::nextafter(s.buckle_position.z(), 0.0); },  // one ulp
      [](RestraintState& s) { s.buckle_on_pelvis = false; },
      [](RestraintState& s) { s.buckle_on_pelvis_at.x() = 0.0; },
      [](RestraintState& s) { s.buckle_origin.y() = -s.buckle_origin.y(); },
      [](RestraintState& s) { s.buckle_slide.z() = -0.0; },  // +0 -> -0: the same value, other bits
      [](RestraintState& s) { s.submarining.occurred = false; },
      [](RestraintState& s) { s.submarining.time = 0.0; },
      [](RestraintState& s) { s.submarining.margin_at_onset = 0.0; },
      [](RestraintState& s) { s.submarining.max_margin = -1e9; },
  };
  for (int i = 0; i < kBeltSectionCount; ++i) {
    const auto section = [i](RestraintState& s) -> BeltSectionState& { return s.sections[i]; };
    changes.push_back([=](RestraintState& s) { section(s).contact.x() = 0.0; });
    changes.push_back([=](RestraintState& s) { section(s).contact_origin.z() = 0.0; });
    changes.push_back([=](RestraintState& s) { section(s).split = 0.0; });
    changes.push_back([=](RestraintState& s) { section(s).reel.locked = false; });
    changes.push_back([=](RestraintState& s) { section(s).reel.lock_time = 0.0; });
    changes.push_back([=](RestraintState& s) { section(s).reel.payout = 0.0; });
    changes.push_back([=](RestraintState& s) { section(s).reel.payout_at_lock = 0.0; });
    changes.push_back([=](RestraintState& s) { section(s).reel.last_rate = 0.0; });
    for (int k = 0; k < 3; ++k) {
      const auto curve = [=](RestraintState& s) -> ForceDeflectionState& {
        return k < 2 ? section(s).webbing[k] : section(s).reel.spool;
      };
      changes.push_back([=](RestraintState& s) { curve(s).max_deflection = 0.0; });
      changes.push_back([=](RestraintState& s) { curve(s).unload_deflection = 0.0; });
      changes.push_back([=](RestraintState& s) { curve(s).unload_force = 0.0; });
      changes.push_back([=](RestraintState& s) { curve(s).reload_deflection = 0.0; });
      changes.push_back([=](RestraintState& s) { curve(s).reload_force = 0.0; });
      changes.push_back([=](RestraintState& s) { curve(s).deflection = 0.0; });
      changes.push_back([=](RestraintState& s) { curve(s).branch = FdBranch::loading; });
      changes.push_back([=](RestraintState& s) { curve(s).curve_deflection = 0.0; });
      changes.push_back([=](RestraintState& s) { curve(s).curve_force = 0.0; });
      changes.push_back([=](RestraintState& s) { curve(s).turn_force = 0.0; });
    }
  }
  RestraintState base = busy_state();
  base.buckle_slide.z() = 0.0;
  for (std::size_t c = 0; c < changes.size(); ++c) {
    RestraintState changed = base;
    changes[c](changed);
    EXPECT_FALSE(same_restraint_state(base, changed)) << "change " << c;
    EXPECT_FALSE(same_restraint_state(changed, base)) << "change " << c;
  }
}

TEST(RestraintStateIdentity, NaNFieldsCompareByTheirBits) {
  RestraintState a = busy_state();
  a.sections[1].split = std::numeric_limits<double>::quiet_NaN();
  const RestraintState b = a;
  EXPECT_TRUE(same_restraint_state(a, b));
}

TEST(RestraintStateIdentity, AFitPassThatLeavesTheStateUnchangedRepeatsExactly) {
  // The fit's loop (evaluate, commit, relax) on a slack lap belt whose plate rests on the pelvis:
  // once one round leaves the state as it found it, the next round does too, with the same forces
  // bit for bit (cami-sled's fit reaches such a point after a few of its 20 passes).
  RestraintModel m;
  m.configuration = RestraintConfiguration::lap;
  m.pelvis_surface.semi_axes = Vec3(0.12, 0.185, 0.11);
  m.asis_point = default_asis_point(m.pelvis_surface);
  m.buckle_friction = 0.3;
  RestraintInput in;
  in.anchor_position[0] = Vec3(-0.10, 0.20, -0.13);
  in.anchor_position[1] = Vec3(-0.10, -0.20, -0.13);
  in.upper_torso.position = Vec3(0.0, 0.0, 0.5);
  RestraintState s;
  s.buckle_on_pelvis = true;
  s.buckle_on_pelvis_at = Vec3(0.12, 0.0, 0.0);
  s.buckle_position = s.buckle_on_pelvis_at;
  for (int i = 0; i < 2; ++i) {
    m.sections[i].anchor = i;
    m.sections[i].webbing.curve = test::linear_curve(1e5);
    m.sections[i].webbing.friction = 0.3;
    s.sections[i].contact = Vec3(0.09, i == 0 ? 0.11 : -0.11, -0.05);
    m.sections[i].webbing.free_length = section_path_length(m, s, in, i) + 0.002;
  }
  RestraintForces f;
  bool fixed = false;
  for (int round = 0; round < 50 && !fixed; ++round) {
    const RestraintState before = s;
    compute_restraint_forces(m, s, in, f);
    commit_restraint_state(m, s, in, f, 0.0, 1e-4);
    relax_restraint_positions(m, s, in, f);
    fixed = same_restraint_state(before, s);
  }
  ASSERT_TRUE(fixed);
  const RestraintState at_fixed_point = s;
  RestraintForces g;
  compute_restraint_forces(m, s, in, g);
  commit_restraint_state(m, s, in, g, 0.0, 1e-4);
  relax_restraint_positions(m, s, in, g);
  EXPECT_TRUE(same_restraint_state(at_fixed_point, s));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(f.sections[i].tension_anchor, g.sections[i].tension_anchor);
    EXPECT_EQ(f.sections[i].tension_buckle, g.sections[i].tension_buckle);
  }
}

}  // namespace seatsim
