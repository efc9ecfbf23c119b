#pragma once
// The occupant's right-hand side: Eq. (2), A(q) vdot = B + P + R + Q, solved for vdot.
#include "dynamics/occupant_data.hpp"
#include "dynamics/occupant_model.hpp"

namespace seatsim {

// Needs current kinematics (compute_kinematics) and the external wrenches of this evaluation
// already in data. Adds joint resistance, builds A by CRBA and B + P + Q by RNEA, factors A by
// the tree-sparse Cholesky below and fills data.vdot. Locked DOFs get vdot = 0. gravity: world axes, m/s^2.
// No allocation, no exceptions.
void compute_forward_dynamics(const OccupantModel& model, OccupantData& data, const Vec3& gravity);

// A = L^T L exploiting the tree's branch-induced sparsity (Featherstone 2008 §6.5): L^T overwrites
// the upper triangle of `a`; only entries (i, k) with i = k or i an ancestor DOF of k are read or
// written (the rest of `a`, the strict lower triangle included, is left as it was). A must be SPD.
void factor_tree_cholesky(MatV& a);
// Solves A x = b in place with the factor of factor_tree_cholesky.
void solve_tree_cholesky(const MatV& factor, VecV& x);

}  // namespace seatsim
