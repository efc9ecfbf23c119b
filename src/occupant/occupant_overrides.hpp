#pragma once
// Per-property overrides of an occupant (issue 3: "a case may override any property"): segment
// mass, principal inertia and mass-centre location; joint centres and joint resistance; contact
// surface size and centre. Plain data, independent of the case file (src/sim/compile_occupant.cpp
// fills it from occupant.segments / occupant.joints_override / occupant.surfaces).
//
// Order (docs/occupants.md §7): the built-in occupant, then scaling (stature, mass), then these
// overrides: segments and joint centres, joint resistance re-derived from the result when any of
// them was given (so damping and stops follow a heavier head), then the explicit joint-resistance
// values, then surfaces. An override is the final value; it is never scaled.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/occupant_model.hpp"

namespace seatsim {

struct SegmentOverride {
  std::optional<double> mass;              // kg
  std::optional<Vec3> inertia;             // principal moments about the CoM, segment axes, kg m^2
  // Moves the mass centre by this vector (segment axes, m) relative to the body: joint centres and
  // contact surfaces stay where they are on the segment (their offsets from the CoM change by -shift).
  std::optional<Vec3> mass_center_shift;
};

struct JointOverride {
  std::optional<Vec3> center_in_parent;    // joint centre from the parent CoM, parent axes, m
  std::optional<Vec3> center_in_child;     // joint centre from the child CoM, child axes, m
  std::optional<double> lower_limit;       // rad, hinge only
  std::optional<double> upper_limit;       // rad, hinge upper limit or ball cone
  std::optional<Vec3> limit_positive;      // rad, ball per-axis limits (JointResistance::ball_limit_*)
  std::optional<Vec3> limit_negative;
  std::optional<double> stop_stiffness;    // N m / rad
  std::optional<double> stop_onset;        // rad
  std::optional<double> stop_damping;      // N m s / rad
  std::optional<double> damping;           // N m s / rad
  std::optional<double> friction_torque;   // N m
  std::optional<double> friction_rate;     // rad/s
};

// Surface size and place. Ellipsoid: semi_axes; sphere: radius; cylinder: radius and half_length.
struct SurfaceOverride {
  std::optional<Vec3> semi_axes;           // m
  std::optional<double> radius;            // m
  std::optional<double> half_length;       // m
  std::optional<Vec3> offset;              // centre from the segment CoM (after any shift), segment axes, m
};

struct OccupantOverrides {
  std::array<SegmentOverride, kNumSegments> segments{};
  std::array<JointOverride, kNumJoints> joints{};
  std::vector<SurfaceOverride> surfaces;   // by index in OccupantModel::surfaces; empty: none
};

// Whether the override asks for a property the surface's shape does not have (semi_axes on a
// sphere, half_length on an ellipsoid...): the name of the first such property, or "".
std::string surface_override_mismatch(const BodySurface& surface, const SurfaceOverride& o);

// Applies the overrides in the documented order. A property the shape does not have is ignored
// here (check surface_override_mismatch first). Physical validity (positive masses, inertia
// triangle inequality, limits in order) is checked afterwards by the case validation.
void apply_occupant_overrides(OccupantModel& model, const OccupantOverrides& overrides);

}  // namespace seatsim
