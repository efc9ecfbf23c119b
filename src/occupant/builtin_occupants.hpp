#pragma once
// The two built-in occupants of the paper ("Occupant Physical Properties"): a 50th-percentile
// Part 572 (Hybrid II) dummy and a 50th-percentile civilian male; their scaling; the seated
// initial position. Every table and its confidence: docs/occupants.md.
#include <array>
#include <string_view>

#include "dynamics/occupant_data.hpp"
#include "dynamics/occupant_model.hpp"

namespace seatsim {

enum class OccupantKind { kHybrid2Dummy50, kHuman50Male };

// Names of the 23 contact surfaces of both built-in occupants, in OccupantModel::surfaces order
// (case keys occupant.surfaces.<name>; docs/occupants.md §3).
inline constexpr int kNumBuiltinSurfaces = 23;
inline constexpr std::array<std::string_view, kNumBuiltinSurfaces> kBuiltinSurfaceNames{
    "head",      "neck",    "chest",     "shoulder_l", "shoulder_r", "abdomen",   "pelvis",    "upper_arm_l",
    "elbow_l",   "forearm_l", "hand_l",  "thigh_l",    "knee_l",     "leg_l",     "foot_l",    "upper_arm_r",
    "elbow_r",   "forearm_r", "hand_r",  "thigh_r",    "knee_r",     "leg_r",     "foot_r"};

// The built-in occupant with the given joint model (the paper's human|dummy choice). Every field
// is a plain value a case compiler may override afterwards; joint damping, stop stiffness and
// dummy friction are derived from the segment data (derive_joint_resistance) and should be
// re-derived after changing masses or geometry.
OccupantModel make_occupant(OccupantKind kind, JointKind joints);

// Recomputes model.resistance from the model's masses and geometry for the given joint kind:
// limit angles (human: Dempster / Glanville & Kreezer, dummy: same stops), stop stiffness, damping
// (10 % of critical on each joint's gravity-pendulum mode) and, for a dummy, the "1 g" moment
// m_distal g d (Part 572 limb-joint setting). See docs/occupants.md.
void derive_joint_resistance(OccupantModel& model, JointKind joints);

// Geometric scaling to a stature (m) and total mass (kg): lengths by the stature ratio s, masses by
// the mass ratio k, inertias by k s^2 (I ~ m L^2), joint resistance re-derived. A simple rule, not
// a regression on anthropometry.
OccupantModel scale_occupant(const OccupantModel& model, double stature, double mass);

// Initial seated configuration (paper Fig. 9): every segment's y axis parallel to world Y, each
// segment pitched about Y from its reference orientation by the given angle (rad; positive turns
// the segment's z axis toward +X, i.e. leans an upright segment forward and tips a forward-pointing
// thigh or forearm down). Thigh and leg angles are inputs (not derived from a heel position).
struct SeatedPosture {
  Vec3 pelvis_position = Vec3::Zero();  // pelvis CoM, world, m
  double pelvis_pitch = 0.0;
  double chest_pitch = 0.0;
  double neck_pitch = 0.0;
  double head_pitch = 0.0;
  double upper_arm_pitch = 0.0;
  double forearm_pitch = 0.0;
  double thigh_pitch = 0.0;
  double leg_pitch = 0.0;
};
// Sets data.q to the posture and data.v to zero, then computes the kinematics.
void place_seated(const OccupantModel& model, const SeatedPosture& posture, OccupantData& data);

// Sets every segment's velocity to the same translation (world, m/s), e.g. the aircraft's initial
// velocity; joint rates and pelvis angular velocity zero.
void set_uniform_velocity(OccupantData& data, const Vec3& velocity);

}  // namespace seatsim
