#pragma once
// Joint resistance R of Eq. (2) (paper "Joint Resistance"): per joint a nonlinear torsional
// spring on the deviation from the reference position, a viscous damper and, for a dummy, the
// constant "joint-tightening" moment (SAE J963 / Part 572 "1 g" setting) regularised by tanh.
#include "dynamics/occupant_data.hpp"
#include "dynamics/occupant_model.hpp"

namespace seatsim {

// Spring moment magnitude (N m, >= 0) for a deviation `excess` (rad) beyond a limit: 0 inside,
// k excess^2 / (2 w) over the onset width w, then k (excess - w / 2): C1 continuous.
double compute_stop_moment(const JointResistance& joint, double excess);

// Moment (N m) a hinge applies to its child about +y for angle (rad) and rate (rad/s).
double compute_hinge_resistance(const JointResistance& joint, double angle, double rate);
// Moment (child axes, N m) a ball joint applies to its child for relative rotation vector phi
// (rad) and relative angular velocity w (child axes, rad/s).
Vec3 compute_ball_resistance(const JointResistance& joint, const Vec3& phi, const Vec3& w);

// Fills data.joint_resistance (generalised forces on the joint coordinates; pelvis entries 0).
void compute_joint_resistance(const OccupantModel& model, OccupantData& data);

}  // namespace seatsim
