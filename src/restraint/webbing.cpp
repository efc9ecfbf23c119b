#include "restraint/webbing.hpp"

#include <algorithm>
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

namespace {

// contact/force_deflection.cpp's static_force and its curves, written out here with the same
// operations in the same order, so bit for bit its results (webbing_test checks webbing_tension
// against contact_force over random hysteresis histories). Why a copy: the capstan search
// evaluates ~35 tensions per restraint evaluation on cami-sled, and each call into the contact
// library cost ~60 instructions (the call spills the caller's live xmm registers, all
// caller-saved), against ~15 inlined into the section solve (this file is in the restraint
// library's unity translation unit). Only for d > 0 (webbing_tension returns 0 before).
inline double web_loading(const ForceDeflectionCurve& c, double d) {
  const auto& x = c.deflection;
  const auto& f = c.force;
  if (d <= x[0]) return f[0] * d / x[0];
  if (d <= x[1]) return f[0] + (f[1] - f[0]) * (d - x[0]) / (x[1] - x[0]);
  return f[1] + (f[2] - f[1]) * (d - x[1]) / (x[2] - x[1]);
}
inline double web_unloading(const ForceDeflectionCurve& c, double du, double fu, double d) {
  if (du <= 0.0) return 0.0;
  const double r = d / du;
  const double r2 = r * r;
  return std::min(fu * r2 * r2, web_loading(c, d));
}
inline double web_reloading(const ForceDeflectionCurve& c, double dr, double fr, double dc, double fc, double d) {
  if (d >= dc || dc <= dr) return web_loading(c, d);
  const double line = fr + (fc - fr) * (d - dr) / (dc - dr);
  return std::min(std::max(line, 0.0), web_loading(c, d));
}
// The hysteresis branches, out of line: the section solve is flattened into its caller with the
// wrap, and this code inlined there cost the wrap registers (spills) on every evaluation.
[[gnu::noinline]] double web_hysteresis_force(const ForceDeflectionCurve& c, const ForceDeflectionState& s,
                                              double d) {
  const bool decreasing = d < s.deflection;
  switch (s.branch) {
    case FdBranch::loading:
      return web_unloading(c, s.deflection, s.curve_force, d);  // decreasing && plastic (below)
    case FdBranch::unloading:
      if (decreasing || d == s.deflection) return web_unloading(c, s.unload_deflection, s.unload_force, d);
      return web_reloading(c, s.deflection, s.turn_force, s.curve_deflection, s.curve_force, d);
    case FdBranch::reloading:
      if (decreasing) return web_unloading(c, s.deflection, s.turn_force, d);
      return web_reloading(c, s.reload_deflection, s.reload_force, s.curve_deflection, s.curve_force, d);
  }
  return 0.0;
}
inline double web_static_force(const ForceDeflectionCurve& c, const ForceDeflectionState& s, double d) {
  // On the loading curve, unless unloading from beyond point 2 (static_force's first case).
  if (s.branch == FdBranch::loading && !(d < s.deflection && s.deflection > c.deflection[1])) return web_loading(c, d);
  return web_hysteresis_force(c, s, d);
}

}  // namespace

double webbing_tension(const WebbingModel& m, const ForceDeflectionState& s, double deflection, double rate) {
  if (deflection <= 0.0) return 0.0;  // slack: webbing carries tension only
  // contact_force: Eq. (3), F = Fs (1 + C rate), never negative.
  const double fs = web_static_force(m.curve, s, deflection);
  return std::max(0.0, fs * (1.0 + m.curve.rate_coefficient * rate));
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
