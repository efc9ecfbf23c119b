#pragma once
// Loads on the seat structure: nodal forces and moments, the seat-cushion resultant spread
// parabolically over nine pan nodes, and back-cushion loads along the back's side members
// (paper, "Seat Model"). All loads are forces on the seat, global (aircraft) axes, N and N m.
#include <Eigen/Core>
#include <array>

#include "math/types.hpp"
#include "seat/seat_model.hpp"

namespace seatsim {

// A zero load vector (6 per node).
Eigen::VectorXd make_seat_load_vector(const SeatModel& model);

void add_nodal_load(const SeatModel& model, Eigen::VectorXd& loads, int node, const Vec3& force,
                    const Vec3& moment = Vec3::Zero());

// Share of the cushion resultant taken by one pan node.
struct PanLoadShare {
  int node = -1;
  double weight = 0.0;  // fraction of the resultant, Σ = 1
};
inline constexpr int kPanLoadNodes = 9;  // the paper's nine nodes

// Spreads `force` (acting at `point`) over the nine pan nodes nearest the point with a
// paraboloid pressure p(r) ∝ 1 − r²/R², R = distance to the tenth-nearest pan node (so the
// node that enters or leaves the nine as the occupant moves carries zero load at that instant:
// the distribution is continuous in the point). With fewer than ten pan nodes, R is 1.5 × the
// largest distance. The weights sum to 1 (the force resultant is exact); the moment of the
// distributed loads about the point is not exactly zero (error = resultant × offset of the
// weighted centroid of the nodes from the point). Returns the number of nodes used (<= 9) and
// writes their shares if `shares` is given. No allocation.
int distribute_pan_load(const SeatModel& model, const Vec3& point, const Vec3& force, Eigen::VectorXd& loads,
                        std::array<PanLoadShare, kPanLoadNodes>* shares = nullptr);

// Back-cushion load: half of `force` goes to each back side member (left, right node chains from
// SeatDescription), applied at the point of the member nearest `point` and split between the two
// nodes of that segment by the lever rule (statically exact along the member).
void distribute_back_load(const SeatModel& model, const Vec3& point, const Vec3& force, Eigen::VectorXd& loads);

}  // namespace seatsim
