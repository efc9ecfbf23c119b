#include "occupant/occupant_overrides.hpp"

#include "occupant/builtin_occupants.hpp"

namespace seatsim {
namespace {

bool any_body_override(const OccupantOverrides& o) {
  for (const SegmentOverride& s : o.segments)
    if (s.mass || s.inertia || s.mass_center_shift) return true;
  for (const JointOverride& j : o.joints)
    if (j.center_in_parent || j.center_in_child) return true;
  return false;
}

// The CoM moves by `shift` in the segment; every point fixed on the segment keeps its place, so
// its offset from the CoM changes by -shift: the segment's own joint (in_child), its children's
// joints (in_parent) and its surfaces.
void shift_mass_center(OccupantModel& m, int segment, const Vec3& shift) {
  if (segment > 0) m.joints[static_cast<std::size_t>(segment - 1)].in_child -= shift;
  for (int c = 1; c < kNumSegments; ++c)
    if (kSegmentLayout[static_cast<std::size_t>(c)].parent == segment) m.joints[static_cast<std::size_t>(c - 1)].in_parent -= shift;
  for (BodySurface& b : m.surfaces)
    if (b.segment == segment) b.offset -= shift;
}

}  // namespace

std::string surface_override_mismatch(const BodySurface& s, const SurfaceOverride& o) {
  switch (s.shape) {
    case ContactShape::kEllipsoid:
      if (o.radius) return "radius";
      if (o.half_length) return "half_length";
      return "";
    case ContactShape::kSphere:
      if (o.semi_axes) return "semi_axes";
      if (o.half_length) return "half_length";
      return "";
    case ContactShape::kCylinder:
      if (o.semi_axes) return "semi_axes";
      return "";
  }
  return "";
}

void apply_occupant_overrides(OccupantModel& m, const OccupantOverrides& o) {
  // 1. Segments (mass, inertia, mass centre) and joint centres.
  for (int s = 0; s < kNumSegments; ++s) {
    const SegmentOverride& so = o.segments[static_cast<std::size_t>(s)];
    SegmentProperties& p = m.segments[static_cast<std::size_t>(s)];
    if (so.mass) p.mass = *so.mass;
    if (so.inertia) p.inertia = *so.inertia;
    if (so.mass_center_shift) shift_mass_center(m, s, *so.mass_center_shift);
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const JointOverride& jo = o.joints[static_cast<std::size_t>(j)];
    if (jo.center_in_parent) m.joints[static_cast<std::size_t>(j)].in_parent = *jo.center_in_parent;
    if (jo.center_in_child) m.joints[static_cast<std::size_t>(j)].in_child = *jo.center_in_child;
  }
  // 2. The derived joint constants follow the new body (same rule as the built-in occupants).
  if (any_body_override(o)) derive_joint_resistance(m, m.joint_kind);
  // 3. Explicit joint resistance: the final word.
  for (int j = 0; j < kNumJoints; ++j) {
    const JointOverride& jo = o.joints[static_cast<std::size_t>(j)];
    JointResistance& r = m.resistance[static_cast<std::size_t>(j)];
    if (jo.lower_limit) r.lower_limit = *jo.lower_limit;
    if (jo.upper_limit) r.upper_limit = *jo.upper_limit;
    if (jo.limit_positive) r.ball_limit_positive = *jo.limit_positive;
    if (jo.limit_negative) r.ball_limit_negative = *jo.limit_negative;
    if (jo.stop_stiffness) r.stop_stiffness = *jo.stop_stiffness;
    if (jo.stop_onset) r.stop_onset = *jo.stop_onset;
    if (jo.stop_damping) r.stop_damping = *jo.stop_damping;
    if (jo.damping) r.damping = *jo.damping;
    if (jo.friction_torque) r.friction_torque = *jo.friction_torque;
    if (jo.friction_rate) r.friction_rate = *jo.friction_rate;
  }
  // 4. Surfaces.
  for (std::size_t k = 0; k < o.surfaces.size() && k < m.surfaces.size(); ++k) {
    const SurfaceOverride& so = o.surfaces[k];
    BodySurface& b = m.surfaces[k];
    if (!surface_override_mismatch(b, so).empty()) continue;
    switch (b.shape) {
      case ContactShape::kEllipsoid:
        if (so.semi_axes) b.semi_axes = *so.semi_axes;
        break;
      case ContactShape::kSphere:
        if (so.radius) b.semi_axes = Vec3::Constant(*so.radius);
        break;
      case ContactShape::kCylinder:
        if (so.radius) b.semi_axes.head<2>().setConstant(*so.radius);
        if (so.half_length) b.semi_axes.z() = *so.half_length;
        break;
    }
    if (so.offset) b.offset = *so.offset;
  }
}

}  // namespace seatsim
