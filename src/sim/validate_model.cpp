#include "sim/validate_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "dynamics/kinematics.hpp"
#include "io/validate_text.hpp"
#include "sim/record.hpp"

namespace seatsim {
namespace {

// ---- occupant: masses and inertias ---------------------------------------------------------
// The occupant comes from the built-in data sets scaled by occupant.stature / occupant.mass, so a
// bad value points at the key that produced it.
std::string occupant_key(const Case& c) {
  if (c.node("occupant.mass").given) return "occupant.mass";
  if (c.node("occupant.stature").given) return "occupant.stature";
  return "occupant.type";
}

// The override key when the case gave it (occupant.segments.head.mass), else the key that scaled
// the built-in value.
std::string override_or_occupant_key(const Case& c, const std::string& key) {
  return c.node(key).given ? key : occupant_key(c);
}

void validate_segments(const Case& c, const OccupantModel& o) {
  for (int s = 0; s < kNumSegments; ++s) {
    const SegmentProperties& p = o.segments[static_cast<std::size_t>(s)];
    const std::string_view name = kSegmentLayout[static_cast<std::size_t>(s)].name;
    const std::string base = fmt::format("occupant.segments.{}", name);
    if (!(p.mass > 0.0) || !std::isfinite(p.mass))
      c.fail(override_or_occupant_key(c, base + ".mass"),
             fmt::format("segment {} would have mass {} kg; a mass must be finite and > 0", name, p.mass));
    if (!inertia_is_physical(p.inertia))
      c.fail(override_or_occupant_key(c, base + ".inertia"),
             fmt::format("segment {} would have principal inertias ({}, {}, {}) kg m^2; each must be "
                         "> 0 and at most the sum of the other two (triangle inequality)",
                         name, p.inertia.x(), p.inertia.y(), p.inertia.z()));
  }
}

// Joint limits after overrides: a hinge's range must be non-empty, a ball's cone positive, and
// per-axis ball limits either all unset (the cone) or all positive.
void validate_joints(const Case& c, const OccupantModel& o) {
  constexpr double kPiDeg = 180.0 / kPi;
  for (int j = 0; j < kNumJoints; ++j) {
    const JointResistance& r = o.resistance[static_cast<std::size_t>(j)];
    const std::string_view name = kJointNames[static_cast<std::size_t>(j)];
    const std::string base = fmt::format("occupant.joints_override.{}", name);
    const bool hinge = kSegmentLayout[static_cast<std::size_t>(j + 1)].type == JointType::kHinge;
    if (hinge && !(r.lower_limit < r.upper_limit))
      c.fail(c.node(base + ".upper_limit").given ? base + ".upper_limit" : base + ".lower_limit",
             fmt::format("joint {} would have lower limit {:.4g} deg not below its upper limit {:.4g} deg", name,
                         r.lower_limit * kPiDeg, r.upper_limit * kPiDeg));
    if (!hinge && !(r.upper_limit > 0.0))
      c.fail(base + ".upper_limit", fmt::format("joint {} is a ball joint: its cone limit must be > 0 deg, got {:.4g} deg",
                                               name, r.upper_limit * kPiDeg));
    if (!hinge) {
      const Vec3& pos = r.ball_limit_positive;
      const Vec3& neg = r.ball_limit_negative;
      if (pos.isZero() && neg.isZero()) continue;  // the isotropic cone
      for (int side = 0; side < 2; ++side) {
        const Vec3& v = side == 0 ? pos : neg;
        const std::string key = base + (side == 0 ? ".limit_positive" : ".limit_negative");
        const std::string other = base + (side == 0 ? ".limit_negative" : ".limit_positive");
        if (!(v.minCoeff() > 0.0 && v.maxCoeff() <= kPi))
          c.fail(c.node(key).given ? key : other,
                 fmt::format("joint {} would have per-axis limits {} = ({:.4g}, {:.4g}, {:.4g}) deg; give limit_positive "
                             "and limit_negative together, every component in (0, 180] deg",
                             name, side == 0 ? "limit_positive" : "limit_negative", v.x() * kPiDeg, v.y() * kPiDeg,
                             v.z() * kPiDeg));
      }
    }
  }
}

void validate_surfaces(const Case& c, const OccupantModel& o) {
  for (const BodySurface& b : o.surfaces) {
    if (b.semi_axes.allFinite() && b.semi_axes.minCoeff() > 0.0 && b.offset.allFinite()) continue;
    c.fail(override_or_occupant_key(c, fmt::format("occupant.surfaces.{}.semi_axes", b.name)),
           fmt::format("surface {} would have semi-axes ({}, {}, {}) m; each must be finite and > 0", b.name,
                       b.semi_axes.x(), b.semi_axes.y(), b.semi_axes.z()));
  }
}


// ---- restraint: webbing table and anchors ----------------------------------------------------
void validate_webbing(const Case& c, const Model& m) {
  const auto& e = m.belt_strain;
  const auto& f = m.belt_force;
  const char* key = "restraint.webbing.force_strain";
  // Fig. 4 element: loading points 1, 2, 3 at increasing elongation with non-decreasing force;
  // a point at zero or negative strain would put tension into a slack belt.
  if (!(e[0] > 0.0 && e[1] > e[0] && e[2] > e[1]))
    c.fail(key, fmt::format("strains must be > 0 and increase (points 1, 2, 3), got {}, {}, {}", e[0], e[1], e[2]));
  if (!(f[0] >= 0.0 && f[1] >= f[0] && f[2] >= f[1]))
    c.fail(key, fmt::format("forces must be >= 0 and must not decrease (points 1, 2, 3), got {}, {}, {} N", f[0], f[1], f[2]));
}

// Whether `point` (aircraft axes) lies strictly inside body surface b of the occupant placed in d.
bool inside_surface(const BodySurface& b, const OccupantData& d, const Vec3& point) {
  const auto i = static_cast<std::size_t>(b.segment);
  const Mat3 r = d.rotation[i] * b.orientation.toRotationMatrix();
  const Vec3 p = r.transpose() * (point - (d.position[i] + d.rotation[i] * b.offset));  // surface axes
  const Vec3& a = b.semi_axes;
  switch (b.shape) {
    case ContactShape::kEllipsoid: return p.cwiseQuotient(a).squaredNorm() < 1.0;
    case ContactShape::kSphere: return p.norm() < a.x();
    case ContactShape::kCylinder: return std::hypot(p.x(), p.y()) < a.x() && std::abs(p.z()) < a.z();
  }
  return false;
}

void validate_anchors(const Case& c, const Model& m) {
  static const char* keys[kBeltSectionCount] = {"restraint.anchors.A1", "restraint.anchors.A2", "restraint.anchors.A3",
                                                "restraint.anchors.A4"};
  // The initial position found by compile_occupant_and_seat (before settling, which moves the
  // occupant by millimetres): an anchor inside a body surface cannot carry a belt to it.
  OccupantData d;
  place_seated(m.occupant, m.posture, d);
  for (int s = 0; s < kBeltSectionCount; ++s) {
    if (!section_active(m.restraint.configuration, s)) continue;
    const int a = m.restraint.sections[static_cast<std::size_t>(s)].anchor;
    const Vec3& point = m.anchors[static_cast<std::size_t>(a)];
    for (const BodySurface& b : m.occupant.surfaces)
      if (inside_surface(b, d, point))
        c.fail(keys[a], fmt::format("the anchor ({:.3f}, {:.3f}, {:.3f}) m lies inside the occupant's {} surface; "
                                    "anchors are on the seat or airframe, outside the body",
                                    point.x(), point.y(), point.z(), b.name));
  }
}

// ---- size of the outputs ---------------------------------------------------------------------
void validate_output_size(const Case& c, const Model& m) {
  const double rows = std::floor(m.sim.duration / m.sim.output_interval + 1e-9) + 1.0;
  const double columns = static_cast<double>(channel_names(m).size());
  const double limit = static_cast<double>(c.integer("simulation.limits.max_samples"));
  if (rows * columns > limit)
    c.fail("simulation.output_interval",
           fmt::format("channels.csv would hold {:.0f} rows x {:.0f} columns = {:.3g} values, more than "
                       "simulation.limits.max_samples = {:.0f}; use a longer interval, turn off output groups "
                       "(simulation.outputs) or raise the limit",
                       rows, columns, rows * columns, limit));
}

}  // namespace

void validate_occupant(const Case& c, const OccupantModel& o) {
  validate_segments(c, o);
  validate_joints(c, o);
  validate_surfaces(c, o);
}

bool inertia_is_physical(const Vec3& i) {
  if (!i.allFinite() || !(i.minCoeff() > 0.0)) return false;
  // Allow rounding in the data (relative 1e-9 of the sum): a thin plate meets it with equality.
  const double slack = 1e-9 * i.sum();
  return i.x() <= i.y() + i.z() + slack && i.y() <= i.x() + i.z() + slack && i.z() <= i.x() + i.y() + slack;
}

void validate_simulation(const Case& c, const SimulationSettings& s) {
  if (!(s.h_min <= s.h_initial)) c.fail("simulation.time_step.initial", "must not be smaller than time_step.min");
  if (!(s.h_initial <= s.h_max)) c.fail("simulation.time_step.initial", "must not be larger than time_step.max");
  const double max_duration = c.number("simulation.limits.max_duration");
  if (s.duration > max_duration)
    c.fail("simulation.duration", fmt::format("{} s is longer than simulation.limits.max_duration = {} s; raise the "
                                              "limit to run it",
                                              s.duration, max_duration));
  // The integrator's own requirement (integrate/integrator_settings.cpp), so the run cannot
  // refuse what the case check let through.
  if (!(s.h_max >= 2.0 * s.h_min))
    c.fail("simulation.time_step.max", fmt::format("must be at least twice time_step.min ({} s), got {} s", s.h_min, s.h_max));
  if (s.h_min >= s.duration) c.fail("simulation.time_step.min", "must be shorter than simulation.duration");
  if (s.output_interval > s.duration) c.fail("simulation.output_interval", "is longer than simulation.duration");
}

void validate_model(const Case& c, const Model& m) {
  // The name defaults to the file name, which the text check of the file's content did not see.
  if (first_invalid_utf8(m.name))
    c.fail("name", "the case name (from the file name) is not UTF-8 text; give name: in the file");
  validate_occupant(c, m.occupant);
  if (m.has_restraint) {
    validate_webbing(c, m);
    validate_anchors(c, m);
  }
  validate_output_size(c, m);
}

}  // namespace seatsim
