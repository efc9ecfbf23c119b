#include "contact/contact_model.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace seatsim {

namespace contact_model {
// Bitwise +0 and 1 (a -0 entry would flip the sign of a zero product: the shortcuts of
// compute_surface_motions are exact only for these).
bool is_plus_zero(double x) { return x == 0.0 && !std::signbit(x); }
bool is_exact_identity(const Mat3& r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i == j ? r(i, j) != 1.0 : !is_plus_zero(r(i, j))) return false;
  return true;
}
bool is_exact_zero(const Vec3& v) { return is_plus_zero(v.x()) && is_plus_zero(v.y()) && is_plus_zero(v.z()); }
}  // namespace contact_model

int add_surface(ContactModel& m, std::string name, const SurfaceShape& shape, int segment, const Vec3& offset,
                const Mat3& orientation) {
  ContactSurface s;
  s.name = std::move(name);
  s.shape = shape;
  s.segment = segment;
  s.offset = offset;
  s.orientation = orientation;
  s.bounding_radius = bounding_radius(shape);
  s.identity_orientation = contact_model::is_exact_identity(orientation);
  s.zero_offset = contact_model::is_exact_zero(offset);
  m.surfaces.push_back(std::move(s));
  return static_cast<int>(m.surfaces.size()) - 1;
}

int add_plane(ContactModel& m, std::string name, const Plane& plane, int frame, double active_from) {
  m.planes.push_back({std::move(name), plane, frame, active_from});
  return static_cast<int>(m.planes.size()) - 1;
}

int add_pair(ContactModel& m, const ContactPair& p) {
  m.pairs.push_back(p);
  return static_cast<int>(m.pairs.size()) - 1;
}

void add_record_only_pairs(ContactModel& m, int plane) {
  for (int s = 0; s < static_cast<int>(m.surfaces.size()); ++s) {
    ContactPair p;
    p.surface = s;
    p.plane = plane;
    p.record_only = true;
    add_pair(m, p);
  }
}

namespace {
void fail(const std::string& what, const std::string& found, const std::string& expected) {
  throw std::invalid_argument("contact model: " + what + ": found " + found + ", expected " + expected);
}
bool is_unit(const Vec3& v) { return std::abs(v.norm() - 1.0) < 1e-9; }
}  // namespace

void check_contact_model(const ContactModel& m) {
  if (m.segment_count <= 0) fail("segment_count", std::to_string(m.segment_count), "> 0");
  for (const auto& s : m.surfaces) {
    const std::string where = "surface '" + s.name + "'";
    if (s.segment < 0 || s.segment >= m.segment_count)
      fail(where + " segment", std::to_string(s.segment), "0.." + std::to_string(m.segment_count - 1));
    if (!(s.shape.semi_axes.minCoeff() > 0.0)) fail(where + " dimensions", "a non-positive value", "all > 0 m");
    if (!(s.orientation.transpose() * s.orientation).isIdentity(1e-9) || s.orientation.determinant() < 0.0)
      fail(where + " orientation", "a matrix that is not a rotation", "orthonormal, det +1");
    if (s.identity_orientation != contact_model::is_exact_identity(s.orientation) ||
        s.zero_offset != contact_model::is_exact_zero(s.offset))
      fail(where + " derived flags", "identity_orientation or zero_offset out of date", "as add_surface sets them");
  }
  for (const auto& p : m.planes) {
    const std::string where = "plane '" + p.name + "'";
    if (!is_unit(p.plane.normal)) fail(where + " normal", "length " + std::to_string(p.plane.normal.norm()), "unit length");
    if (p.frame < 0) fail(where + " frame", std::to_string(p.frame), ">= 0");
    if (p.plane.bounded) {
      if (!is_unit(p.plane.axis_u) || !is_unit(p.plane.axis_v) || std::abs(p.plane.axis_u.dot(p.plane.normal)) > 1e-9 ||
          std::abs(p.plane.axis_v.dot(p.plane.normal)) > 1e-9)
        fail(where + " bounds axes", "axes not unit or not in the plane", "two unit vectors normal to the plane normal");
      if (!(p.plane.half_u > 0.0 && p.plane.half_v > 0.0)) fail(where + " half extents", "a non-positive value", "> 0 m");
    }
  }
  for (std::size_t i = 0; i < m.pairs.size(); ++i) {
    const auto& p = m.pairs[i];
    const std::string where = "pair " + std::to_string(i);
    if (p.surface < 0 || p.surface >= static_cast<int>(m.surfaces.size())) fail(where + " surface", std::to_string(p.surface), "a surface index");
    if (p.plane < 0 || p.plane >= static_cast<int>(m.planes.size())) fail(where + " plane", std::to_string(p.plane), "a plane index");
    if (p.record_only) continue;
    check_force_deflection_curve(p.curve, "contact model: " + where + " (" + m.surfaces[p.surface].name + " on " +
                                              m.planes[p.plane].name + ") curve");
    if (!(p.friction.coefficient >= 0.0)) fail(where + " friction coefficient", std::to_string(p.friction.coefficient), ">= 0");
    if (!(p.friction.stick_velocity > 0.0)) fail(where + " stick velocity", std::to_string(p.friction.stick_velocity), "> 0 m/s");
    if (p.application == ForceApplication::reference_point && p.reference_point < 0)
      fail(where + " reference point", std::to_string(p.reference_point), "an index >= 0 for application reference_point");
  }
}

