// Case -> occupant, rigid seat, cushions and floor (categories 4, 6, 7 of the paper's input).
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact/inflatable_restraint.hpp"
#include "contact/surface_plane.hpp"
#include "dynamics/kinematics.hpp"
#include "occupant/occupant_overrides.hpp"
#include "sim/compile_case.hpp"
#include "sim/validate_model.hpp"

namespace seatsim {
namespace {

ForceDeflectionCurve compile_curve(const Case& c, const std::string& base) {
  const std::string key = base + ".force_deflection";
  const Table& t = c.table(key);
  if (t.x.size() != 3)
    c.fail(key, fmt::format("needs exactly three points (the paper's Fig. 4 points 1, 2, 3), got {}", t.x.size()));
  ForceDeflectionCurve curve;
  for (std::size_t i = 0; i < 3; ++i) {
    curve.deflection[i] = t.x[i];
    curve.force[i] = t.y[i];
  }
  curve.rate_coefficient = c.number(base + ".rate_coefficient");
  try {
    check_force_deflection_curve(curve, key);
  } catch (const std::invalid_argument& e) {
    c.fail(key, e.what());
  }
  return curve;
}

Plane rectangle(const Vec3& centre, const Vec3& normal, const Vec3& u, double half_u, double half_v) {
  Plane p;
  p.point = centre;
  p.normal = normal.normalized();
  p.axis_u = u.normalized();
  p.axis_v = p.normal.cross(p.axis_u);
  p.half_u = half_u;
  p.half_v = half_v;
  p.bounded = true;
  return p;
}

SurfaceShape to_shape(const BodySurface& s) {
  switch (s.shape) {
    case ContactShape::kEllipsoid: return make_ellipsoid(s.semi_axes.x(), s.semi_axes.y(), s.semi_axes.z());
    case ContactShape::kSphere: return make_sphere(s.semi_axes.x());
    case ContactShape::kCylinder: return make_cylinder(s.semi_axes.x(), s.semi_axes.z());
  }
  return make_sphere(s.semi_axes.x());
}

// Smallest signed distance above `plane` of any surface on the given segments (aircraft axes).
double clearance(const Model& m, const OccupantData& d, const Plane& plane, std::initializer_list<Segment> segs) {
  double lowest = 1e9;
  for (const BodySurface& s : m.occupant.surfaces) {
    if (std::find(segs.begin(), segs.end(), static_cast<Segment>(s.segment)) == segs.end()) continue;
    const auto i = static_cast<std::size_t>(s.segment);
    const Mat3 r = d.rotation[i] * s.orientation.toRotationMatrix();
    const Vec3 centre = d.position[i] + d.rotation[i] * s.offset;
    const double h = support_distance(to_shape(s), r, -plane.normal);
    lowest = std::min(lowest, plane.normal.dot(centre - plane.point) - h);
  }
  return lowest;
}

// ---- cabin planes and inflatable restraints (issue 4) ----------------------------------------
// The plane of cabin.planes[k] or cabin.airbags[k] (`base`): point, normal, optional bounds.
Plane cabin_plane_geometry(const Case& c, const std::string& base) {
  const auto pt = c.vector(base + ".point");
  const auto nv = c.vector(base + ".normal");
  const Vec3 normal(nv[0], nv[1], nv[2]);
  if (normal.norm() < 1e-9) c.fail(base + ".normal", "must not be zero");
  Plane p;
  p.point = Vec3(pt[0], pt[1], pt[2]);
  p.normal = normal.normalized();
  const bool sized = c.present(base + ".size.u") || c.present(base + ".size.v");
  if (sized) {
    if (!c.present(base + ".size.u") || !c.present(base + ".size.v")) c.fail(base + ".size", "give both u and v");
    if (!c.present(base + ".u_axis")) c.fail(base + ".u_axis", "is required with size");
    const auto u = c.vector(base + ".u_axis");
    Vec3 uu(u[0], u[1], u[2]);
    uu -= uu.dot(p.normal) * p.normal;  // keep it in the plane
    if (uu.norm() < 1e-9) c.fail(base + ".u_axis", "must not be parallel to the normal");
    p = rectangle(p.point, p.normal, uu, 0.5 * c.number(base + ".size.u"), 0.5 * c.number(base + ".size.v"));
  }
  return p;
}

// A cabin plane or airbag name: it names channels (cabin_<name>_normal_N), so an identifier, and
// contact events, so unique among all contact planes (the seat's pan, back and floor included).
const std::string& contact_plane_name(const Case& c, const std::string& base, const ContactModel& cm) {
  const std::string& name = c.text(base + ".name");
  const bool identifier = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
  if (!identifier)
    c.fail(base + ".name", fmt::format("'{}' must be made of letters, digits and _ (it names channels)", name));
  for (const ContactPlane& p : cm.planes)
    if (p.name == name) c.fail(base + ".name", fmt::format("duplicate contact plane name '{}'", name));
  return name;
}

// Cabin planes (category 2): padded planes with their own curve, or record-only as in the paper.
void compile_cabin(const Case& c, Model& m) {
  const CaseNode& planes = c.node("cabin.planes");
  ContactModel& cm = m.contact;
  for (std::size_t k = 0; k < planes.children.size(); ++k) {
    const std::string base = fmt::format("cabin.planes[{}]", k);
    const Plane p = cabin_plane_geometry(c, base);
    const int plane = add_plane(cm, contact_plane_name(c, base, cm), p);
    m.cabin_planes.push_back(plane);
    if (c.flag(base + ".record_only")) {
      add_record_only_pairs(cm, plane);
      continue;
    }
    if (!c.present(base + ".force_deflection"))
      c.fail(planes.children[k], "a padded cabin plane needs force_deflection (or record_only: true)");
    const ForceDeflectionCurve curve = compile_curve(c, base);
    for (int i = 0; i < static_cast<int>(cm.surfaces.size()); ++i) {
      ContactPair pair;
      pair.surface = i;
      pair.plane = plane;
      pair.curve = curve;
      pair.friction.coefficient = c.number(base + ".friction");
      add_pair(cm, pair);
    }
  }
}

// ---- occupant overrides (occupant.segments / joints_override / surfaces) --------------------
std::optional<double> given_number(const Case& c, const std::string& key) {
  const CaseNode& n = c.node(key);
  return n.given ? std::optional<double>(n.number) : std::nullopt;
}
std::optional<Vec3> given_vector(const Case& c, const std::string& key) {
  const CaseNode& n = c.node(key);
  return n.given ? std::optional<Vec3>(Vec3(n.vector[0], n.vector[1], n.vector[2])) : std::nullopt;
}

// Every given override key of one named section, for the run's assumptions list.
void list_given(const Case& c, const std::string& base, std::vector<std::string>& out) {
  for (const CaseNode& n : c.node(base).children)
    if (n.given) out.push_back(n.path);
}

OccupantOverrides read_occupant_overrides(const Case& c, const OccupantModel& occ, std::vector<std::string>& given) {
  OccupantOverrides o;
  for (int s = 0; s < kNumSegments; ++s) {
    const std::string base = fmt::format("occupant.segments.{}", kSegmentLayout[static_cast<std::size_t>(s)].name);
    SegmentOverride& so = o.segments[static_cast<std::size_t>(s)];
    so.mass = given_number(c, base + ".mass");
    so.inertia = given_vector(c, base + ".inertia");
    so.mass_center_shift = given_vector(c, base + ".mass_center_shift");
    list_given(c, base, given);
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const std::string base = fmt::format("occupant.joints_override.{}", kJointNames[static_cast<std::size_t>(j)]);
    JointOverride& jo = o.joints[static_cast<std::size_t>(j)];
    jo.center_in_parent = given_vector(c, base + ".center_in_parent");
    jo.center_in_child = given_vector(c, base + ".center_in_child");
    jo.lower_limit = given_number(c, base + ".lower_limit");
    jo.upper_limit = given_number(c, base + ".upper_limit");
    jo.limit_positive = given_vector(c, base + ".limit_positive");
    jo.limit_negative = given_vector(c, base + ".limit_negative");
    jo.stop_stiffness = given_number(c, base + ".stop_stiffness");
    jo.stop_onset = given_number(c, base + ".stop_onset");
    jo.stop_damping = given_number(c, base + ".stop_damping");
    jo.damping = given_number(c, base + ".damping");
    jo.friction_torque = given_number(c, base + ".friction_torque");
    jo.friction_rate = given_number(c, base + ".friction_rate");
    // Keys that only one joint type has (the joint types are fixed: docs/dynamics.md).
    const bool hinge = kSegmentLayout[static_cast<std::size_t>(j + 1)].type == JointType::kHinge;
    const std::vector<std::string> other_type_keys =
        hinge ? std::vector<std::string>{"limit_positive", "limit_negative"} : std::vector<std::string>{"lower_limit"};
    for (const std::string& k : other_type_keys)
      if (c.node(base + "." + k).given)
        c.fail(base + "." + k, fmt::format("{} is a {} joint; {} applies to {} joints only",
                                           kJointNames[static_cast<std::size_t>(j)], hinge ? "hinge" : "ball", k,
                                           hinge ? "ball" : "hinge"));
    list_given(c, base, given);
  }
  o.surfaces.resize(occ.surfaces.size());
  for (std::size_t k = 0; k < occ.surfaces.size(); ++k) {
    const BodySurface& b = occ.surfaces[k];
    const std::string base = fmt::format("occupant.surfaces.{}", b.name);
    SurfaceOverride& so = o.surfaces[k];
    so.semi_axes = given_vector(c, base + ".semi_axes");
    so.radius = given_number(c, base + ".radius");
    so.half_length = given_number(c, base + ".half_length");
    so.offset = given_vector(c, base + ".offset");
    const std::string bad = surface_override_mismatch(b, so);
    if (!bad.empty()) {
      const char* shape = b.shape == ContactShape::kEllipsoid ? "an ellipsoid (give semi_axes)"
                          : b.shape == ContactShape::kSphere  ? "a sphere (give radius)"
                                                              : "a cylinder (give radius and half_length)";
      c.fail(base + "." + bad, fmt::format("the {} surface is {}", b.name, shape));
    }
    list_given(c, base, given);
  }
  return o;
}

// A given override value with its SI unit, for the assumptions list.
std::string override_value(const CaseNode& n) {
  const std::string unit = si_unit(n.field->dimension);
  const std::string u = unit.empty() ? "" : " " + unit;
  const bool angle = n.field->dimension == dim::kAngle;
  constexpr double deg = 180.0 / kPi;
  if (n.field->kind == FieldKind::vector3)
    return fmt::format("[{:.6g}, {:.6g}, {:.6g}]{}", n.vector[0], n.vector[1], n.vector[2], u) +
           (angle ? fmt::format(" ([{:.6g}, {:.6g}, {:.6g}] deg)", n.vector[0] * deg, n.vector[1] * deg, n.vector[2] * deg) : "");
  return fmt::format("{:.6g}{}", n.number, u) + (angle ? fmt::format(" ({:.6g} deg)", n.number * deg) : "");
}

// The body surfaces named in cabin.airbags[k].surfaces: names and the groups arms, legs, all.
std::vector<int> airbag_surfaces(const Case& c, const std::string& key, const ContactModel& cm) {
  std::vector<std::string> names;
  for (const ContactSurface& s : cm.surfaces) names.push_back(s.name);
  std::vector<int> out;
  auto add = [&](int i) {
    if (std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  };
  auto add_prefixed = [&](std::initializer_list<const char*> prefixes) {
    for (int i = 0; i < static_cast<int>(names.size()); ++i)
      for (const char* pre : prefixes)
        if (names[static_cast<std::size_t>(i)].rfind(pre, 0) == 0) add(i);
  };
  std::istringstream words(c.text(key));
  std::string w;
  while (words >> w) {
    if (w == "all") {
      for (int i = 0; i < static_cast<int>(names.size()); ++i) add(i);
    } else if (w == "arms") {
      add_prefixed({"upper_arm_", "elbow_", "forearm_", "hand_"});
    } else if (w == "legs") {
      add_prefixed({"thigh_", "knee_", "leg_", "foot_"});
    } else {
      const auto it = std::find(names.begin(), names.end(), w);
      if (it == names.end()) {
        std::vector<std::string> words_known = names;
        for (const char* g : {"arms", "legs", "all"}) words_known.emplace_back(g);
        const std::string near = closest_match(w, words_known);
        c.fail(key, fmt::format("no body surface '{}'{}; expected surface names or arms, legs, all", w,
                                near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
      }
      add(static_cast<int>(it - names.begin()));
    }
  }
  if (out.empty()) c.fail(key, "names no body surface; expected surface names or arms, legs, all");
  std::sort(out.begin(), out.end());
  return out;
}

// Inflatable restraints (cabin.airbags): a deployed face fixed to the aircraft, absent before its
// trigger time (contact/inflatable_restraint.hpp).
void compile_airbags(const Case& c, Model& m) {
  const CaseNode& bags = c.node("cabin.airbags");
  ContactModel& cm = m.contact;
  for (std::size_t k = 0; k < bags.children.size(); ++k) {
    const std::string base = fmt::format("cabin.airbags[{}]", k);
    InflatableRestraint bag;
    bag.surface = cabin_plane_geometry(c, base);
    bag.name = contact_plane_name(c, base, cm);
    bag.trigger_time = c.number(base + ".trigger_time");
    bag.curve = compile_curve(c, base);
    bag.friction.coefficient = c.number(base + ".friction");
    const std::vector<int> surfaces = airbag_surfaces(c, base + ".surfaces", cm);
    m.airbag_planes.push_back(add_inflatable_restraint(cm, bag, surfaces));
  }
}

}  // namespace

void compile_occupant_and_seat(const Case& c, Model& m) {
  // ---- occupant (category 7) --------------------------------------------------------------
  m.occupant_type = c.text("occupant.type");
  const OccupantKind kind = m.occupant_type == "human_50th" ? OccupantKind::kHuman50Male : OccupantKind::kHybrid2Dummy50;
  std::string joints = c.text("occupant.joints");
  if (joints == "auto") joints = kind == OccupantKind::kHuman50Male ? "human" : "dummy";
  m.occupant = make_occupant(kind, joints == "human" ? JointKind::kHuman : JointKind::kDummy);
  if (c.present("occupant.stature") || c.present("occupant.mass")) {
    const double stature = c.present("occupant.stature") ? c.number("occupant.stature") : m.occupant.stature;
    const double mass = c.present("occupant.mass") ? c.number("occupant.mass") : total_mass(m.occupant);
    m.occupant = scale_occupant(m.occupant, stature, mass);
  }
  std::vector<std::string> overridden;
  const OccupantOverrides overrides = read_occupant_overrides(c, m.occupant, overridden);
  if (!overridden.empty()) {
    apply_occupant_overrides(m.occupant, overrides);
    for (const std::string& key : overridden)
      m.assumptions.push_back({key, override_value(c.node(key)), "given in the case: overrides the built-in value"});
    bool body = false;
    for (const std::string& key : overridden)
      body = body || key.rfind("occupant.segments.", 0) == 0 || key.find(".center_in_") != std::string::npos;
    if (body)
      m.assumptions.push_back({"occupant.overrides.joint_resistance", "",
                               "joint limits, stop stiffness and damping and the dummy constant moment re-derived "
                               "from the overridden segments (docs/occupants.md §4), then any joints_override values"});
  }
  validate_occupant(c, m.occupant);  // before contacts and the placement below use it
  for (const auto& a : m.occupant.assumptions)
    m.assumptions.push_back({std::string(a.tag), "", std::string(a.text)});
  m.settle_time = c.number("occupant.settle_time");
  SeatedPosture& p = m.posture;
  p.pelvis_pitch = c.number("occupant.position.pelvis_pitch");
  p.chest_pitch = c.number("occupant.position.chest_pitch");
  p.head_pitch = c.number("occupant.position.head_pitch");
  p.neck_pitch = 0.5 * (p.chest_pitch + p.head_pitch);
  p.upper_arm_pitch = c.number("occupant.position.upper_arm_pitch");
  p.forearm_pitch = c.number("occupant.position.forearm_pitch");
  p.thigh_pitch = c.number("occupant.position.thigh_pitch");
  p.leg_pitch = c.number("occupant.position.leg_pitch");

  // ---- rigid seat (category 6): pan, back and floor planes in aircraft axes ------------------
  RigidSeat& s = m.seat;
  const auto rp = c.vector("seat.reference_point");
  s.reference_point = Vec3(rp[0], rp[1], rp[2]);
  s.pan_angle = c.number("seat.pan_angle");
  s.back_angle = c.number("seat.back_angle");
  s.pan_length = c.number("seat.pan_length");
  s.back_height = c.number("seat.back_height");
  s.width = c.number("seat.width");
  s.floor_height = c.number("seat.floor_height");
  const Vec3 fwd(std::cos(s.pan_angle), 0, std::sin(s.pan_angle));   // along the pan, forward
  const Vec3 up(-std::sin(s.back_angle), 0, std::cos(s.back_angle));  // along the back, upward
  const Plane pan = rectangle(s.reference_point + 0.5 * s.pan_length * fwd, Vec3(-fwd.z(), 0, fwd.x()), fwd,
                              0.5 * s.pan_length, 0.5 * s.width);
  const Plane back = rectangle(s.reference_point + 0.5 * s.back_height * up, Vec3(up.z(), 0, -up.x()), up,
                               0.5 * s.back_height, 0.5 * s.width);
  Plane floor;
  floor.point = s.reference_point - Vec3(0, 0, s.floor_height);
  floor.normal = Vec3::UnitZ();

  // ---- cushions and floor (category 4) --------------------------------------------------------
  ContactModel& cm = m.contact;
  cm.segment_count = kNumSegments;
  for (const BodySurface& b : m.occupant.surfaces)
    add_surface(cm, std::string(b.name), to_shape(b), b.segment, b.offset, b.orientation.toRotationMatrix());
  s.pan_plane = add_plane(cm, "seat_pan", pan);
  s.back_plane = add_plane(cm, "seat_back", back);
  s.floor_plane = add_plane(cm, "floor", floor);
  const bool at_mass_center = c.text("occupant.force_application") == "mass_center";
  struct PlaneSpec {
    int plane;
    const char* key;
  };
  for (const PlaneSpec ps : {PlaneSpec{s.pan_plane, "cushions.pan"}, PlaneSpec{s.back_plane, "cushions.back"},
                             PlaneSpec{s.floor_plane, "cushions.floor"}}) {
    const ForceDeflectionCurve curve = compile_curve(c, ps.key);
    for (int i = 0; i < static_cast<int>(cm.surfaces.size()); ++i) {
      ContactPair pair;
      pair.surface = i;
      pair.plane = ps.plane;
      pair.curve = curve;
      pair.friction.coefficient = c.number(std::string(ps.key) + ".friction");
      if (at_mass_center) {
        const bool pelvis_on_pan = ps.plane == s.pan_plane && cm.surfaces[static_cast<std::size_t>(i)].segment == 0;
        pair.application = pelvis_on_pan ? ForceApplication::reference_point : ForceApplication::mass_center;
        pair.reference_point = pelvis_on_pan ? 0 : -1;
      }
      add_pair(cm, pair);
    }
    if (!c.node(std::string(ps.key) + ".force_deflection").given)
      m.assumptions.push_back({std::string(ps.key) + ".force_deflection",
                               ps.plane == s.floor_plane ? "2 mm 200 N, 5 mm 1 kN, 10 mm 10 kN" : "10 mm 200 N, 50 mm 1.2 kN, 65 mm 10 kN",
                               ps.plane == s.floor_plane
                                   ? "assumption: a shoe heel on a rigid floor carries a standing weight in about 5 mm"
                                   : "data.md 5.2 [D]: 75 mm polyurethane bottom cushion, three-point form"});
  }
  m.assumptions.push_back({"injury.head_strike_speed", "1 m/s",
                           "assumption: a head contact is a strike (HIC over its interval) when it begins at 1 m/s or more"});
  compile_cabin(c, m);
  compile_airbags(c, m);
  for (std::string_view a : contact_assumptions()) m.assumptions.push_back({"contact", "", std::string(a)});
  try {
    check_contact_model(cm);
  } catch (const std::invalid_argument& e) {
    c.fail("seat", e.what());
  }

  // ---- initial position (paper Fig. 9): place the posture with the pelvis at the origin, then
  // move it so the lowest body surface just touches the pan and the rearmost the back. The
  // settling before t = 0 then lets the weight load the cushions.
  OccupantData d;
  place_seated(m.occupant, m.posture, d);
  for (int iter = 0; iter < 3; ++iter) {
    const double dz_pan = clearance(m, d, pan, {Segment::kPelvis, Segment::kThighL, Segment::kThighR});
    const double dx_back = clearance(m, d, back, {Segment::kPelvis, Segment::kChest});
    // Solve n_pan . delta = -dz_pan, n_back . delta = -dx_back for delta in the X-Z plane.
    Eigen::Matrix2d a;
    a << pan.normal.x(), pan.normal.z(), back.normal.x(), back.normal.z();
    const Eigen::Vector2d rhs(-dz_pan, -dx_back);
    const Eigen::Vector2d delta = a.fullPivLu().solve(rhs);
    m.posture.pelvis_position += Vec3(delta.x(), 0, delta.y());
    place_seated(m.occupant, m.posture, d);
  }
  // No body surface may start inside a cabin plane (it would be expelled with a huge force) nor
  // inside the deployed face of an airbag it is paired with (it would be behind the face).
  auto check_start_outside = [&](int plane, const std::string& key, const char* what) {
    const ContactPlane& cp = m.contact.planes[static_cast<std::size_t>(plane)];
    for (const ContactPair& pair : m.contact.pairs) {
      if (pair.plane != plane) continue;
      const BodySurface& b = m.occupant.surfaces[static_cast<std::size_t>(pair.surface)];
      const auto i = static_cast<std::size_t>(b.segment);
      RigidMotion body;
      body.position = d.position[i] + d.rotation[i] * b.offset;
      body.rotation = d.rotation[i] * b.orientation.toRotationMatrix();
      const PlanePenetration pen = compute_plane_penetration(to_shape(b), body, cp.plane, RigidMotion{});
      if (pen.depth > 1e-3 && pen.inside_bounds)
        c.fail(key, fmt::format("the occupant's {} starts {:.0f} mm inside {} '{}'; move the plane", b.name,
                                pen.depth * 1e3, what, cp.name));
    }
  };
  for (std::size_t k = 0; k < m.cabin_planes.size(); ++k)
    check_start_outside(m.cabin_planes[k], fmt::format("cabin.planes[{}].point", k), "cabin plane");
  for (std::size_t k = 0; k < m.airbag_planes.size(); ++k)
    check_start_outside(m.airbag_planes[k], fmt::format("cabin.airbags[{}].point", k), "the deployed face of airbag");
  const double feet = clearance(m, d, floor, {Segment::kLegL, Segment::kLegR});
  if (feet < -0.005)
    c.fail("seat.floor_height", fmt::format("the feet would start {:.0f} mm below the floor: raise floor_height or "
                                            "change occupant.position.leg_pitch / thigh_pitch", -feet * 1e3));
}

}  // namespace seatsim
