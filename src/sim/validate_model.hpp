#pragma once
// Physical validation of a compiled case (hardening, issue 11): what the schema's per-key range
// checks cannot see. Every rejection is a CaseError located at the key the user should change
// (file:line:col key.path reason), so `seatsim run` exits 2 before any output is written.
#include "io/case.hpp"
#include "sim/model.hpp"

namespace seatsim {

// Simulation control alone, run before anything is sized from it (the aircraft trajectory is
// tabulated over the duration): step ordering min <= initial <= max, output interval within the
// duration, duration within simulation.limits.max_duration.
void validate_simulation(const Case& c, const SimulationSettings& s);

// The whole model, run last by compile_model: occupant masses and inertias physically possible,
// webbing table monotonic, belt anchors outside the body, the size of channels.csv within
// simulation.limits.max_samples.
void validate_model(const Case& c, const Model& m);

// The occupant alone (part of validate_model), also run by the case compiler right after the
// occupant's scaling and overrides, before contacts and the seated placement use it: segment masses
// > 0, inertias meeting the triangle inequality, joint limits in order, surface semi-axes > 0.
void validate_occupant(const Case& c, const OccupantModel& occupant);

// Whether the principal moments of inertia (kg m^2) can belong to a rigid body: each > 0 and each
// at most the sum of the other two (the triangle inequality; equality for a flat plate).
bool inertia_is_physical(const Vec3& principal);

}  // namespace seatsim
