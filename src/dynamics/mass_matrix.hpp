#pragma once
// Inertia matrix A(q) of Eq. (2) by the composite-rigid-body algorithm (Featherstone 2008, Table 6.2).
#include "dynamics/occupant_data.hpp"
#include "dynamics/occupant_model.hpp"

namespace seatsim {

// Fills data.mass_matrix (29 x 29, symmetric positive definite) from the current kinematics.
void compute_mass_matrix(const OccupantModel& model, OccupantData& data);

// The same A, but only its structurally non-zero upper triangle (entries (i, k), i <= k, i = k or
// an ancestor DOF of k) written into `upper`; nothing else of `upper` is touched. The right-hand
// side builds A this way straight into the matrix it factors in place (no zeroing, no copy).
void compute_mass_matrix_upper(const OccupantModel& model, OccupantData& data, MatV& upper);

}  // namespace seatsim
