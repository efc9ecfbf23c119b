#include "contact/force_deflection.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace seatsim {

namespace {

double reloading_force(const ForceDeflectionCurve& c, const ForceDeflectionState& s, double d) {
  const double dc = s.curve_deflection;
  if (d >= dc || dc <= s.reload_deflection) return loading_force(c, d);
  return reloading_force(c, s.reload_deflection, s.reload_force, dc, loading_force(c, dc), d);
}

// Deformation up to point 2 is elastic (the paper: unloading before point 2 runs down the
// loading curve); beyond it an unloading starts the fourth-order curve.
bool is_plastic(const ForceDeflectionCurve& c, double d) { return d > c.deflection[1]; }

}  // namespace

double hysteresis_force(const ForceDeflectionCurve& c, const ForceDeflectionState& s, double d) {
  const bool decreasing = d < s.deflection;
  // The committed state's constants come from commit_deflection (curve_force, turn_force).
  switch (s.branch) {
    case FdBranch::loading:
      // Off the loading curve only when unloading from beyond point 2 (static_force).
      return unloading_force(c, s.deflection, s.curve_force, d);
    case FdBranch::unloading:
      if (decreasing || d == s.deflection) return unloading_force(c, s.unload_deflection, s.unload_force, d);
      // A reload would start here, at the committed point on the unloading curve.
      return reloading_force(c, s.deflection, s.turn_force, s.curve_deflection, s.curve_force, d);
    case FdBranch::reloading:
      if (decreasing) return unloading_force(c, s.deflection, s.turn_force, d);
      return reloading_force(c, s.reload_deflection, s.reload_force, s.curve_deflection, s.curve_force, d);
  }
  return 0.0;
}

void commit_deflection(const ForceDeflectionCurve& c, ForceDeflectionState& s, double d) {
  // Back at zero deformation the element starts again on its original loading curve.
  if (d <= 0.0) {
    s.branch = FdBranch::loading;
    s.deflection = 0.0;
    s.curve_deflection = 0.0;
    s.curve_force = 0.0;
    s.turn_force = 0.0;
    return;
  }
  const double d0 = s.deflection;
  switch (s.branch) {
    case FdBranch::loading:
      if (d < d0 && is_plastic(c, d0)) {
        s.branch = FdBranch::unloading;
        s.unload_deflection = d0;
        s.unload_force = loading_force(c, d0);
        s.curve_deflection = d0;
      }
      break;
    case FdBranch::unloading:
      if (d > d0) {
        s.reload_deflection = d0;
        s.reload_force = unloading_force(c, s.unload_deflection, s.unload_force, d0);
        s.branch = FdBranch::reloading;
      }
      break;
    case FdBranch::reloading:
      if (d < d0) {
        const double fu = reloading_force(c, s, d0);
        s.branch = FdBranch::unloading;
        s.unload_deflection = d0;
        s.unload_force = fu;
      }
      break;
  }
  // The reloading line has met the loading curve: back on it.
  if (s.branch == FdBranch::reloading && (d >= s.curve_deflection || reloading_force(c, s, d) >= loading_force(c, d)))
    s.branch = FdBranch::loading;
  s.deflection = d;
  if (s.branch == FdBranch::loading) s.curve_deflection = d;
  s.max_deflection = std::max(s.max_deflection, d);
  // static_force's constants of the new committed state.
  s.curve_force = loading_force(c, s.curve_deflection);
  switch (s.branch) {
    case FdBranch::loading: s.turn_force = 0.0; break;
    case FdBranch::unloading: s.turn_force = unloading_force(c, s.unload_deflection, s.unload_force, d); break;
    case FdBranch::reloading: s.turn_force = reloading_force(c, s, d); break;
  }
}

void check_force_deflection_curve(const ForceDeflectionCurve& c, std::string_view what) {
  const std::string name(what);
  const auto& x = c.deflection;
  const auto& f = c.force;
  if (!(x[0] > 0.0 && x[1] > x[0] && x[2] > x[1]))
    throw std::invalid_argument(name + ": deflections must be > 0 and strictly increasing (points 1, 2, 3), found " +
                                std::to_string(x[0]) + ", " + std::to_string(x[1]) + ", " + std::to_string(x[2]) + " m");
  if (!(f[0] >= 0.0 && f[1] >= f[0] && f[2] >= f[1]))
    throw std::invalid_argument(name + ": forces must be >= 0 and non-decreasing (points 1, 2, 3), found " +
                                std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " + std::to_string(f[2]) + " N");
  if (!(c.rate_coefficient >= 0.0))
    throw std::invalid_argument(name + ": rate coefficient must be >= 0 s/m, found " + std::to_string(c.rate_coefficient));
}

}  // namespace seatsim
