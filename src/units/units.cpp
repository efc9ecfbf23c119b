#include "units/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace seatsim {
namespace {

struct UnitDef {
  std::string_view name;
  double factor;  // SI value of one unit
  Dimension dimension;
};

// Exact conversion factors: 1 in = 0.0254 m, 1 ft = 0.3048 m, 1 lb = 0.45359237 kg
// (international yard and pound agreement, 1959); 1 lbf = 1 lb x standard gravity;
// 1 kn = 1852 m / 3600 s; g = 9.80665 m/s^2 (CGPM 1901).
constexpr double kG = 9.80665;
constexpr double kLb = 0.45359237;
constexpr double kLbf = kLb * kG;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

constexpr std::array kUnits = {
    UnitDef{"m", 1.0, dim::kLength},        UnitDef{"mm", 1e-3, dim::kLength},
    UnitDef{"cm", 1e-2, dim::kLength},      UnitDef{"km", 1e3, dim::kLength},
    UnitDef{"um", 1e-6, dim::kLength},      UnitDef{"in", 0.0254, dim::kLength},
    UnitDef{"ft", 0.3048, dim::kLength},    UnitDef{"kg", 1.0, dim::kMass},
    UnitDef{"gram", 1e-3, dim::kMass},      UnitDef{"lb", kLb, dim::kMass},
    UnitDef{"lbm", kLb, dim::kMass},        UnitDef{"slug", kLbf / 0.3048, dim::kMass},
    UnitDef{"s", 1.0, dim::kTime},          UnitDef{"ms", 1e-3, dim::kTime},
    UnitDef{"us", 1e-6, dim::kTime},        UnitDef{"ns", 1e-9, dim::kTime},
    UnitDef{"min", 60.0, dim::kTime},
    UnitDef{"h", 3600.0, dim::kTime},       UnitDef{"rad", 1.0, dim::kAngle},
    UnitDef{"deg", kDeg, dim::kAngle},      UnitDef{"g", kG, dim::kAcceleration},
    UnitDef{"G", kG, dim::kAcceleration},   UnitDef{"N", 1.0, dim::kForce},
    UnitDef{"kN", 1e3, dim::kForce},        UnitDef{"MN", 1e6, dim::kForce},
    UnitDef{"lbf", kLbf, dim::kForce},      UnitDef{"kip", 1e3 * kLbf, dim::kForce},
    UnitDef{"kgf", kG, dim::kForce},        UnitDef{"Nm", 1.0, dim::kMoment},
    UnitDef{"J", 1.0, dim::kEnergy},        UnitDef{"kJ", 1e3, dim::kEnergy},
    UnitDef{"Pa", 1.0, dim::kPressure},     UnitDef{"kPa", 1e3, dim::kPressure},
    UnitDef{"MPa", 1e6, dim::kPressure},    UnitDef{"GPa", 1e9, dim::kPressure},
    UnitDef{"psi", kLbf / (0.0254 * 0.0254), dim::kPressure},
    UnitDef{"ksi", 1e3 * kLbf / (0.0254 * 0.0254), dim::kPressure},
    UnitDef{"Hz", 1.0, dim::kFrequency},    UnitDef{"kn", 1852.0 / 3600.0, dim::kVelocity},
    UnitDef{"mph", 0.44704, dim::kVelocity}, UnitDef{"kph", 1.0 / 3.6, dim::kVelocity},
    UnitDef{"%", 0.01, dim::kNone},         UnitDef{"1", 1.0, dim::kNone},
};

[[noreturn]] void fail(std::string_view text, std::string_view why) {
  throw UnitError(fmt::format("'{}': {}", text, why));
}

const UnitDef* find_unit(std::string_view name) {
  for (const auto& u : kUnits)
    if (u.name == name) return &u;
  return nullptr;
}

bool is_name_char(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '%';
}

// unit-expr := factor { ('*' | '.' | '-' | ' ') factor | '/' factor }
// factor    := name [ ('^' | '**') integer ]
Quantity parse_unit_expr(std::string_view full, std::string_view s) {
  Quantity result{1.0, dim::kNone};
  std::size_t i = 0;
  bool divide = false;
  bool expect_factor = true;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '*' || c == '.' || c == '-') {
      if (c == '*' && i + 1 < s.size() && s[i + 1] == '*') fail(full, "misplaced '**'");
      ++i;
      expect_factor = true;
      continue;
    }
    if (c == '/') {
      if (divide) fail(full, "more than one '/' in the unit (write m/s^2, not m/s/s)");
      divide = true;
      ++i;
      expect_factor = true;
      continue;
    }
    if (!expect_factor) fail(full, "expected an operator between units");
    std::size_t j = i;
    if (c == '1') {
      j = i + 1;
    } else {
      while (j < s.size() && is_name_char(s[j])) ++j;
    }
    if (j == i) fail(full, fmt::format("unexpected character '{}' in the unit", c));
    const std::string_view name = s.substr(i, j - i);
    const UnitDef* u = find_unit(name);
    if (!u) fail(full, fmt::format("unknown unit '{}'", name));
    int exponent = 1;
    i = j;
    if (i < s.size() && (s[i] == '^' || (s[i] == '*' && i + 1 < s.size() && s[i + 1] == '*'))) {
      i += (s[i] == '^') ? 1 : 2;
      std::size_t k = i;
      if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
      while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
      const std::string_view digits = s.substr(i, k - i);
      auto [p, ec] = std::from_chars(digits.data() + (digits.starts_with('+') ? 1 : 0),
                                     digits.data() + digits.size(), exponent);
      if (ec != std::errc() || p != digits.data() + digits.size() || digits.empty())
        fail(full, "bad exponent");
      i = k;
    } else if (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      exponent = s[i] - '0';  // "s2" as in "m/s2"
      ++i;
    }
    if (divide) exponent = -exponent;
    // Decimal sub-units (mm, ms, us) divide by an exact power of ten so that "10 us" is exactly
    // 1e-5 s; other factors multiply.
    const double inverse = 1.0 / u->factor;
    if (u->factor < 1.0 && std::abs(inverse - std::round(inverse)) < 1e-9 * inverse)
      result.si /= std::pow(std::round(inverse), exponent);
    else
      result.si *= std::pow(u->factor, exponent);
    result.dimension = result.dimension * u->dimension.pow(exponent);
    expect_factor = false;
  }
  if (expect_factor && !s.empty()) fail(full, "the unit ends with an operator");
  return result;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

