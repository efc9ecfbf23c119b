#pragma once
// Fixed-size linear-algebra types used across seatsim. SI units throughout.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>

namespace seatsim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr double kPi = 3.14159265358979323846;
// Standard gravity, CGPM 1901 (also the value of SAE J211 and 14 CFR usage).
inline constexpr double kStandardGravity = 9.80665;  // m/s^2
// Pound-force: the avoirdupois pound (0.45359237 kg exactly, 1959 agreement) under standard gravity.
inline constexpr double kPoundForce = 0.45359237 * kStandardGravity;  // N

// N zero vectors. `std::array<Vec3, N> a{}` does NOT zero them: Eigen's default constructor leaves
// its coefficients unset, and value-initialisation calls it.
template <std::size_t N>
std::array<Vec3, N> zero_vec3s() {
  std::array<Vec3, N> a;
  a.fill(Vec3::Zero());
  return a;
}

}  // namespace seatsim
