#pragma once
// Optional inertia reel (retractor) at a shoulder-strap anchor. Beyond the paper (SOM-LA has
// fixed anchors): unlocked, the reel keeps the strap taut at its retraction force and pays out or
// winds in freely; it locks when the strap's payout rate or payout acceleration exceeds a
// threshold (webbing-sensitive locking) and then pays out further only against the spool, whose
// force-payout curve (film spool tightening, Fig. 4 element with hysteresis) is an input.
#include <string_view>

#include "contact/force_deflection.hpp"

namespace seatsim {

struct InertiaReelModel {
  bool present = false;
  double retraction_force = 0.0;      // N, strap tension while unlocked (user input; case files cite it)
  double lock_payout_rate = 0.0;      // m/s, locks when payout rate exceeds this (<= 0: not used)
  double lock_payout_acceleration = 0.0;  // m/s^2, locks when payout acceleration exceeds this (<= 0: not used)
  ForceDeflectionCurve spool;         // force (N) vs payout after locking (m)
};

struct InertiaReelState {
  bool locked = false;
  double lock_time = 0.0;       // s, when it locked
  double payout = 0.0;          // m, webbing paid out beyond the section's free length (committed)
  double payout_at_lock = 0.0;  // m
  double last_rate = 0.0;       // m/s, payout rate at the last accepted step
  ForceDeflectionState spool;   // hysteresis of the spool, deflection = payout - payout_at_lock
};

// Decide locking at an accepted step from the payout rate (m/s) now and the step dt (s); the
// acceleration is the backward difference of the accepted rates. Returns true if it locked now.
bool update_reel_lock(const InertiaReelModel& m, InertiaReelState& s, double payout_rate, double time, double dt);

// Load-time check; throws std::invalid_argument naming `what`.
void check_inertia_reel(const InertiaReelModel& m, std::string_view what);

}  // namespace seatsim