struct NamedDimension {
  Dimension d;
  std::string_view name, si, examples;
};
constexpr std::array kNamed = {
    NamedDimension{dim::kNone, "dimensionless number", "", "0.3, 30 %"},
    NamedDimension{dim::kLength, "length", "m", "m, mm, cm, in, ft"},
    NamedDimension{dim::kMass, "mass", "kg", "kg, lb"},
    NamedDimension{dim::kTime, "time", "s", "s, ms"},
    NamedDimension{dim::kAngle, "angle", "rad", "deg, rad"},
    NamedDimension{dim::kVelocity, "velocity", "m/s", "m/s, ft/s, km/h, kn"},
    NamedDimension{dim::kAcceleration, "acceleration", "m/s^2", "g, m/s^2, ft/s^2"},
    NamedDimension{dim::kAngularVelocity, "angular velocity", "rad/s", "rad/s, deg/s"},
    NamedDimension{dim::kAngularAcceleration, "angular acceleration", "rad/s^2", "rad/s^2, deg/s^2"},
    NamedDimension{dim::kForce, "force", "N", "N, kN, lbf"},
    NamedDimension{dim::kMoment, "moment or energy", "N*m", "N*m, lbf*in, J"},
    NamedDimension{dim::kStiffness, "stiffness", "N/m", "N/m, kN/m, lbf/in"},
    NamedDimension{dim::kDamping, "damping coefficient", "N*s/m", "N*s/m, lbf*s/in"},
    NamedDimension{dim::kRotationalStiffness, "rotational stiffness", "N*m/rad", "N*m/rad, N*m/deg"},
    NamedDimension{dim::kRotationalDamping, "rotational damping", "N*m*s/rad", "N*m*s/rad"},
    NamedDimension{dim::kInertia, "moment of inertia", "kg*m^2", "kg*m^2, lb*in^2"},
    NamedDimension{dim::kPressure, "pressure or stress", "Pa", "Pa, MPa, psi, ksi"},
    NamedDimension{dim::kDensity, "density", "kg/m^3", "kg/m^3"},
    NamedDimension{dim::kInverseVelocity, "rate coefficient", "s/m", "s/m, s/in"},
    NamedDimension{dim::kFrequency, "frequency", "Hz", "Hz, 1/s"},
};

