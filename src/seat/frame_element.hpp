#pragma once
// 3D Euler–Bernoulli frame element: two nodes, 6 DOF each (3 translations, 3 rotations).
// Local DOF order: [u1 v1 w1 θx1 θy1 θz1  u2 v2 w2 θx2 θy2 θz2], local x from node 1 to node 2,
// local y in the plane of x and the element's orientation vector, z = x × y, then both turned
// about x by the section's principal angle. Shear deformation is neglected (slender seat tubes:
// for L/r > 10 the Timoshenko correction to tip deflection is below about 1 %).
#include <Eigen/Core>

#include "math/types.hpp"

namespace seatsim {

using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Vector12 = Eigen::Matrix<double, 12, 1>;

struct FrameElementProperties {
  double youngs_modulus = 0.0;    // E, Pa
  double shear_modulus = 0.0;     // G, Pa
  double area = 0.0;              // A, m^2
  double second_moment_y = 0.0;   // Iy (bending in the local x–z plane), m^4
  double second_moment_z = 0.0;   // Iz (bending in the local x–y plane), m^4
  double torsion_constant = 0.0;  // J, m^4
  double length = 0.0;            // L, m
};

// Local stiffness (Przemieniecki, Theory of Matrix Structural Analysis, 1968, Eq. 5.115;
// McGuire, Gallagher & Ziemian, Matrix Structural Analysis, 2nd ed., Eq. 4.34).
Matrix12 compute_frame_local_stiffness(const FrameElementProperties& p);

// Rows are the local x, y, z axes in global coordinates. `orientation` is any vector not
// parallel to the element axis that lies in the local x–y plane. Returns a zero matrix when the
// orientation is (nearly) parallel to the axis or the nodes coincide.
Mat3 compute_frame_local_axes(const Vec3& node1, const Vec3& node2, const Vec3& orientation,
                              double principal_angle);

// Block-diagonal global->local transformation diag(R, R, R, R): d_local = T d_global.
Matrix12 expand_frame_rotation(const Mat3& local_axes);

}  // namespace seatsim
