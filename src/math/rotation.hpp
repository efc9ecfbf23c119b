#pragma once
// Rotations: the paper's Euler convention and quaternion helpers.
//
// Euler angles (Laananen, "Equations of Motion", Fig. 2): yaw psi about Z, then pitch theta about
// the new y', then roll phi about x'': R = Rz(psi) * Ry(theta) * Rx(phi). R maps segment axes to
// the reference (inertial or aircraft) axes: v_ref = R * v_seg.
// Quaternions are Eigen's (w, x, y, z) unit quaternions with the same meaning as R.
#include "math/types.hpp"

namespace seatsim {

struct EulerAngles {
  double yaw = 0.0;    // psi, about Z (rad)
  double pitch = 0.0;  // theta, about y' (rad), in [-pi/2, pi/2]
  double roll = 0.0;   // phi, about x'' (rad)
};

// R = Rz(yaw) Ry(pitch) Rx(roll).
Mat3 matrix_from_euler(const EulerAngles& angles);
// Inverse of matrix_from_euler. Pitch is in [-pi/2, pi/2]; at |pitch| = 90 deg (gimbal lock) only
// yaw - roll (pitch +90) or yaw + roll (pitch -90) is defined: roll is then set to 0 and the whole
// rotation about the vertical is given to yaw, so matrix_from_euler(result) still equals R.
EulerAngles euler_from_matrix(const Mat3& rotation);

// Rotation about a single axis by angle (rad), right-handed.
Mat3 rotation_x(double angle);
Mat3 rotation_y(double angle);
Mat3 rotation_z(double angle);

// Exponential map: unit quaternion of the rotation by the vector phi (axis * angle, rad).
Quat quat_from_rotation_vector(const Vec3& phi);
// Logarithm: rotation vector (axis * angle, angle in [0, pi]) of a unit quaternion.
Vec3 rotation_vector_from_quat(const Quat& q);

}  // namespace seatsim
