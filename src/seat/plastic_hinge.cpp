#include "seat/plastic_hinge.hpp"

#include <algorithm>
#include <cmath>

namespace seatsim {

Eigen::Vector3d extract_end_forces(const Vector12& f, int end) {
  const int o = 6 * end;
  // Axial force in the member, tension positive: −F_u1 at end 0, +F_u2 at end 1.
  return {end == 0 ? -f(0) : f(6), f(o + 4), f(o + 5)};
}

double evaluate_yield_function(const HingeCapacity& c, const Eigen::Vector3d& s) {
  const double my = s(1) / c.plastic_moment_y, mz = s(2) / c.plastic_moment_z, n = s(0) / c.squash_load;
  return std::sqrt(my * my + mz * mz) + n * n;
}

Eigen::Vector3d compute_yield_gradient(const HingeCapacity& c, const Eigen::Vector3d& s) {
  const double my = s(1) / c.plastic_moment_y, mz = s(2) / c.plastic_moment_z;
  const double m = std::sqrt(my * my + mz * mz);
  Eigen::Vector3d g(2.0 * s(0) / (c.squash_load * c.squash_load), 0.0, 0.0);
  if (m > 0.0) {
    g(1) = my / (m * c.plastic_moment_y);
    g(2) = mz / (m * c.plastic_moment_z);
  }
  return g;
}

double find_yield_crossing(const HingeCapacity& c, const Eigen::Vector3d& s0, const Eigen::Vector3d& ds) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  const double f0 = evaluate_yield_function(c, s0) - 1.0;
  if (f0 >= -1e-12) {
    // On (or numerically past) the surface: loading if the directional derivative is positive.
    // One-sided derivative of the convex φ; the tolerance filters round-off in ds.
    const double h = 1e-7;
    const double slope = (evaluate_yield_function(c, s0 + h * ds) - 1.0 - f0) / h;
    return slope > 1e-9 ? 0.0 : kNone;
  }
  double a = 0.0, b = 1.0, fa = f0, fb = evaluate_yield_function(c, s0 + ds) - 1.0;
  if (fb < 0.0) return kNone;  // convexity: φ < 1 on the whole step
  // Illinois (modified regula falsi) on the bracket [a, b], to machine precision.
  int side = 0;
  for (int it = 0; it < 200; ++it) {
    const double x = (a * fb - b * fa) / (fb - fa);
    const double fx = evaluate_yield_function(c, s0 + x * ds) - 1.0;
    if (fx == 0.0 || b - a < 1e-15) return x;
    if ((fx > 0.0) == (fb > 0.0)) {
      b = x; fb = fx;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = x; fa = fx;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
    if (std::abs(fx) < 1e-15) return x;
  }
  return 0.5 * (a + b);
}

Vector12 compute_hinge_flow(const HingeCapacity& c, const Vector12& f, int end) {
  const Eigen::Vector3d g = compute_yield_gradient(c, extract_end_forces(f, end));
  const double mref = std::max(c.plastic_moment_y, c.plastic_moment_z);
  Vector12 col = Vector12::Zero();
  const int o = 6 * end;
  // dN/dF_u = −1 at end 0, +1 at end 1.
  col(o + 0) = -mref * g(0) * (end == 0 ? -1.0 : 1.0);
  col(o + 4) = -mref * g(1);
  col(o + 5) = -mref * g(2);
  return col;
}

}  // namespace seatsim
