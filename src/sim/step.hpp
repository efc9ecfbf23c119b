#pragma once
// The right-hand side of the whole system: one evaluation of d/dt [q; v] at (t, y).
#include <Eigen/Core>

#include "dynamics/occupant_model.hpp"
#include "integrate/ode_system.hpp"
#include "sim/model.hpp"
#include "sim/sim_data.hpp"

namespace seatsim {

// The state layout (kStateSize, SimState) is in sim_data.hpp.

// Table of contents of a time step (each line a call into the file that owns the mechanism).
// forces_only: for an evaluation whose derivative is discarded (output samples, the commit at an
// accepted state, the belt fit): the belts' slide rates and the position rates dq/dt are skipped
// (their dydt entries are 0); forces, accelerations and every recorded quantity are the same as
// with derivative.
enum class EvaluationUse { derivative, forces_only };
void evaluate_step(const Model& m, SimData& d, double t, const SimState& y, SimState& dydt,
                   EvaluationUse use = EvaluationUse::derivative);
// After an accepted step: commit hysteresis (cushions, webbing), belt positions, contact events.
// True when the commit moved the belts (their quasi-static slide at accepted steps) or the seat
// (an analysis of its structure), which changes the derivative at (t, y).
// The commit needs d evaluated at (t, y): accept_step evaluates it (forces_only) unless d already
// holds an evaluation at exactly this (t, y) since the last commit (holds_evaluation), which is
// the case after Dormand-Prince's FSAL stage at the projected state (dormand_prince.hpp).
bool accept_step(const Model& m, SimData& d, double t, const SimState& y);
// True when d holds an evaluation at (t, y), bit for bit, made with the current committed
// history and flags, at least as complete as `use` (a derivative evaluation serves forces_only).
bool holds_evaluation(const SimData& d, double t, const SimState& y, EvaluationUse use = EvaluationUse::forces_only);
// For code that changes d's committed state or evaluated members other than through
// evaluate_step / accept_step: no earlier evaluation may be reused after it.
inline void invalidate_evaluation(SimData& d) {
  ++d.history;
  d.evaluated.valid = false;
}
// Copies into `to` what an evaluation and the outputs read from the committed state of `from`
// (contacts, belts, seat, flags), so `to` can be evaluated at a time inside the step (the
// Recorder's samples) while `from` keeps its own evaluation for accept_step. `to` must have been
// built like `from` (make_contact_state, make_seat_coupling_data): nothing is allocated.
void copy_committed_state(const SimData& from, SimData& to);

// The integrator's view of the system (integrate/ode_system.hpp).
struct SimSystem {
  static constexpr int kSize = kStateSize;
  const Model& model;
  SimData& data;
  void derivative(double t, const SimState& y, SimState& dydt) { evaluate_step(model, data, t, y, dydt); }
  void project(SimState& y);
  AcceptEffect accept(double t, const SimState& y) {
    return accept_step(model, data, t, y) ? AcceptEffect::derivative_changed : AcceptEffect::none;
  }
};

SimState pack_state(const OccupantData& occ);
// Anchor positions and torso motions for the restraint module from the current kinematics.
void update_restraint_input(const Model& m, SimData& d);
// The posture is placed in aircraft axes; this turns it with the aircraft's t = 0 attitude (the
// aircraft origin is the inertial origin at t = 0), so that in a pitched aircraft (crash.standard
// test 1) the occupant starts in its seat. Nothing when level. Kinematics updated.
void turn_with_initial_attitude(const Model& m, OccupantData& occupant);
// The paper's initialisation: with the occupant settled, fit each belt section's free length to its
// path (minus the preload's stretch, plus the slack) and start the belt state there.
// kBeltFitPasses passes of a fit to the current paths and kBeltFitRelaxations relaxations of
// belts and buckle; fixed_point stops once the state stops changing (the same bits as the full count).
inline constexpr int kBeltFitPasses = 20;
inline constexpr int kBeltFitRelaxations = 5;
enum class BeltFitStop { fixed_point, full_count };
struct BeltFit {
  int passes = 0;       // fits to the trial preload done
  int relaxations = 0;  // relaxations done in all
  bool fixed_point = false;  // stopped because a pass left the state unchanged
};
BeltFit fit_belts(Model& m, SimData& d, BeltFitStop stop = BeltFitStop::fixed_point);

}  // namespace seatsim
