#include "io/schema.hpp"

#include <fmt/format.h>

#include <sstream>

#include "dynamics/occupant_model.hpp"
#include "occupant/builtin_occupants.hpp"

namespace seatsim {
namespace {

Field section(std::string key, std::string doc, std::vector<Field> children) {
  Field f;
  f.key = std::move(key);
  f.kind = FieldKind::section;
  f.doc = std::move(doc);
  f.children = std::move(children);
  return f;
}
Field list(std::string key, std::string doc, std::vector<Field> item) {
  Field f = section(std::move(key), std::move(doc), std::move(item));
  f.kind = FieldKind::list;
  return f;
}
// A child in a braced list, moved out of it: an initializer_list's elements are const, and
// copying every subtree once per level of nesting was half the cost of building the schema.
// (A mutable member of a const object may be modified.)
struct Child {
  mutable Field field;
  Child(Field f) : field(std::move(f)) {}  // implicit: the lists hold Fields
};
std::vector<Field> take(std::initializer_list<Child> children) {
  std::vector<Field> v;
  v.reserve(children.size());
  for (const Child& c : children) v.push_back(std::move(c.field));
  return v;
}
// The braced-list forms (preferred over the vector ones for a braced argument).
Field section(std::string key, std::string doc, std::initializer_list<Child> children) {
  return section(std::move(key), std::move(doc), take(children));
}
Field list(std::string key, std::string doc, std::initializer_list<Child> item) {
  return list(std::move(key), std::move(doc), take(item));
}
Field quantity(std::string key, Dimension d, std::optional<std::string> def, std::string doc) {
  Field f;
  f.key = std::move(key);
  f.kind = FieldKind::quantity;
  f.dimension = d;
  f.default_text = std::move(def);
  f.doc = std::move(doc);
  return f;
}
Field positive(Field f) {
  f.positive = true;
  return f;
}
Field bounded(Field f, std::optional<double> lo, std::optional<double> hi) {
  f.min = lo;
  f.max = hi;
  return f;
}
Field vector3(std::string key, Dimension d, std::optional<std::string> def, std::string doc) {
  Field f = quantity(std::move(key), d, std::move(def), std::move(doc));
  f.kind = FieldKind::vector3;
  return f;
}
Field choice(std::string key, std::vector<std::string> choices, std::optional<std::string> def, std::string doc) {
  Field f;
  f.key = std::move(key);
  f.kind = FieldKind::choice;
  f.choices = std::move(choices);
  f.default_text = std::move(def);
  f.doc = std::move(doc);
  return f;
}
Field boolean(std::string key, bool def, std::string doc) {
  Field f;
  f.key = std::move(key);
  f.kind = FieldKind::boolean;
  f.default_text = def ? "true" : "false";
  f.doc = std::move(doc);
  return f;
}
Field integer(std::string key, std::string def, std::string doc) {
  Field f;
  f.key = std::move(key);
  f.kind = FieldKind::integer;
  f.default_text = std::move(def);
  f.doc = std::move(doc);
  return f;
}
Field text(std::string key, std::optional<std::string> def, std::string doc) {
  Field f;
  f.key = std::move(key);
  f.kind = FieldKind::text;
  f.default_text = std::move(def);
  f.doc = std::move(doc);
  return f;
}
Field table(std::string key, std::array<Dimension, 2> cols, std::array<std::string, 2> names, std::string doc) {
  Field f;
  f.key = std::move(key);
  f.kind = FieldKind::table;
  f.columns = cols;
  f.column_names = std::move(names);
  f.doc = std::move(doc);
  return f;
}

Field simulation_section() {
  return section(
      "simulation", "Simulation control (the paper's input category 1).",
      {
          positive(quantity("duration", dim::kTime, "0.2 s",
                            "Simulated time from t = 0 (at most simulation.limits.max_duration).")),
          positive(quantity("output_interval", dim::kTime, "0.5 ms",
                            "Interval of the rows of channels.csv (criteria use their own 20 kHz record).")),
          choice("integrator", {"adams_moulton", "dormand_prince"}, "adams_moulton",
                 "Adams-Moulton predictor-corrector (the paper's method; started by Dormand-Prince "
                 "steps, where the paper used RK4), or embedded Dormand-Prince 5(4)."),
          section("time_step", "Integration step bounds.",
                  {
                      positive(quantity("initial", dim::kTime, "10 us", "First step.")),
                      positive(quantity("min", dim::kTime, "1 ns", "Smallest step; below it the run fails.")),
                      positive(quantity("max", dim::kTime, "0.5 ms", "Largest step.")),
                  }),
          section("tolerance", "Local error tolerance of the step control.",
                  {
                      positive(quantity("relative", dim::kNone, "1e-6", "Relative tolerance.")),
                      positive(quantity("absolute", dim::kNone, "1e-8",
                                        "Absolute tolerance of each state in its SI unit (m, rad); the velocity states use it over 10 ms (absolute / 0.01 s, in m/s and rad/s), the belt slides 100 x it.")),
                  }),
          choice("output_units", {"SI", "English"}, "SI",
                 "Unit system of the printed summary table; files always carry the unit in each name."),
          section("outputs", "Channel groups written to channels.csv (the paper's ten output blocks).",
                  {
                      boolean("positions", true, "Block 1: segment positions and orientations."),
                      boolean("velocities", true, "Block 2: segment velocities."),
                      boolean("accelerations", true, "Block 3: segment accelerations in segment axes."),
                      boolean("restraint", true, "Block 4: webbing tensions, belt loads on pelvis and chest."),
                      boolean("cushions", true, "Block 5: cushion and floor loads."),
                      boolean("aircraft", true, "Block 6: aircraft displacement, velocity, acceleration."),
                      boolean("seat", true, "Block 7: seat deflections."),
                      boolean("floor_reactions", true, "Block 8: floor reactions."),
                      boolean("contacts", true, "Block 9: contact with the aircraft interior."),
                      boolean("injury", true, "Block 10: injury criteria."),
                      boolean("joints", true, "Joint reaction forces and moments (beyond the paper)."),
                  }),
          // Size limits (hardening, issue 11): a case beyond them is refused before the run, so a
          // typo (10 s for 0.1 s, 1 us for 1 ms) cannot fill a disk; raise them here deliberately.
          section("limits", "Size limits checked before the run; raise them to run a larger case.",
                  {
                      positive(quantity("max_duration", dim::kTime, "10 s",
                                        "Longest simulation.duration accepted (a seat crash lasts 0.1-0.3 s).")),
                      bounded(integer("max_samples", "20000000",
                                      "Most values channels.csv may hold (rows x columns; 2e7 is about 250 MB "
                                      "of text)."),
                              1.0, {}),
                  }),
      });
}

Field crash_section() {
  return section(
      "crash", "Crash conditions (category 5): the motion of the aircraft (or sled) axes.",
      {
          vector3("initial_velocity", dim::kVelocity, std::nullopt,
                  "Aircraft velocity at t = 0 in aircraft axes (x forward, y left, z up). Default: the "
                  "pulse's velocity change along the impact vector, so the aircraft stops when the pulse ends."),
          section("initial_attitude", "Aircraft attitude at t = 0 relative to the horizon (paper's Euler angles).",
                  {
                      quantity("yaw", dim::kAngle, "0 deg", "Yaw about Z."),
                      quantity("pitch", dim::kAngle, "0 deg", "Pitch about y' (positive nose down, right-hand rule about y left)."),
                      quantity("roll", dim::kAngle, "0 deg", "Roll about x''."),
                  }),
          section("initial_rates", "Aircraft angular velocity at t = 0 about aircraft axes.",
                  {
                      quantity("roll", dim::kAngularVelocity, "0 rad/s", "About x."),
                      quantity("pitch", dim::kAngularVelocity, "0 rad/s", "About y."),
                      quantity("yaw", dim::kAngularVelocity, "0 rad/s", "About z."),
                  }),
          bounded(quantity("gravity", dim::kAcceleration, "9.80665 m/s^2",
                           "Gravitational acceleration, along -Z of the inertial frame."),
                  0.0, 100.0),
          // Standard regulation tests (src/crash/standard_tests.cpp): one block, sets the pulse
          // and the aircraft attitude as the regulation states them.
          choice("standard",
                 {"14cfr23.562-test1-first-row", "14cfr23.562-test1-other-rows", "14cfr23.562-test2-first-row",
                  "14cfr23.562-test2-other-rows", "14cfr25.562-test1", "14cfr25.562-test2", "14cfr27.562-test1",
                  "14cfr27.562-test2", "14cfr29.562-test1", "14cfr29.562-test2"},
                 std::nullopt,
                 "A 14 CFR xx.562 dynamic test: the ideal triangular pulse (minimum peak at the maximum rise "
                 "time, area the minimum velocity change) along the regulation's impact vector; test 1 also "
                 "pitches the aircraft 30 deg nose down so the impact vector is vertical. Excludes "
                 "crash.pulse and crash.initial_attitude."),
          choice("standard_yaw", {"left", "right"}, std::nullopt,
                 "Test 2 only (required there): side of the 10 deg yaw. left: the impact vector points 10 deg "
                 "to the left of x (the occupant moves forward and left relative to the seat); right: to the "
                 "right. The regulation takes the side that is worse for the restraint."),
          section("pulse",
                  "A built-in deceleration pulse along the impact vector. Give two of peak, duration and "
                  "velocity_change (trapezoid: peak and durations).",
                  {
                      choice("shape", {"none", "half_sine", "triangle", "trapezoid"}, "none", "Pulse shape."),
                      positive(quantity("peak", dim::kAcceleration, std::nullopt, "Peak deceleration.")),
                      positive(quantity("duration", dim::kTime, std::nullopt, "Total duration.")),
                      positive(quantity("velocity_change", dim::kVelocity, std::nullopt,
                                        "Velocity change (area under the pulse).")),
                      bounded(quantity("rise_time", dim::kTime, std::nullopt,
                                       "Triangle: time of the peak (default duration/2). Trapezoid: onset time."),
                              0.0, {}),
                      bounded(quantity("fall_time", dim::kTime, std::nullopt, "Trapezoid: offset time (default rise_time)."),
                              0.0, {}),
                      bounded(quantity("start_time", dim::kTime, "0 s", "Time at which the pulse begins."), 0.0, {}),
                      section("direction",
                              "Direction of the impact vector (the aircraft's velocity change is opposite to "
                              "it) in aircraft axes.",
                              {
                                  quantity("azimuth", dim::kAngle, "0 deg",
                                           "From x towards y (left) in the aircraft x-y plane."),
                                  bounded(quantity("elevation", dim::kAngle, "0 deg",
                                                   "Above the x-y plane; the paper's Bell 222 test is -60 deg "
                                                   "(60 deg below the longitudinal axis)."),
                                          -1.5707963267948966, 1.5707963267948966),
                              }),
                  }),
          section("acceleration",
                  "Tabulated aircraft accelerations (any number of points, linear interpolation, zero "
                  "outside the table), added to the pulse.",
                  {
                      table("x", {dim::kTime, dim::kAcceleration}, {"time", "acceleration"}, "Along aircraft x."),
                      table("y", {dim::kTime, dim::kAcceleration}, {"time", "acceleration"}, "Along aircraft y."),
                      table("z", {dim::kTime, dim::kAcceleration}, {"time", "acceleration"}, "Along aircraft z."),
                      table("roll", {dim::kTime, dim::kAngularAcceleration}, {"time", "angular acceleration"},
                            "About aircraft x."),
                      table("pitch", {dim::kTime, dim::kAngularAcceleration}, {"time", "angular acceleration"},
                            "About aircraft y."),
                      table("yaw", {dim::kTime, dim::kAngularAcceleration}, {"time", "angular acceleration"},
                            "About aircraft z."),
                  }),
      });
}


Field cushion(std::string key, std::string doc, std::string curve, std::string rate, std::string mu) {
  Field fd = table("force_deflection", {dim::kLength, dim::kForce}, {"deflection", "force"},
                   "Loading points 1, 2, 3 of the paper's Fig. 4 (exactly three rows): elastic below "
                   "point 2, fourth-order unloading beyond it, the last slope continues beyond point 3.");
  fd.default_text = std::move(curve);
  return section(std::move(key), std::move(doc),
                 {
                     fd,
                     bounded(quantity("rate_coefficient", dim::kInverseVelocity, std::move(rate),
                                      "C of Eq. (3): F = Fs (1 + C d(delta)/dt)."),
                             0.0, {}),
                     bounded(quantity("friction", dim::kNone, std::move(mu), "Coulomb friction coefficient."), 0.0,
                             5.0),
                 });
}

// ---- occupant overrides (issue 3): one section per segment, joint and surface name, each with
// the same optional keys and no defaults (absent = the built-in value after scaling). Names are
// those of the outputs (channels.csv segment names, docs/dynamics.md joint names); an unknown name
// is an unknown key, and the parser's message lists the valid ones.
Field named_sections(std::string key, std::string doc, std::string placeholder,
                     const std::vector<std::string_view>& names, const std::vector<Field>& fields) {
  std::vector<Field> items;
  for (std::string_view n : names) items.push_back(section(std::string(n), "", fields));
  Field f = section(std::move(key), fmt::format("{} Names: {}.", doc, fmt::join(names, ", ")), std::move(items));
  f.name_placeholder = std::move(placeholder);
  return f;
}

Field occupant_segment_overrides() {
  std::vector<std::string_view> names;
  for (const SegmentLayout& l : kSegmentLayout) names.push_back(l.name);
  return named_sections(
      "segments",
      "Per-segment overrides, applied after scaling (docs/occupants.md §7); joint resistance is then "
      "re-derived from the new body unless occupant.joints_override gives it.",
      "<segment>", names,
      {
          positive(quantity("mass", dim::kMass, std::nullopt, "Segment mass.")),
          vector3("inertia", dim::kInertia, std::nullopt,
                  "Principal moments of inertia about the mass centre along the segment axes [Ixx, Iyy, Izz] "
                  "(each > 0, triangle inequality)."),
          vector3("mass_center_shift", dim::kLength, std::nullopt,
                  "Moves the mass centre by this vector in segment axes; joint centres and contact surfaces "
                  "stay where they are on the segment."),
      });
}

Field occupant_joint_overrides() {
  std::vector<std::string_view> names(kJointNames.begin(), kJointNames.end());
  const double pi = 3.141592653589793;
  return named_sections(
      "joints_override",
      "Per-joint overrides (joint centres and the joint resistance of the paper's R), applied after scaling "
      "and after any re-derivation.",
      "<joint>", names,
      {
          vector3("center_in_parent", dim::kLength, std::nullopt, "Joint centre from the parent segment's mass centre, parent axes."),
          vector3("center_in_child", dim::kLength, std::nullopt, "Joint centre from the child segment's mass centre, child axes."),
          bounded(quantity("lower_limit", dim::kAngle, std::nullopt,
                           "Hinge joints (lower_neck, elbows, knees): lower limit angle from the reference position."),
                  -pi, pi),
          bounded(quantity("upper_limit", dim::kAngle, std::nullopt,
                           "Hinge: upper limit angle. Ball joint: the cone angle of the relative rotation."),
                  -pi, pi),
          vector3("limit_positive", dim::kAngle, std::nullopt,
                  "Ball joints: per-axis limits of the rotation-vector components for positive values (x lateral "
                  "bend / roll, y flexion, z axial rotation); with limit_negative, replaces the cone."),
          vector3("limit_negative", dim::kAngle, std::nullopt, "Ball joints: per-axis limits for negative values."),
          bounded(quantity("stop_stiffness", dim::kRotationalStiffness, std::nullopt, "Stiffness beyond the limit."),
                  0.0, {}),
          positive(quantity("stop_onset", dim::kAngle, std::nullopt, "Width of the quadratic onset of the stop.")),
          bounded(quantity("stop_damping", dim::kRotationalDamping, std::nullopt, "Dashpot of the stop (while in it)."),
                  0.0, {}),
          bounded(quantity("damping", dim::kRotationalDamping, std::nullopt, "Viscous damping on the joint rate."),
                  0.0, {}),
          bounded(quantity("friction_torque", dim::kMoment, std::nullopt,
                           "Constant resisting moment in the normal range (dummy joint-tightening torque; 0 for "
                           "human joints)."),
                  0.0, {}),
          positive(quantity("friction_rate", dim::kAngularVelocity, std::nullopt,
                            "Joint rate over which the constant moment is regularised (tanh).")),
      });
}

Field occupant_surface_overrides() {
  std::vector<std::string_view> names(kBuiltinSurfaceNames.begin(), kBuiltinSurfaceNames.end());
  return named_sections(
      "surfaces",
      "Contact surface overrides (docs/occupants.md §3), applied after scaling and after any mass-centre "
      "shift; give only the keys of the surface's shape.",
      "<surface>", names,
      {
          vector3("semi_axes", dim::kLength, std::nullopt, "Ellipsoids: semi-axes along the surface axes."),
          positive(quantity("radius", dim::kLength, std::nullopt, "Spheres and the neck cylinder: radius.")),
          positive(quantity("half_length", dim::kLength, std::nullopt, "The neck cylinder: half length.")),
          vector3("offset", dim::kLength, std::nullopt, "Centre from the segment's mass centre, segment axes."),
      });
}

Field occupant_section() {
  return section(
      "occupant", "Occupant description (category 7).",
      {
          choice("type", {"hybrid2_50th", "human_50th"}, "hybrid2_50th",
                 "Built-in occupant: 50th-percentile Part 572 (Hybrid II) dummy or 50th-percentile civilian male."),
          choice("joints", {"auto", "dummy", "human"}, "auto",
                 "Joint model (paper, Joint Resistance); auto: dummy joints for the dummy, human for the human."),
          positive(quantity("stature", dim::kLength, std::nullopt,
                            "Scale the occupant to this stature (lengths by the stature ratio).")),
          positive(quantity("mass", dim::kMass, std::nullopt,
                            "Scale the occupant to this mass (masses by the mass ratio, inertias by m L^2).")),
          section("position",
                  "Initial seated position (paper Fig. 9): pitch of each segment about Y from the reference "
                  "position (upright torso, upper arms along the torso, forearms and thighs horizontal, lower "
                  "legs vertical); positive leans the segment's top forward. The seat then loads the cushions.",
                  {
                      quantity("pelvis_pitch", dim::kAngle, "0 deg", "Lower torso."),
                      quantity("chest_pitch", dim::kAngle, "0 deg", "Upper torso."),
                      quantity("head_pitch", dim::kAngle, "0 deg", "Head (the neck takes the mean of chest and head)."),
                      quantity("upper_arm_pitch", dim::kAngle, "0 deg", "Upper arms."),
                      quantity("forearm_pitch", dim::kAngle, "0 deg", "Forearms."),
                      quantity("thigh_pitch", dim::kAngle, "0 deg", "Thighs."),
                      quantity("leg_pitch", dim::kAngle, "0 deg", "Lower legs."),
                  }),
          bounded(quantity("settle_time", dim::kTime, "0.2 s",
                           "Time the occupant is let settle under gravity into the seat before t = 0."),
                  0.0, 5.0),
          choice("force_application", {"contact_point", "mass_center"}, "contact_point",
                 "Where cushion forces act: at the contact point (moments included) or, as the paper did, at "
                 "the segment mass centre (the pan force on the pelvis midway between the hip joints)."),
          occupant_segment_overrides(),
          occupant_joint_overrides(),
          occupant_surface_overrides(),
      });
}

Field required(Field f) {
  f.required = true;
  return f;
}

// The finite-element seat (paper, "Seat Model", Fig. 7) and the energy absorber. Node lists are
// text: node names separated by spaces or commas.
Field seat_structure_section() {
  return section(
      "structure",
      "Finite-element seat (seat.type finite_element): 3D beams with plastic hinges at their ends, pan "
      "membranes, rigid links and floor attachments, in aircraft axes (x forward, y left, z up). The pan and "
      "back cushion planes above keep their geometry and move with the seat's deflection.",
      {
          list("materials", "Isotropic elastic-perfectly plastic materials.",
               {
                   required(text("name", std::nullopt, "Name used by beams and membranes.")),
                   required(positive(quantity("youngs_modulus", dim::kPressure, std::nullopt, "E."))),
                   bounded(quantity("poisson_ratio", dim::kNone, "0.33", "nu."), 0.0, 0.4999),
                   required(positive(quantity("yield_strength", dim::kPressure, std::nullopt,
                                              "sigma_y (tension = compression); fully plastic moment sigma_y Z."))),
                   bounded(quantity("density", dim::kDensity, "2700 kg/m^3", "rho (static strength: the frame's own inertia)."),
                           0.0, {}),
               }),
          list("sections", "Beam cross-sections by geometry; area, second moments, torsion constant and plastic moduli "
                           "are computed from the dimensions (docs/seat.md).",
               {
                   required(text("name", std::nullopt, "Name used by beams.")),
                   required(choice("shape", {"round_tube", "rectangular_tube", "solid_round", "solid_rectangle", "channel", "angle"},
                                   std::nullopt, "Section shape.")),
                   positive(quantity("diameter", dim::kLength, std::nullopt, "round_tube, solid_round: outside diameter.")),
                   positive(quantity("wall", dim::kLength, std::nullopt, "round_tube, rectangular_tube: wall thickness.")),
                   positive(quantity("width", dim::kLength, std::nullopt, "rectangular_tube, solid_rectangle: along local y.")),
                   positive(quantity("height", dim::kLength, std::nullopt,
                                     "rectangular_tube, solid_rectangle, channel: along local z.")),
                   positive(quantity("flange_width", dim::kLength, std::nullopt, "channel: flange width along y.")),
                   positive(quantity("web_thickness", dim::kLength, std::nullopt, "channel: web thickness.")),
                   positive(quantity("flange_thickness", dim::kLength, std::nullopt, "channel: flange thickness.")),
                   positive(quantity("leg_y", dim::kLength, std::nullopt, "angle: leg along y.")),
                   positive(quantity("leg_z", dim::kLength, std::nullopt, "angle: leg along z.")),
                   positive(quantity("thickness", dim::kLength, std::nullopt, "angle: leg thickness.")),
               }),
          list("nodes", "Nodes.",
               {
                   required(text("name", std::nullopt, "Unique name (outputs use it).")),
                   required(vector3("position", dim::kLength, std::nullopt, "Aircraft axes.")),
               }),
          list("beams", "3D Euler-Bernoulli beam elements, 6 DOF per node.",
               {
                   required(text("nodes", std::nullopt, "The two end nodes, e.g. \"pan_00 pan_10\".")),
                   required(text("section", std::nullopt, "Section name.")),
                   required(text("material", std::nullopt, "Material name.")),
                   vector3("orientation", dim::kNone, "[0, 0, 1]",
                           "Any vector in the local x-y plane, not along the beam (fixes local y and z)."),
               }),
          list("membranes", "Seat-pan membranes: constant-strain triangles (in-plane diaphragm).",
               {
                   required(text("nodes", std::nullopt, "The three nodes.")),
                   required(text("material", std::nullopt, "Material name (E, nu).")),
                   required(positive(quantity("thickness", dim::kLength, std::nullopt, "Sheet thickness."))),
               }),
          list("rigid_links", "Rigid links (the seat-back crossmember): the slave moves with the master as a rigid body.",
               {
                   required(text("master", std::nullopt, "Master node.")),
                   required(text("slave", std::nullopt, "Slave node.")),
               }),
          list("supports", "Floor attachments.",
               {
                   required(text("node", std::nullopt, "Attached node.")),
                   text("fixed", "ux uy uz rx ry rz",
                        "DOFs held by the floor, from ux uy uz rx ry rz (a pinned stud: ux uy uz)."),
               }),
          text("pan_nodes", std::nullopt,
               "Pan nodes over which the pan cushion load is spread (nine nearest the occupant, paper). Required "
               "for a finite_element seat."),
          text("back_left_nodes", std::nullopt, "Left back side member, bottom to top. Required for a finite_element seat."),
          text("back_right_nodes", std::nullopt, "Right back side member, bottom to top. Required for a finite_element seat."),
          text("pan_plane_nodes", std::nullopt,
               "Nodes whose deflection moves the pan cushion plane (rigid fit); absent: pan_nodes."),
          text("back_plane_nodes", std::nullopt,
               "Nodes whose deflection moves the back cushion plane; absent: both back side members."),
          section("anchor_nodes", "Belt anchors carried by the seat: the node each rides on (absent: on the airframe).",
                  {
                      text("A1", std::nullopt, "Node carrying A1."),
                      text("A2", std::nullopt, "Node carrying A2."),
                      text("A3", std::nullopt, "Node carrying A3 (paper: shoulder harness on the crossmember)."),
                      text("A4", std::nullopt, "Node carrying A4."),
                  }),
          text("output_nodes", "", "Nodes whose deflections are written (channels seat_<node>_dx_m ...)."),
          section("floor_deformation",
                  "14 CFR xx.562 test 2 floor-deformation preload (25.562(b)(2)): the floor rails or fittings "
                  "misaligned by at least 10 deg vertically (pitch), one of them rolled 10 deg. Applied event to event "
                  "to the unloaded seat before settling (plastic hinges may form) and held through the run; "
                  "deflections and floor reactions include it. Either rail may be absent. A crash.standard test 2 "
                  "applies it by itself when no rail is listed: the left rail's supports (y > 0) pitched, the right "
                  "rail's (y < 0) rolled, each through its rearmost fitting (docs/seat.md).",
                  {
                      choice("apply", {"auto", "off"}, "auto",
                             "auto: applied when a rail's supports are listed, or with the default rails for a "
                             "crash.standard test 2; off: never (a test 2 is then run without it, stated in "
                             "assumptions)."),
                      section("pitch", "The rail whose fittings turn about the aircraft y axis (out of parallel vertically).",
                              {
                                  text("supports", std::nullopt,
                                       "Support nodes of that rail; they turn through the first listed one (the pivot)."),
                                  bounded(quantity("angle", dim::kAngle, "10 deg",
                                                   "Right-hand about +y: positive turns fittings forward of the pivot "
                                                   "down. The regulation: at least 10 deg, the critical sense."),
                                          -1.5707963267948966, 1.5707963267948966),
                              }),
                      section("roll", "The rail whose fittings turn about the aircraft x axis through the first listed "
                                      "support (its own line: only held rotations and off-line supports move).",
                              {
                                  text("supports", std::nullopt,
                                       "Support nodes of that rail; they turn through the first listed one (the pivot)."),
                                  bounded(quantity("angle", dim::kAngle, "10 deg",
                                                   "Right-hand about +x (forward): positive turns the fittings' tops "
                                                   "to the right (-y). The regulation: 10 deg."),
                                          -1.5707963267948966, 1.5707963267948966),
                              }),
                      choice("translations", {"linearized", "exact"}, "linearized",
                             "Prescribed translations of the turned fittings: linearized theta x r (the rigid motion of "
                             "the small-displacement analysis: turning supports alone strains nothing) or exact "
                             "(R - I) r (the fittings' true positions; the linear analysis reads the second-order part "
                             "(1 - cos theta) r, 1.5 % at 10 deg, as strain)."),
                  }),
          section("coupling", "How often the seat is analysed (paper, Solution Procedure).",
                  {
                      choice("mode", {"load_increments", "every_step"}, "load_increments",
                             "load_increments: the paper's economy, a new analysis when a load on the seat has changed "
                             "by the increment; every_step: after every accepted integration step."),
                      positive(quantity("load_increment", dim::kForce, "200 N",
                                        "Change of any load group (pan, back, each anchor, absorber) that triggers an analysis.")),
                      positive(quantity("yielded_increment", dim::kForce, "50 N",
                                        "The increment once a plastic hinge has formed (smaller, as the paper).")),
                      positive(quantity("tolerance", dim::kLength, "0.01 mm",
                                        "Each analysis iterates seat and occupant loads (occupant frozen) until no cushion-plane "
                                        "point within the seat's size and no seat anchor moves by more than this between iterates.")),
                      bounded(integer("max_iterations", "30",
                                      "Cap on the iterations of one analysis (then the iterate closest to the fixed point is kept; counted in summary.json)."),
                              1.0, 1000.0),
                  }),
      });
}

Field energy_absorber_section() {
  return section(
      "energy_absorber",
      "Energy absorber between the stroking seat (pan, back and the anchors it carries) and the structure "
      "(paper: tension or compression, operating load and stroke limit). The stroking part has mass and one "
      "degree of freedom integrated with the occupant.",
      {
          choice("type", {"none", "compression", "tension"}, "none", "Working sense of the device; none: no absorber."),
          positive(quantity("operating_load", dim::kForce, std::nullopt, "Stroking load (when no load_stroke table).")),
          table("load_stroke", {dim::kLength, dim::kForce}, {"stroke", "load"},
                "Optional stroking load against plastic stroke (held past its ends)."),
          positive(quantity("stroke_limit", dim::kLength, std::nullopt, "Stroke available before the device bottoms out.")),
          vector3("direction", dim::kNone, "[0, 0, -1]",
                  "Direction the seat moves when stroking, aircraft axes (default downward)."),
          positive(quantity("stroking_mass", dim::kMass, std::nullopt, "Mass of the stroking seat (pan, bucket, back).")),
          bounded(quantity("rate_coefficient", dim::kInverseVelocity, "0 s/m", "C of F = F_op (1 + C ds/dt)."), 0.0, {}),
          positive(quantity("onset_stiffness", dim::kStiffness, std::nullopt,
                            "Elastic onset before stroking (default 2 MN/m, listed in assumptions).")),
          positive(quantity("bottoming_stiffness", dim::kStiffness, std::nullopt,
                            "Stiffness of the stop after the stroke limit (default 50 MN/m, listed in assumptions).")),
          text("anchors", "", "Belt anchors carried by the stroking seat, e.g. \"A1 A2 A3\"."),
          text("node", std::nullopt,
               "Finite-element seat: the structure node the absorber and its guides bear on (required there)."),
      });
}

Field seat_section() {
  return section(
      "seat",
      "Seat design data (category 6): rigid (pan and back planes fixed to the aircraft) or finite_element "
      "(seat.structure); either may carry an energy absorber.",
      {
          choice("type", {"rigid", "finite_element"}, "rigid", "Seat model."),
          vector3("reference_point", dim::kLength, "[0, 0, 0]",
                  "Seat reference point: where the pan and back cushion surfaces meet at the centreline, "
                  "aircraft axes."),
          quantity("pan_angle", dim::kAngle, "0 deg", "Pan cushion surface angle, front edge up positive."),
          quantity("back_angle", dim::kAngle, "0 deg", "Back cushion surface angle from vertical, reclined aft positive."),
          positive(quantity("pan_length", dim::kLength, "0.5 m", "Pan cushion surface depth, from the reference point forward.")),
          positive(quantity("back_height", dim::kLength, "0.8 m", "Back cushion surface height from the reference point.")),
          positive(quantity("width", dim::kLength, "0.5 m", "Width of pan and back.")),
          positive(quantity("floor_height", dim::kLength, "0.43 m",
                            "Height of the reference point above the floor plane.")),
          seat_structure_section(),
          energy_absorber_section(),
      });
}

Field cushions_section() {
  // Defaults: data.md 5.2, a 75 mm polyurethane bottom cushion in the three-point form (an
  // engineering estimate [D]; listed in the run's assumptions when used).
  const std::string foam = "{units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}";
  return section(
      "cushions", "Cushion properties (category 4).",
      {
          cushion("pan", "Seat pan cushion.", foam, "0 s/m", "0.5"),
          cushion("back", "Seat back cushion.", foam, "0 s/m", "0.5"),
          // The floor: a shoe heel on a rigid floor; about 5 mm to carry a standing person's weight.
          cushion("floor", "Floor under the feet.", "{units: [mm, N], points: [[2, 200], [5, 1000], [10, 10000]]}",
                  "0 s/m", "0.5"),
      });
}


Field restraint_section() {
  Field strain = table("force_strain", {dim::kNone, dim::kForce}, {"strain", "force"},
                       "Webbing loading points 1, 2, 3 (exactly three rows) of force against strain; unloading "
                       "with the hysteresis of the paper's Fig. 4.");
  // data.md 5.1 [R]/[D]: polyester webbing about 8 % elongation at 11.1 kN, taken linear.
  strain.default_text = "{units: ['%', N], points: [[2, 2780], [4, 5560], [8, 11120]]}";
  return section(
      "restraint", "Restraint system (category 3): lap belt, diagonal shoulder belt or double harness.",
      {
          choice("type", {"none", "lap", "lap_diagonal_left", "lap_diagonal_right", "lap_double_harness"}, "none",
                 "Configuration; lap_diagonal_left: the shoulder belt crosses the left shoulder."),
          section("anchors", "Anchor points in aircraft axes: on the airframe, unless seat.structure.anchor_nodes or "
                  "seat.energy_absorber.anchors put them on the seat (they then move with it).",
                  {
                      vector3("A1", dim::kLength, std::nullopt, "Lap belt, left side."),
                      vector3("A2", dim::kLength, std::nullopt, "Lap belt, right side."),
                      vector3("A3", dim::kLength, std::nullopt, "Diagonal shoulder belt, or the left strap of a double harness."),
                      vector3("A4", dim::kLength, std::nullopt, "Right strap of a double harness."),
                  }),
          section("webbing", "Webbing properties, every section.",
                  {
                      strain,
                      bounded(quantity("rate_coefficient", dim::kInverseVelocity, "0 s/m", "C of Eq. (3) for the webbing."),
                              0.0, {}),
                      bounded(quantity("friction", dim::kNone, "0.3", "Coulomb friction between belt and body."), 0.0, 2.0),
                  }),
          bounded(quantity("slack", dim::kLength, "0 m", "Slack of each section, taken up after the occupant settles."),
                  0.0, 1.0),
          bounded(quantity("preload", dim::kForce, "0 N", "Preload of each section instead of slack."), 0.0, 5000.0),
          bounded(quantity("latch_plate_width", dim::kLength, "0 m",
                           "Length of the latch plate (buckle hardware) along the lap belt, e.g. 7 cm: the lap halves "
                           "end at its edges on the pelvis, so their turn across it presses it on (about T w / R), "
                           "friction holds it up to mu N, and it lifts off when pulled outward (docs/restraint.md "
                           "§4). 0 m (default): the point plate, held where it rests (sliding: integrated) or left "
                           "where it was fitted unless its free-buckle solve converges (accepted_step, §10)."),
                  0.0, 0.2),
          choice("sliding", {"accepted_step", "integrated"}, "integrated",
                 "How belts slide over the body and the latch plate over the pelvis: integrated (default), slide "
                 "states in the ODE with a regularised Coulomb law, under the error control (a point latch "
                 "plate is held where it rests); accepted_step, a quasi-static slide after each accepted step, "
                 "outside the error control, so peaks depend on the step (docs/restraint.md §5, "
                 "docs/validation.md \"Numerical convergence\")."),
          bounded(quantity("slide_relaxation_time", dim::kTime, "0.1 ms",
                           "Relaxation time of the regularised friction law (sliding: integrated); the slide lags "
                           "its Coulomb limit by about this time."),
                  1e-5, 0.1),
          section("reel", "Inertia reels (retractors) at the shoulder-strap anchors, beyond the paper: unlocked, a "
                  "reel keeps its strap taut at the retraction force and pays out freely; it locks when the payout "
                  "rate or acceleration exceeds its threshold, then pays out only against the spool. No defaults: "
                  "give the retractor's data.",
                  {
                      boolean("enabled", false, "Put a reel at A3 (and A4 for the double harness)."),
                      positive(quantity("retraction_force", dim::kForce, std::nullopt,
                                        "Strap tension while unlocked.")),
                      positive(quantity("lock_payout_rate", dim::kVelocity, std::nullopt,
                                        "Locks when the payout rate exceeds this (webbing-sensitive).")),
                      positive(quantity("lock_payout_acceleration", dim::kAcceleration, std::nullopt,
                                        "Locks when the payout acceleration exceeds this.")),
                      table("spool", {dim::kLength, dim::kForce}, {"payout", "force"},
                            "Spool loading points 1, 2, 3 of force against payout after locking (film-spool "
                            "tightening), with the hysteresis of the paper's Fig. 4."),
                  }),
      });
}


// Inflatable restraints (the paper's optional inflatable restraint, issue 4): each a deployed bag
// face, absent before its trigger time, with its own force-deflection characteristic.
Field airbag_list() {
  Field name = text("name", std::nullopt, "Name used in contact events and channels (letters, digits, _).");
  name.required = true;
  Field point = vector3("point", dim::kLength, std::nullopt,
                        "A point of the deployed bag face (its centre when bounded), aircraft axes.");
  point.required = true;
  Field normal = vector3("normal", dim::kNone, std::nullopt, "Normal of the face, pointing toward the occupant, aircraft axes.");
  normal.required = true;
  Field trigger = bounded(quantity("trigger_time", dim::kTime, std::nullopt,
                                   "Time from t = 0 at which the bag face is deployed (no force before it)."),
                          0.0, {});
  trigger.required = true;
  Field curve = table("force_deflection", {dim::kLength, dim::kForce}, {"deflection", "force"},
                      "Bag loading points 1, 2, 3 of force against the depth of a body surface in the face "
                      "(the paper's Fig. 4); beyond point 2 unloading is fourth-order (the vented bag's loss).");
  curve.required = true;
  return list("airbags",
              "Inflatable restraints: each a plane (bounded or not) deployed at its trigger time and acting "
              "like a cushion on the listed body surfaces.",
              {
                  name, point, normal,
                  vector3("u_axis", dim::kNone, std::nullopt, "In-plane axis of the bounding rectangle (with size)."),
                  section("size", "Bounding rectangle of the deployed face; absent: unbounded.",
                          {
                              positive(quantity("u", dim::kLength, std::nullopt, "Extent along u_axis.")),
                              positive(quantity("v", dim::kLength, std::nullopt, "Extent along normal x u_axis.")),
                          }),
                  trigger, curve,
                  bounded(quantity("rate_coefficient", dim::kInverseVelocity, "0 s/m", "C of Eq. (3)."), 0.0, {}),
                  // Fabric on the dummy's skin or clothing: the value used for cabin padding.
                  bounded(quantity("friction", dim::kNone, "0.3", "Coulomb friction coefficient of the bag fabric."),
                          0.0, 5.0),
                  text("surfaces", "head neck chest arms",
                       "Body surfaces the bag acts on: surface names (head, neck, chest, shoulder_l, ...) or the "
                       "groups arms (upper arms, elbows, forearms, hands), legs (thighs, knees, lower legs, feet) "
                       "and all."),
              });
}

Field cabin_section() {
  Field pad = table("force_deflection", {dim::kLength, dim::kForce}, {"deflection", "force"},
                    "Padding loading points 1, 2, 3 (the paper's Fig. 4); required unless record_only.");
  Field name = text("name", std::nullopt, "Name used in contact events and channels (letters, digits, _).");
  name.required = true;
  Field point = vector3("point", dim::kLength, std::nullopt, "A point of the plane (its centre when bounded), aircraft axes.");
  point.required = true;
  Field normal = vector3("normal", dim::kNone, std::nullopt, "Normal pointing toward the occupant, aircraft axes.");
  normal.required = true;
  return section(
      "cabin", "Cockpit or cabin description (category 2): interior planes the occupant may strike.",
      {
          list("planes", "Cabin planes (the paper used 10; any number).",
               {
                   name, point, normal,
                   vector3("u_axis", dim::kNone, std::nullopt, "In-plane axis of the bounding rectangle (with size)."),
                   section("size", "Bounding rectangle; absent: the plane is unbounded.",
                           {
                               positive(quantity("u", dim::kLength, std::nullopt, "Extent along u_axis.")),
                               positive(quantity("v", dim::kLength, std::nullopt, "Extent along normal x u_axis.")),
                           }),
                   boolean("record_only", false, "Record contacts without force, as the paper's cabin planes."),
                   pad,
                   bounded(quantity("rate_coefficient", dim::kInverseVelocity, "0 s/m", "C of Eq. (3)."), 0.0, {}),
                   bounded(quantity("friction", dim::kNone, "0.3", "Coulomb friction coefficient."), 0.0, 5.0),
               }),
          airbag_list(),
      });
}

Field build_schema() {
  Field root = section("", "A seatsim case file.",
                       {
                           text("name", std::nullopt, "Case name (default: the file name without extension)."),
                           text("description", "", "Free text."),
                           simulation_section(),
                           crash_section(),
                           occupant_section(),
                           seat_section(),
                           cushions_section(),
                           restraint_section(),
                           cabin_section(),
                           section("injury", "Injury criteria options (the paper's output block 10).",
                                   {
                                       positive(quantity("si_until", dim::kTime, std::nullopt,
                                                         "Integrate the Severity Index up to this time (the paper "
                                                         "reported it at 0.15 s); absent: the whole run.")),
                                       choice("rule",
                                              {"none", "14cfr23.562", "14cfr25.562", "14cfr27.562", "14cfr29.562"},
                                              "none",
                                              "Regulation whose occupant limits the run checks (pass/fail in "
                                              "summary.json checks.<rule>, the printed summary and report.html), "
                                              "as `seatsim check DIR --rule` does afterwards."),
                                   }),
                       });
  return root;
}

void markdown(const Field& f, const std::string& path, std::ostringstream& os) {
  for (const Field& c : f.children) {
    const std::string p = path.empty() ? c.key : path + "." + c.key;
    std::string type, unit, def;
    switch (c.kind) {
      case FieldKind::section: type = "section"; break;
      case FieldKind::list: type = "list of sections"; break;
      case FieldKind::quantity: type = c.dimension == dim::kNone ? "number" : dimension_name(c.dimension); break;
      case FieldKind::vector3: type = "vector of " + dimension_name(c.dimension); break;
      case FieldKind::integer: type = "integer"; break;
      case FieldKind::boolean: type = "boolean"; break;
      case FieldKind::text: type = "text"; break;
      case FieldKind::choice: type = fmt::format("one of `{}`", fmt::join(c.choices, "`, `")); break;
      case FieldKind::table:
        type = fmt::format("table ({}, {})", dimension_name(c.columns[0]), dimension_name(c.columns[1]));
        break;
    }
    if (c.kind == FieldKind::quantity || c.kind == FieldKind::vector3) unit = si_unit(c.dimension);
    if (c.kind == FieldKind::table) unit = si_unit(c.columns[0]) + ", " + si_unit(c.columns[1]);
    if (c.default_text) def = "`" + *c.default_text + "`";
    else if (c.required) def = "required";
    else if (c.kind != FieldKind::section) def = "absent";
    std::string doc = c.doc;
    if (c.positive) doc += " Must be > 0.";
    if (c.min || c.max) {
      const std::string u = si_unit(c.dimension);
      doc += fmt::format(" Range [{}, {}]{}.", c.min ? fmt::format("{}", *c.min) : "-inf",
                         c.max ? fmt::format("{}", *c.max) : "inf", u.empty() ? "" : " " + u);
    }
    os << "| `" << p << "` | " << type << " | " << unit << " | " << def << " | " << doc << " |\n";
    if (c.kind == FieldKind::section && !c.name_placeholder.empty() && !c.children.empty())
      markdown(c.children.front(), p + "." + c.name_placeholder, os);  // the same keys for every name
    else if (c.kind == FieldKind::section || c.kind == FieldKind::list)
      markdown(c, c.kind == FieldKind::list ? p + "[i]" : p, os);
  }
}

}  // namespace

const Field& case_schema() {
  static const Field schema = build_schema();
  return schema;
}

std::string schema_markdown() {
  std::ostringstream os;
  os << "| key | type | SI unit | default | meaning |\n|---|---|---|---|---|\n";
  markdown(case_schema(), "", os);
  return os.str();
}

}  // namespace seatsim
