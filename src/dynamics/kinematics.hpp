#pragma once
// Forward kinematics, quaternion kinematics and external loads of the occupant.
#include "dynamics/occupant_data.hpp"
#include "dynamics/occupant_model.hpp"

namespace seatsim {

// Segment poses, CoM positions, velocities (world and spatial body), velocity-product terms and
// motion subspaces from data.q and data.v. Every other occupant function assumes it is current.
void compute_kinematics(const OccupantModel& model, OccupantData& data);

// dq/dt from (q, v): pelvis position rate = v[0..2]; quaternions q' = 1/2 q (x) (0, w) with w the
// body-axes (pelvis) or child-axes relative (ball joints) angular velocity; hinge angle rate = v.
void compute_position_derivative(const OccupantModel& model, const VecQ& q, const VecV& v,
                                 VecQ& qdot);

// Rescales the seven quaternions of q to unit length (call after each integrator step).
void normalize_positions(const OccupantModel& model, VecQ& q);

// q advanced by v * dt along the exact exponential map of each quaternion (for tests, initial
// conditions and fixed-step schemes).
void integrate_positions(const OccupantModel& model, VecQ& q, const VecV& v, double dt);

// Sets every external force and moment to zero (start of each right-hand side).
// Inline, like add_wrench: a right-hand side makes 15 of these calls, ~17 instructions each
// out of line for six additions.
inline void clear_external_wrenches(OccupantData& data) {
  for (int i = 0; i < kNumSegments; ++i) {
    data.external_force[i].setZero();
    data.external_moment[i].setZero();
  }
}
// Adds a force (world axes, N) acting at a point (world, m) on a segment: the force plus its
// moment about the segment CoM. Needs current kinematics.
void add_force_at_point(OccupantData& data, int segment, const Vec3& point_world,
                        const Vec3& force_world);
// Adds a force (world, N) and moment (world, N m, about the CoM) to a segment.
inline void add_wrench(OccupantData& data, int segment, const Vec3& force_world, const Vec3& moment_world) {
  data.external_force[segment] += force_world;
  data.external_moment[segment] += moment_world;
}

}  // namespace seatsim
