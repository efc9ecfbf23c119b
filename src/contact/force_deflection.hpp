#pragma once
// Hysteretic force-deflection element of the paper's Fig. 4 and the rate factor of Eq. (3)
// (Laananen, SOM-LA, "External Forces"). Used for seat cushions, floor, cabin padding, the
// inflatable restraint and (by the restraint module) belt webbing. SI units: m, N, s.
#include <array>
#include <cstdint>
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
double loading_force(const ForceDeflectionCurve&, double deflection);

// Static force Fs at deflection d given the committed state (pure: does not change the state).
double static_force(const ForceDeflectionCurve&, const ForceDeflectionState&, double deflection);

// Eq. (3): Fs (1 + C rate), never negative (a cushion only pushes).
double contact_force(const ForceDeflectionCurve&, const ForceDeflectionState&, double deflection, double rate);

// Advance the state to a new accepted deflection (called once per accepted integration step).
void commit_deflection(const ForceDeflectionCurve&, ForceDeflectionState&, double deflection);

}  // namespace seatsim
