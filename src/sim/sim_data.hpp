#pragma once
// Everything of a run that changes with time, in the order a right-hand-side evaluation fills it
// (step.cpp). One SimData per run; the Model is shared and const.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "contact/contact_forces.hpp"
#include "contact/contact_model.hpp"
#include "crash/aircraft_motion.hpp"
#include "dynamics/occupant_data.hpp"
#include "math/wrench.hpp"
#include "restraint/restraint_system.hpp"
#include "sim/seat_coupling.hpp"

namespace seatsim {

// While settling, a drag on every segment's velocity relative to the resting aircraft (and on the
// absorber's stroke rate) brings the occupant to rest in its seat: a numerical device of the
// initial-position procedure, never applied after t = 0. Rate 20 1/s: a 50 ms time constant,
// well below the settle time.
inline constexpr double kSettleDrag = 20.0;  // 1/s

// The integrated state: [q; v] of the occupant, then the seat's absorber stroke and rate
// (seat_coupling.hpp), then the belts' and latch plate's slide over the body
// (restraint_system.hpp, RestraintSlide).
inline constexpr int kSeatStateOffset = kNq + kNv;
inline constexpr int kRestraintStateOffset = kSeatStateOffset + kSeatStateSize;
inline constexpr int kStateSize = kRestraintStateOffset + kRestraintSlideSize;
using SimState = Eigen::Matrix<double, kStateSize, 1>;

// Which evaluation d holds (step.cpp: evaluate_step writes it, accept_step reads it): the
// evaluated members of SimData are a function of (t, y), the history committed so far and the
// flags crash_active and belts_active, so an evaluation may be reused while all of them are the
// same, bit for bit. `history` is SimData::history when it was made; anything that changes the
// committed state (accept_step, fit_belts) or the evaluated members outside evaluate_step bumps
// SimData::history (invalidate_evaluation, step.hpp), so no stale evaluation can match.
struct EvaluationMemo {
  bool valid = false;
  bool derivative = false;  // a full evaluation (slide rates too), not only forces_only
  bool crash_active = false, belts_active = false;
  unsigned long history = 0;
  double t = 0.0;           // s
  SimState y = SimState::Zero();
};

struct SimData {
  // ---- evaluate_aircraft ------------------------------------------------------------------------
  AircraftState aircraft;
  std::array<RigidMotion, kSeatFrameCount> frames{};  // plane-carrying frames: [0] aircraft (floor), [1] pan, [2] back
  // ---- compute_seat_frames, compute_absorber_rate, accept_seat (seat_coupling.hpp) ------------
  SeatCouplingData seat;
  // ---- compute_kinematics (occupant) -----------------------------------------------------------
  OccupantData occupant;
  std::array<RigidMotion, kNumSegments> segment_motion{};  // world
  // (evaluate_contacts derives the contact surfaces' motions from segment_motion itself, only
  // for the surfaces near a plane: ContactState::surface_motion.)
  std::array<Vec3, 1> reference_points{};                 // [0] midpoint of the hip joints, world
  // ---- evaluate_contacts ---------------------------------------------------------------------
  ContactState contact;
  std::array<SegmentWrench, kNumSegments> contact_wrench{};
  // ---- compute_restraint_forces --------------------------------------------------------------
  RestraintInput restraint_input;
  RestraintState restraint;
  RestraintForces restraint_forces;
  // ---- bookkeeping ---------------------------------------------------------------------------
  EvaluationMemo evaluated;    // the (t, y) the members above were last evaluated at
  unsigned long history = 0;   // generation of the committed state: +1 at every commit
  long evaluations = 0;        // evaluate_step calls on this SimData
  double t_last_accept = 0.0;  // s
  bool belts_active = false;   // true once the belts are fitted (after settling)
  bool crash_active = true;    // false while settling (aircraft held at its t = 0 attitude, at rest)
};

}  // namespace seatsim