const NamedDimension* named(Dimension d) {
  for (const auto& n : kNamed)
    if (n.d == d) return &n;
  return nullptr;
}

}  // namespace

Quantity parse_unit(std::string_view unit) { return parse_unit_expr(unit, trim(unit)); }

Quantity parse_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  if (s.empty()) fail(text, "empty value");
  double value = 0.0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range) fail(text, "number out of range");
  if (ec != std::errc()) fail(text, "expected a number, optionally followed by a unit");
  if (!std::isfinite(value)) fail(text, "the number is not finite");
  const std::string_view unit = trim(s.substr(static_cast<std::size_t>(p - s.data())));
  if (unit.empty()) return {value, dim::kNone};
  if (!(std::isalpha(static_cast<unsigned char>(unit.front())) || unit.front() == '%' || unit.front() == '1'))
    fail(text, "expected a number, optionally followed by a unit");
  const Quantity u = parse_unit_expr(text, unit);
  // Apply decimal sub-unit factors by division, as parse_unit_expr does (10 us -> exactly 1e-5 s).
  const double inverse = 1.0 / u.si;
  if (u.si < 1.0 && std::abs(inverse - std::round(inverse)) < 1e-9 * inverse)
    return {value / std::round(inverse), u.dimension};
  return {value * u.si, u.dimension};
}

double parse_si(std::string_view text, Dimension expected) {
  const Quantity q = parse_quantity(text);
  if (q.dimension == dim::kNone && expected != dim::kNone) {
    // A bare number is SI. "%" also lands here: it is dimensionless, so only a bare number may
    // stand for a dimensional quantity.
    if (trim(text).find('%') != std::string_view::npos)
      fail(text, fmt::format("'%' is dimensionless; expected {} ({})", dimension_name(expected),
                             unit_examples(expected)));
    return q.si;
  }
  if (!(q.dimension == expected))
    fail(text, fmt::format("expected {} (e.g. {}), got {}", dimension_name(expected),
                           unit_examples(expected), dimension_name(q.dimension)));
  return q.si;
}

std::string dimension_name(Dimension d) {
  if (const auto* n = named(d)) return std::string(n->name);
  return fmt::format("a quantity of dimension L^{} M^{} T^{} angle^{}", d.length, d.mass, d.time,
                     d.angle);
}

std::string si_unit(Dimension d) {
  if (const auto* n = named(d)) return std::string(n->si);
  std::string out;
  auto add = [&](std::string_view u, int e) {
    if (e == 0) return;
    if (!out.empty()) out += '*';
    out += u;
    if (e != 1) out += fmt::format("^{}", e);
  };
  add("kg", d.mass);
  add("m", d.length);
  add("s", d.time);
  add("rad", d.angle);
  return out;
}

std::string unit_examples(Dimension d) {
  if (const auto* n = named(d)) return std::string(n->examples);
  return si_unit(d);
}

}  // namespace seatsim
