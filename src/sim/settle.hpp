#pragma once
// The settle of the initial position (paper, "Program Input and Initialization"): the occupant's
// weight loads the cushions and the floor in the aircraft at rest at its t = 0 attitude, by a
// damped integration from t = -settle_time to 0 (the drag of sim_data.hpp, kSettleDrag).
#include <atomic>
#include <nlohmann/json.hpp>
#include <string>

#include "integrate/integrator_settings.hpp"
#include "sim/model.hpp"
#include "sim/sim_data.hpp"

namespace seatsim {

// The settle's integrator: Runge-Kutta-Chebyshev with tolerances 300x the crash's and steps up
// to 20 ms; only its end state, the equilibrium, is kept (settle.cpp says why). settle_occupant
// falls back to integrator_settings(m) when RKC fails or needs more calls than Dormand-Prince would.
IntegratorSettings settle_settings(const Model& m);

// Evaluations the settle may spend with settle_settings before it starts again with
// integrator_settings: what Dormand-Prince would spend at h_max throughout.
long settle_evaluation_budget(const Model& m);

struct SettleOutcome {
  SimState y;                      // the settled state; the last accepted one if not completed
  nlohmann::ordered_json summary;  // summary.json "settling": method, steps, calls, status, ...
  bool completed = true;
  bool interrupted = false;        // stopped by *interrupt
  std::string failure;             // when not completed
};

// Settles d (crash inactive) from y0 over m.settle_time. interrupt (may be null) stops it.
SettleOutcome settle_occupant(const Model& m, SimData& d, const SimState& y0, const std::atomic<int>* interrupt);

}  // namespace seatsim