std::span<const std::string_view> contact_assumptions() {
  static constexpr std::array<std::string_view, 5> kList = {
      kStickVelocityAssumption,
      "contact unloading: F = Fu (d/du)^4 (data.md §5.2 [D]) clamped to the loading curve where the quartic would lie "
      "above it (no energy generated)",
      "contact reloading: after nested unload/reload cycles the reload line aims at the point where the loading "
      "curve was last left (the paper describes a single cycle)",
      "contact geometry: each surface is rigid and its penetration is the depth of its deepest point below the "
      "undeformed plane (paper, External Forces)",
      "contact planes are one-sided: a surface acts on a plane only if its penetration began in front of the face "
      "within the bounds; one that crossed the plane's extension beyond an edge, or was past an inflatable "
      "restraint's face when it deployed, passes behind it without force until it is in front again or within "
      "the bounds no deeper than the curve's point 3, taken as the padding's thickness (deeper it is behind the "
      "padding; a penalty force there would push the part out through the face)",
  };
  return kList;
}

ContactState make_contact_state(const ContactModel& m) {
  ContactState s;
  s.elements.assign(m.pairs.size(), ForceDeflectionState{});
  s.side.assign(m.pairs.size(), PairSide::front);
  s.deployed_behind.assign(m.pairs.size(), 0);
  s.idle.assign(m.pairs.size(), 1);
  s.geometry.assign(m.pairs.size(), 0);
  s.results.assign(m.pairs.size(), PairResult{});
  s.world_planes.assign(m.planes.size(), Plane{});
  s.plane_local_offset.resize(m.planes.size());
  for (std::size_t i = 0; i < m.planes.size(); ++i) s.plane_local_offset[i] = m.planes[i].plane.normal.dot(m.planes[i].plane.point);
  s.plane_was_active.assign(m.planes.size(), 0);
  const std::size_t padded = padded_surface_count(m.surfaces.size());
  s.surface_x.assign(padded, 0.0);
  s.surface_y.assign(padded, 0.0);
  s.surface_z.assign(padded, 0.0);
  s.surface_radius.assign(padded, -std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < m.surfaces.size(); ++j) s.surface_radius[j] = m.surfaces[j].bounding_radius;
  s.surface_motion.assign(m.surfaces.size(), RigidMotion{});
  s.surface_ready.assign(m.surfaces.size(), 0);
  s.surface_form_axes2.resize(m.surfaces.size());
  for (std::size_t j = 0; j < m.surfaces.size(); ++j) s.surface_form_axes2[j] = bounding_ellipsoid_axes2(m.surfaces[j].shape);
  s.cell_test.assign(padded, 0.0);
  s.candidate_surfaces.assign(padded, 0);
  // The pairs of each plane x surface cell (counting sort: ascending pair index within a cell).
  const std::size_t ns = m.surfaces.size();
  const auto cell = [&](const ContactPair& p) {
    return static_cast<std::size_t>(p.plane) * ns + static_cast<std::size_t>(p.surface);
  };
  s.cell_pair_begin.assign(m.planes.size() * ns + 1, 0);
  for (const ContactPair& p : m.pairs) ++s.cell_pair_begin[cell(p) + 1];
  for (std::size_t c = 0; c + 1 < s.cell_pair_begin.size(); ++c) s.cell_pair_begin[c + 1] += s.cell_pair_begin[c];
  s.cell_pairs.resize(m.pairs.size());
  std::vector<std::uint32_t> next(s.cell_pair_begin.begin(), s.cell_pair_begin.end() - 1);
  for (std::size_t k = 0; k < m.pairs.size(); ++k) s.cell_pairs[next[cell(m.pairs[k])]++] = static_cast<std::uint32_t>(k);
  s.contact_hint.assign(m.pairs.size(), 0);
  s.touching.assign(m.pairs.size(), 0);
  s.measured_in.assign(m.pairs.size(), 0);  // evaluation 0 is none: the first is 1
  s.measured_geometry.assign(m.pairs.size(), 0);
  s.commit_candidates.assign(m.pairs.size(), 0);
  s.open_event.assign(m.pairs.size(), -1);
  s.events.reserve(m.event_capacity);
  return s;
}

}  // namespace seatsim
