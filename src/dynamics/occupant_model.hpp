#pragma once
// The occupant: 12 rigid segments, 11 joints, 29 degrees of freedom (Laananen, "Occupant Model").
// OccupantModel holds everything that does not change during a run; see occupant_data.hpp for
// what does. Frames, coordinates and sign conventions: docs/dynamics.md.
#include <array>
#include <string_view>
#include <vector>

#include "math/types.hpp"

namespace seatsim {

// ---- Topology (fixed) -------------------------------------------------------------------------
// Segment index order is topological: every parent precedes its children.
enum class Segment : int {
  kPelvis = 0,   // lower torso; the free-floating root
  kChest,        // upper torso
  kNeck,
  kHead,
  kUpperArmL,
  kUpperArmR,
  kForearmL,     // forearm + hand
  kForearmR,
  kThighL,
  kThighR,
  kLegL,         // lower leg + foot
  kLegR,
};
inline constexpr int kNumSegments = 12;

// Joint j is the parent joint of segment j + 1.
enum class Joint : int {
  kLumbar = 0,   // pelvis -> chest, ball
  kLowerNeck,    // chest -> neck, hinge about y
  kUpperNeck,    // neck -> head, ball
  kShoulderL,    // chest -> upper arm, ball
  kShoulderR,
  kElbowL,       // upper arm -> forearm, hinge about y
  kElbowR,
  kHipL,         // pelvis -> thigh, ball
  kHipR,
  kKneeL,        // thigh -> leg, hinge about y
  kKneeR,
};
inline constexpr int kNumJoints = 11;

inline constexpr int kNq = 36;  // 3 + 4 (pelvis) + 6 ball * 4 + 5 hinges * 1
inline constexpr int kNv = 29;  // 6 (pelvis) + 6 ball * 3 + 5 hinges * 1

enum class JointType { kFree, kBall, kHinge };

inline constexpr int index(Segment s) { return static_cast<int>(s); }
inline constexpr int index(Joint j) { return static_cast<int>(j); }
inline constexpr int child_segment(Joint j) { return static_cast<int>(j) + 1; }

// Per-segment layout of the coordinate vectors q (36) and v (29).
struct SegmentLayout {
  std::string_view name;
  int parent;        // parent segment index, -1 for the pelvis
  JointType type;    // type of the joint to the parent
  int q_index;       // first position coordinate
  int v_index;       // first velocity coordinate
  int nv;            // number of velocity coordinates
};

inline constexpr std::array<SegmentLayout, kNumSegments> kSegmentLayout{{
    {"pelvis", -1, JointType::kFree, 0, 0, 6},
    {"chest", 0, JointType::kBall, 7, 6, 3},
    {"neck", 1, JointType::kHinge, 11, 9, 1},
    {"head", 2, JointType::kBall, 12, 10, 3},
    {"upper_arm_l", 1, JointType::kBall, 16, 13, 3},
    {"upper_arm_r", 1, JointType::kBall, 20, 16, 3},
    {"forearm_l", 4, JointType::kHinge, 24, 19, 1},
    {"forearm_r", 5, JointType::kHinge, 25, 20, 1},
    {"thigh_l", 0, JointType::kBall, 26, 21, 3},
    {"thigh_r", 0, JointType::kBall, 30, 24, 3},
    {"leg_l", 8, JointType::kHinge, 34, 27, 1},
    {"leg_r", 9, JointType::kHinge, 35, 28, 1},
}};

inline constexpr std::array<std::string_view, kNumJoints> kJointNames{
    "lumbar", "lower_neck", "upper_neck", "shoulder_l", "shoulder_r", "elbow_l",
    "elbow_r", "hip_l", "hip_r", "knee_l", "knee_r"};

// ---- Properties -------------------------------------------------------------------------------
// A number that came from neither the paper nor a verified source: listed in a run's assumptions.
struct OccupantAssumption {
  std::string_view tag;   // short key, e.g. "occupant.human.neck_split"
  std::string_view text;  // what was assumed and why
};

struct SegmentProperties {
  double mass = 0.0;                        // kg
  Vec3 inertia = Vec3::Zero();              // principal moments about the CoM, segment axes, kg m^2
};

// Joint resistance, paper "Joint Resistance": R = spring(deviation) + damping + dummy friction.
enum class JointKind { kHuman, kDummy };

struct JointResistance {
  // Stop ("limiting angle"): zero moment inside, stiff spring beyond. For a ball joint the deviation
  // is the angle of the relative rotation (|rotation vector|) and only upper_limit is used; for a
  // hinge the signed angle about y with its own lower and upper limit.
  double lower_limit = -kPi;        // rad (hinge only)
  double upper_limit = kPi;         // rad
  // Ball joints with a different range per axis (the lumbar spine: flexion, extension, lateral
  // bend and axial rotation differ): limits of each rotation-vector component, for positive and
  // negative values, rad. Zero: the isotropic cone upper_limit.
  Vec3 ball_limit_positive = Vec3::Zero();
  Vec3 ball_limit_negative = Vec3::Zero();
  double stop_stiffness = 0.0;      // N m / rad beyond the limit (after the onset)
  double stop_onset = 0.0;          // rad: width of the quadratic onset that keeps the moment C1
  double stop_damping = 0.0;        // N m s / rad: dashpot of the stop, acting on the excess rate
                                    // while in it (full after the onset), never pulling inward
  double damping = 0.0;             // N m s / rad, viscous, on the relative angular velocity
  double friction_torque = 0.0;     // N m, dummy "1 g" constant moment (0 for the human)
  double friction_rate = 0.2;       // rad/s: tanh regularisation rate of the constant moment
};

struct JointGeometry {
  Vec3 in_parent = Vec3::Zero();  // joint centre from the parent CoM, parent axes, m
  Vec3 in_child = Vec3::Zero();   // joint centre from the child CoM, child axes, m
};

enum class ContactShape { kEllipsoid, kSphere, kCylinder };

// A rigid contact surface fixed to a segment (paper Fig. 6: 23 surfaces).
struct BodySurface {
  std::string_view name;
  int segment = 0;
  ContactShape shape = ContactShape::kEllipsoid;
  // Ellipsoid: semi-axes along the surface's x, y, z. Sphere: (r, r, r). Cylinder: (r, r, half
  // length) with the axis along the surface's z. m.
  Vec3 semi_axes = Vec3::Zero();
  Vec3 offset = Vec3::Zero();            // centre from the segment CoM, segment axes, m
  Quat orientation = Quat::Identity();   // surface axes relative to segment axes
};

struct OccupantModel {
  std::string_view name;                               // e.g. "hybrid2_50m"
  JointKind joint_kind = JointKind::kHuman;
  std::array<SegmentProperties, kNumSegments> segments{};
  std::array<JointGeometry, kNumJoints> joints{};
  std::array<JointResistance, kNumJoints> resistance{};
  std::vector<BodySurface> surfaces;
  // Degrees of freedom held fixed (velocity and acceleration zero): test reductions such as a
  // single pendulum, or a locked body. All false for a normal run.
  std::array<bool, kNv> locked{};
  double stature = 0.0;                                // m, of the data set (for scaling)
  std::vector<OccupantAssumption> assumptions;                 // every [R]/[D] value this model uses
};

double total_mass(const OccupantModel& model);

}  // namespace seatsim
