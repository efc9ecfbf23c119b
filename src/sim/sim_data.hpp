#pragma once
// Everything of a run that changes with time, in the order a right-hand-side evaluation fills it
// (step.cpp). One SimData per run; the Model is shared and const.
#include <array>
#include <vector>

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

struct SimData {
  // ---- evaluate_aircraft ------------------------------------------------------------------------
  AircraftState aircraft;
  std::array<RigidMotion, kSeatFrameCount> frames{};  // plane-carrying frames: [0] aircraft (floor), [1] pan, [2] back
  // ---- compute_seat_frames, compute_absorber_rate, accept_seat (seat_coupling.hpp) ------------
  SeatCouplingData seat;
  // ---- compute_kinematics (occupant) -----------------------------------------------------------
  OccupantData occupant;
  std::array<RigidMotion, kNumSegments> segment_motion{};  // world
  std::vector<RigidMotion> surface_motion;                // (contact surfaces), sized once
  std::array<Vec3, 1> reference_points{};                 // [0] midpoint of the hip joints, world
  // ---- evaluate_contacts ---------------------------------------------------------------------
  ContactState contact;
  std::array<SegmentWrench, kNumSegments> contact_wrench{};
  // ---- compute_restraint_forces --------------------------------------------------------------
  RestraintInput restraint_input;
  RestraintState restraint;
  RestraintForces restraint_forces;
  // ---- bookkeeping ---------------------------------------------------------------------------
  double t_last_accept = 0.0;  // s
  bool belts_active = false;   // true once the belts are fitted (after settling)
  bool crash_active = true;    // false while settling (aircraft held at its t = 0 attitude, at rest)
};

}  // namespace seatsim
