#include "io/schema.hpp"

#include <fmt/format.h>

#include <sstream>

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
[[maybe_unused]] Field list(std::string key, std::string doc, std::vector<Field> item) {
  Field f = section(std::move(key), std::move(doc), std::move(item));
  f.kind = FieldKind::list;
  return f;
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
          bounded(positive(quantity("duration", dim::kTime, "0.2 s", "Simulated time from t = 0.")), {}, 10.0),
          positive(quantity("output_interval", dim::kTime, "0.5 ms",
                            "Interval of the rows of channels.csv (criteria use their own 20 kHz record).")),
          choice("integrator", {"adams_moulton", "dormand_prince"}, "adams_moulton",
                 "Adams-Moulton predictor-corrector started by RK4 (the paper's), or embedded "
                 "Dormand-Prince 5(4)."),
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
                                        "Absolute tolerance (SI units of each state component).")),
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

Field build_schema() {
  Field root = section("", "A seatsim case file.",
                       {
                           text("name", std::nullopt, "Case name (default: the file name without extension)."),
                           text("description", "", "Free text."),
                           simulation_section(),
                           crash_section(),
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
    if (c.kind == FieldKind::section || c.kind == FieldKind::list)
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
