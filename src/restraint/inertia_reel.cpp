#include "restraint/inertia_reel.hpp"

#include <stdexcept>
#include <string>

namespace seatsim {

bool update_reel_lock(const InertiaReelModel& m, InertiaReelState& s, double rate, double time, double dt) {
  if (!m.present || s.locked) return false;
  const double acceleration = dt > 0.0 ? (rate - s.last_rate) / dt : 0.0;
  s.last_rate = rate;
  const bool by_rate = m.lock_payout_rate > 0.0 && rate > m.lock_payout_rate;
  const bool by_acceleration = m.lock_payout_acceleration > 0.0 && acceleration > m.lock_payout_acceleration;
  if (!(by_rate || by_acceleration)) return false;
  s.locked = true;
  s.lock_time = time;
  s.payout_at_lock = s.payout;
  s.spool = ForceDeflectionState{};
  return true;
}

void check_inertia_reel(const InertiaReelModel& m, std::string_view what) {
  if (!m.present) return;
  const std::string name(what);
  check_force_deflection_curve(m.spool, name + ".spool");
  if (!(m.retraction_force >= 0.0))
    throw std::invalid_argument(name + ": retraction force must be >= 0 N, found " + std::to_string(m.retraction_force));
  if (!(m.lock_payout_rate > 0.0 || m.lock_payout_acceleration > 0.0))
    throw std::invalid_argument(name + ": give a locking payout rate (m/s) or payout acceleration (m/s^2) > 0");
}

}  // namespace seatsim
