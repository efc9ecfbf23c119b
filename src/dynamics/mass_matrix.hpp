#pragma once
// Inertia matrix A(q) of Eq. (2) by the composite-rigid-body algorithm (Featherstone 2008, Table 6.2).
#include "dynamics/occupant_data.hpp"
#include "dynamics/occupant_model.hpp"

namespace seatsim {

// Fills data.mass_matrix (29 x 29, symmetric positive definite) from the current kinematics.
void compute_mass_matrix(const OccupantModel& model, OccupantData& data);

}  // namespace seatsim
