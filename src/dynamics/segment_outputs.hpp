#pragma once
// What the output code reads from the occupant: orientations relative to the aircraft, joint
// loads in the forms the injury criteria use, energies and momenta.
#include "dynamics/occupant_data.hpp"
#include "dynamics/occupant_model.hpp"
#include "math/rotation.hpp"

namespace seatsim {

// Orientation of a segment relative to the aircraft axes (aircraft_rotation: aircraft -> world),
// in the paper's Euler convention R = Rz(psi) Ry(theta) Rx(phi).
EulerAngles segment_euler_angles(const OccupantData& data, int segment, const Mat3& aircraft_rotation);
// Segment orientation (body -> world) as a unit quaternion.
Quat segment_quaternion(const OccupantData& data, int segment);

// Lumbar load: z force the pelvis applies to the chest at the lumbar joint, chest axes, N;
// positive = compression (the 14 CFR 23/25.562 lumbar criterion reads this).
double lumbar_compression(const OccupantData& data);

// Upper-neck load: what the head applies to the neck at the upper neck joint (occipital condyles),
// head axes x forward, y left, z up. tension = Fz > 0 pulls the head up off the neck;
// flexion = My > 0 tends to rotate the head chin-down (the Nij sign pair).
struct NeckLoad {
  Vec3 force = Vec3::Zero();   // (shear x, shear y, tension), N
  Vec3 moment = Vec3::Zero();  // (Mx, My flexion, Mz), N m
};
NeckLoad upper_neck_load(const OccupantData& data);

// Femur axial load proxy: force along the thigh x axis that the pelvis applies to the thigh at
// the hip, N; positive = compression (pelvis pushes the femur toward the knee). left: thigh_l.
double femur_axial_compression(const OccupantData& data, bool left);

// Kinetic energy sum 1/2 m v^2 + 1/2 w^T I w (J); gravitational potential -sum m g . x (J);
// linear momentum (world, kg m/s); angular momentum about the world origin (world, kg m^2/s).
double kinetic_energy(const OccupantModel& model, const OccupantData& data);
double potential_energy(const OccupantModel& model, const OccupantData& data, const Vec3& gravity);
Vec3 linear_momentum(const OccupantModel& model, const OccupantData& data);
Vec3 angular_momentum(const OccupantModel& model, const OccupantData& data);
// Whole-body CoM (world, m).
Vec3 centre_of_mass(const OccupantModel& model, const OccupantData& data);

}  // namespace seatsim
