#pragma once
// Watching a run for numerical blow-up (hardening, issue 11). After each accepted step the driver
// asks whether the state is still physical; a run that is not stops with status `failed` and a
// message naming the time, the segment and the quantity, and everything so far is written.
#include <array>
#include <string>
#include <vector>

#include "sim/model.hpp"
#include "sim/sim_data.hpp"
#include "sim/step.hpp"

namespace seatsim {

// Bounds a real crash cannot reach, derived once from the Model (see instability.cpp for the
// reasoning behind each).
struct InstabilityBounds {
  double speed_scale = 0.0;        // m/s: largest speed the crash can give a part relative to the aircraft
  double max_speed = 0.0;          // m/s: segment CoM speed relative to the aircraft
  double max_angular_speed = 0.0;  // rad/s: segment angular speed relative to the aircraft
  double max_kinetic_energy = 0.0; // J: occupant kinetic energy relative to the aircraft
  std::vector<double> max_penetration;  // m, per contact surface (ContactModel::surfaces order)
};

InstabilityBounds instability_bounds(const Model& m);

// The margins above, for the run's `assumptions` (compile_model lists it).
inline constexpr const char* kInstabilityAssumption =
    "assumption: a run is numerically unstable (status failed) beyond 10 V segment speed, 10 V / 0.05 m angular "
    "speed, 10 x 1/2 M V^2 kinetic energy relative to the aircraft, or a contact deeper than the surface's own "
    "size; V = aircraft velocity change + g x duration + 2 m x aircraft rate + 1 m/s (docs/hardening.md)";

// Empty when the evaluated state in d (accept_step evaluated it at the accepted (t, y)) is within
// the bounds; otherwise one line naming t, the segment and the quantity. Allocates only then.
std::string check_instability(const Model& m, const InstabilityBounds& b, const SimData& d, double t);

// For a run the integrator gave up on (step underflow, non-finite state): the segment and degree
// of freedom with the largest generalised acceleration at the last accepted state, the usual
// culprit. Evaluates the right-hand side into d.
std::string describe_stiffest_dof(const Model& m, SimData& d, double t, const SimState& y);

}  // namespace seatsim
