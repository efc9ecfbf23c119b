#pragma once
// Hysteretic force-deflection element of the paper's Fig. 4 and the rate factor of Eq. (3)
// (Laananen, SOM-LA, "External Forces"). Used for seat cushions, floor, cabin padding, the
// inflatable restraint and (by the restraint module) belt webbing. SI units: m, N, s.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>

namespace seatsim {

// Fig. 4 of the paper: loading through points 1-2-3 (beyond 3 the last slope continues), elastic below point 2,
// fourth-order unloading to the origin beyond it, reloading along a straight line back to the unloading point.
struct ForceDeflectionCurve {
  std::array<double, 3> deflection;   // m, points 1,2,3 (strictly increasing, > 0)
  std::array<double, 3> force;        // N, points 1,2,3 (non-decreasing)
  double rate_coefficient = 0.0;      // C of Eq. (3), s/m: F = Fs (1 + C * ddelta/dt)
};

enum class FdBranch : std::uint8_t { loading, unloading, reloading };

struct ForceDeflectionState {        // lives in the simulation state, never in the model
  double max_deflection = 0.0;       // m, largest deflection reached on the loading curve
  double unload_deflection = 0.0;    // m, deflection where the current unloading began
  double unload_force = 0.0;         // N, static force there
  double reload_deflection = 0.0;    // m, where the current reloading began
  double reload_force = 0.0;         // N
  double deflection = 0.0;           // m, last committed deflection
  FdBranch branch = FdBranch::loading;
  // Added: m, the point where the loading curve was last left; every reloading line aims at
  // (curve_deflection, loading_force(curve_deflection)). Equals unload_deflection after a single
  // unloading; stays put when a partial reload is itself unloaded again (see docs/contact.md).
  double curve_deflection = 0.0;
  // Derived by commit_deflection (static_force's constants of the committed state, the same
  // values it would compute at each evaluation; 0 in a fresh state, where they are not needed):
  double curve_force = 0.0;          // N, loading_force(curve_deflection): where reloading lines aim
  double turn_force = 0.0;           // N, unloading: the unloading curve's force at `deflection` (a
                                     // reload starts there); reloading: the reload line's force there
                                     // (an unloading starts there); loading: unused
};

// Throws std::invalid_argument naming `what` unless deflections are > 0 and strictly increasing,
// forces are >= 0 and non-decreasing, and the rate coefficient is >= 0. For case checking only.
void check_force_deflection_curve(const ForceDeflectionCurve&, std::string_view what);

// Force on the loading curve (0,0)-1-2-3, last slope continued beyond 3; 0 for d <= 0. N.
inline double loading_force(const ForceDeflectionCurve& c, double d) {
  const auto& x = c.deflection;
  const auto& f = c.force;
  if (d <= 0.0) return 0.0;
  if (d <= x[0]) return f[0] * d / x[0];
  if (d <= x[1]) return f[0] + (f[1] - f[0]) * (d - x[0]) / (x[1] - x[0]);
  return f[1] + (f[2] - f[1]) * (d - x[1]) / (x[2] - x[1]);
}

// Fourth-order unloading curve of Fig. 4 through (du, Fu) and the origin: F = Fu (d/du)^4
// (data.md §5.2, the simplest such curve). Clamped to the loading curve: where the loading curve
// is stiffer than 4 Fu/du (just past point 2 of a convex curve) the bare quartic would rise
// above it and the loop would return more work than it absorbed.
[[gnu::always_inline]] inline double unloading_force(const ForceDeflectionCurve& c, double du, double fu, double d) {
  if (d <= 0.0 || du <= 0.0) return 0.0;
  const double r = d / du;
  const double r2 = r * r;
  return std::min(fu * r2 * r2, loading_force(c, d));
}

// Reloading line from (dr, Fr) towards the point where the loading curve was left, (dc, L(dc)),
// followed until it meets the loading curve: below dc the lower of line and curve, from dc on the
// curve itself. fc = L(dc), passed in (ForceDeflectionState::curve_force, or computed).
[[gnu::always_inline]] inline double reloading_force(const ForceDeflectionCurve& c, double dr, double fr, double dc, double fc,
                                                    double d) {
  if (d >= dc || dc <= dr) return loading_force(c, d);
  const double line = fr + (fc - fr) * (d - dr) / (dc - dr);
  return std::min(std::max(line, 0.0), loading_force(c, d));
}

// static_force off the loading curve (unloading, reloading, or unloading from beyond point 2),
// d > 0. Out of line: inlined into the belts' section solve it cost the wrap's registers there.
double hysteresis_force(const ForceDeflectionCurve&, const ForceDeflectionState&, double deflection);

// Static force Fs at deflection d given the committed state (pure: does not change the state).
// Inline: the loading curve is the common case (the belts' capstan search evaluates ~35 tensions
// per restraint evaluation on cami-sled; a call per tension cost ~60 instructions, against ~15).
inline double static_force(const ForceDeflectionCurve& c, const ForceDeflectionState& s, double d) {
  if (d <= 0.0) return 0.0;
  // On the loading curve the committed point is where it was last left; unloading from beyond
  // point 2 (plastic) starts the fourth-order curve.
  if (s.branch == FdBranch::loading && !(d < s.deflection && s.deflection > c.deflection[1])) return loading_force(c, d);
  return hysteresis_force(c, s, d);
}

// static_force of one committed state with its branch resolved once (resolve_static_force), for
// a caller that evaluates the same state at many deflections (the belts' capstan search: about
// half of cami-sled's ~200k webbing tensions are off the loading curve, and the out-of-line
// hysteresis_force's call and switch cost ~35 instructions each). Every branch of static_force
// is one of two curves: below `below` the fourth-order unloading curve through (unload_*), from
// it on the reloading line (reload_*) -> (curve_*), which is the loading curve itself when
// curve_deflection <= reload_deflection (a state on the loading curve). The same operations on
// the same numbers as static_force: the same bits (force_deflection_branch_test), for a finite
// committed deflection.
struct StaticForceBranch {
  double below = -std::numeric_limits<double>::infinity();  // m, unloading for d < below
  double unload_deflection = 0.0, unload_force = 0.0;        // m, N
  double reload_deflection = 0.0, reload_force = 0.0;        // m, N
  double curve_deflection = 0.0, curve_force = 0.0;          // m, N
};

inline StaticForceBranch resolve_static_force(const ForceDeflectionCurve& c, const ForceDeflectionState& s) {
  StaticForceBranch b;
  switch (s.branch) {
    case FdBranch::loading:
      // Off the curve only when unloading from beyond point 2 (plastic): d < deflection.
      if (s.deflection > c.deflection[1]) {
        b.below = s.deflection;
        b.unload_deflection = s.deflection;
        b.unload_force = s.curve_force;
      }
      break;
    case FdBranch::unloading:
      // Unloading for d <= deflection: d < the next double up (its bits + 1 for a positive finite
      // deflection, without the libm call).
      b.below = s.deflection > 0.0 && s.deflection < std::numeric_limits<double>::infinity()
                    ? std::bit_cast<double>(std::bit_cast<std::uint64_t>(s.deflection) + 1)
                    : std::nextafter(s.deflection, std::numeric_limits<double>::infinity());
      b.unload_deflection = s.unload_deflection;
      b.unload_force = s.unload_force;
      b.reload_deflection = s.deflection;
      b.reload_force = s.turn_force;
      b.curve_deflection = s.curve_deflection;
      b.curve_force = s.curve_force;
      break;
    case FdBranch::reloading:
      b.below = s.deflection;
      b.unload_deflection = s.deflection;
      b.unload_force = s.turn_force;
      b.reload_deflection = s.reload_deflection;
      b.reload_force = s.reload_force;
      b.curve_deflection = s.curve_deflection;
      b.curve_force = s.curve_force;
      break;
  }
  return b;
}

// static_force(c, s, d) for b = resolve_static_force(c, s), bit for bit.
// Always inlined: out of line its call cost about what it saves (~5M instructions on cami-sled).
[[gnu::always_inline]] inline double static_force(const ForceDeflectionCurve& c, const StaticForceBranch& b, double d) {
  if (d <= 0.0) return 0.0;
  if (d < b.below) return unloading_force(c, b.unload_deflection, b.unload_force, d);
  return reloading_force(c, b.reload_deflection, b.reload_force, b.curve_deflection, b.curve_force, d);
}

// Eq. (3): Fs (1 + C rate), never negative (a cushion only pushes, a webbing only pulls).
inline double contact_force(const ForceDeflectionCurve& c, const ForceDeflectionState& s, double d, double rate) {
  const double fs = static_force(c, s, d);
  return std::max(0.0, fs * (1.0 + c.rate_coefficient * rate));
}

// Advance the state to a new accepted deflection (called once per accepted integration step).
void commit_deflection(const ForceDeflectionCurve&, ForceDeflectionState&, double deflection);

}  // namespace seatsim
