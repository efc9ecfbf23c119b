#pragma once
// Small shared fixtures for the restraint tests.
#include "restraint/restraint_system.hpp"

namespace seatsim::test {

// Linear webbing of stiffness k (N/m of elongation): three collinear points, so the loading
// curve is F = k delta everywhere (the last slope continues).
inline ForceDeflectionCurve linear_curve(double k) {
  return ForceDeflectionCurve{{0.01, 0.02, 0.03}, {0.01 * k, 0.02 * k, 0.03 * k}, 0.0};
}

// A body at rest at the origin with identity axes.
inline RestraintBodyMotion body_at(const Vec3& x) {
  RestraintBodyMotion b;
  b.position = x;
  return b;
}

}  // namespace seatsim::test
