#include "restraint/webbing.hpp"

#include <stdexcept>
#include <string>

namespace seatsim {

ForceDeflectionCurve webbing_curve_from_strain(const std::array<double, 3>& strain, const std::array<double, 3>& force,
                                               double free_length, double rate_coefficient) {
  ForceDeflectionCurve c;
  for (int i = 0; i < 3; ++i) c.deflection[i] = strain[i] * free_length;
  c.force = force;
  c.rate_coefficient = rate_coefficient;
  return c;
}

double elongation_at_force(const ForceDeflectionCurve& c, double f) {
  if (f <= 0.0) return 0.0;
  // Walk the loading curve (0,0)-1-2-3 (last slope continued) and invert the segment holding f.
  double x0 = 0.0, f0 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double x1 = c.deflection[i], f1 = c.force[i];
    if (f <= f1 && f1 > f0) return x0 + (f - f0) * (x1 - x0) / (f1 - f0);
    if (i < 2) {
      x0 = x1;
      f0 = f1;
    }
  }
  const double slope = (c.force[2] - c.force[1]) / (c.deflection[2] - c.deflection[1]);
  return slope > 0.0 ? c.deflection[2] + (f - c.force[2]) / slope : c.deflection[2];
}

double fit_free_length(const ForceDeflectionCurve& c, double fitted_length, double slack, double preload) {
  if (slack > 0.0 && preload > 0.0)
    throw std::invalid_argument("restraint: a section cannot have both slack (" + std::to_string(slack) +
                                " m) and a preload (" + std::to_string(preload) + " N)");
  if (slack < 0.0 || preload < 0.0)
    throw std::invalid_argument("restraint: slack and preload must be >= 0, found " + std::to_string(slack) +
                                " m, " + std::to_string(preload) + " N");
  return fitted_length + slack - elongation_at_force(c, preload);
}

double webbing_tension(const WebbingModel& m, const ForceDeflectionState& s, double deflection, double rate) {
  if (deflection <= 0.0) return 0.0;  // slack: webbing carries tension only
  return contact_force(m.curve, s, deflection, rate);
}

void check_webbing(const WebbingModel& m, std::string_view what) {
  check_force_deflection_curve(m.curve, what);
  const std::string name(what);
  if (!(m.free_length > 0.0))
    throw std::invalid_argument(name + ": free length must be > 0 m, found " + std::to_string(m.free_length));
  if (!(m.friction >= 0.0))
    throw std::invalid_argument(name + ": belt-body friction coefficient must be >= 0, found " +
                                std::to_string(m.friction));
}

}  // namespace seatsim
