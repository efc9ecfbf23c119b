#pragma once
// Physical quantities at the edges of seatsim: "13.4 m/s", "21 g", "1500 lbf", "30 deg".
// Inside, everything is SI; this file converts text to SI and checks the dimension.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace seatsim {

// Exponents of the base dimensions. Angle is kept as its own dimension so that "30 deg" and
// "0.5 rad" are angles and a length can never be given where an angle belongs.
struct Dimension {
  std::int8_t length = 0, mass = 0, time = 0, angle = 0;
  friend constexpr bool operator==(Dimension, Dimension) = default;
  constexpr Dimension operator*(Dimension o) const {
    return {static_cast<std::int8_t>(length + o.length), static_cast<std::int8_t>(mass + o.mass),
            static_cast<std::int8_t>(time + o.time), static_cast<std::int8_t>(angle + o.angle)};
  }
  constexpr Dimension pow(int n) const {
    return {static_cast<std::int8_t>(length * n), static_cast<std::int8_t>(mass * n),
            static_cast<std::int8_t>(time * n), static_cast<std::int8_t>(angle * n)};
  }
};

namespace dim {
inline constexpr Dimension kNone{0, 0, 0, 0};
inline constexpr Dimension kLength{1, 0, 0, 0};
inline constexpr Dimension kMass{0, 1, 0, 0};
inline constexpr Dimension kTime{0, 0, 1, 0};
inline constexpr Dimension kAngle{0, 0, 0, 1};
inline constexpr Dimension kVelocity{1, 0, -1, 0};
inline constexpr Dimension kAcceleration{1, 0, -2, 0};
inline constexpr Dimension kAngularVelocity{0, 0, -1, 1};
inline constexpr Dimension kAngularAcceleration{0, 0, -2, 1};
inline constexpr Dimension kForce{1, 1, -2, 0};
inline constexpr Dimension kMoment{2, 1, -2, 0};
inline constexpr Dimension kEnergy{2, 1, -2, 0};
inline constexpr Dimension kStiffness{0, 1, -2, 0};        // N/m
inline constexpr Dimension kDamping{0, 1, -1, 0};          // N*s/m
inline constexpr Dimension kRotationalStiffness{2, 1, -2, -1};  // N*m/rad
inline constexpr Dimension kRotationalDamping{2, 1, -1, -1};    // N*m*s/rad
inline constexpr Dimension kInertia{2, 1, 0, 0};           // kg*m^2
inline constexpr Dimension kPressure{-1, 1, -2, 0};        // Pa
inline constexpr Dimension kDensity{-3, 1, 0, 0};          // kg/m^3
inline constexpr Dimension kInverseVelocity{-1, 0, 1, 0};  // s/m (rate coefficient of Eq. (3))
inline constexpr Dimension kFrequency{0, 0, -1, 0};        // Hz
}  // namespace dim

struct Quantity {
  double si = 0.0;  // value in SI units
  Dimension dimension;
};

// Thrown for text that is not a quantity, an unknown unit, or a unit of the wrong dimension.
class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "13.4 m/s" -> {13.4, velocity}. A bare number is dimensionless (its meaning is the caller's).
Quantity parse_quantity(std::string_view text);
// Parses text and converts it to SI, checking the dimension. A bare number is taken as SI.
double parse_si(std::string_view text, Dimension expected);
// Factor and dimension of a unit expression alone: "lbf", "m/s^2", "N*m/deg".
Quantity parse_unit(std::string_view unit);

// "velocity", "force", ... or the exponents for a dimension without a name.
std::string dimension_name(Dimension d);
// The SI unit a value of this dimension is printed in: "m/s", "N", "N*m/rad".
std::string si_unit(Dimension d);
// Examples of accepted units for error messages: "m/s, ft/s, km/h, kn".
std::string unit_examples(Dimension d);

}  // namespace seatsim
