#pragma once
// Seat-pan membrane: a flat constant-strain triangle (CST) in plane stress, carrying the pan's
// in-plane (diaphragm) forces between the frame members. It has no bending stiffness and no
// rotational DOF. Out-of-plane load on the pan reaches the frame as through a uniformly
// tensioned membrane (N0 ∇²w = −p on a frame that holds it): the discrete Laplacian of the
// triangles (compute_membrane_laplacian) gives the harmonic weights that compile_seat_model uses
// to tie interior pan nodes to the frame nodes and to pass their loads on (seat_model.hpp).
#include <Eigen/Core>

#include "math/types.hpp"

namespace seatsim {

using Matrix9 = Eigen::Matrix<double, 9, 9>;
using Vector9 = Eigen::Matrix<double, 9, 1>;

struct MembraneProperties {
  double youngs_modulus = 0.0;  // E of the pan sheet, Pa
  double poisson_ratio = 0.0;   // nu, -
  double thickness = 0.0;       // t, m
};

// 9 x 9 in-plane stiffness on the global translations [u1 (xyz), u2, u3], N/m:
// K = t A Bᵀ D B (Zienkiewicz & Taylor, The Finite Element Method Vol. 1, 6th ed., §6.2).
// Zero matrix for a degenerate triangle.
Matrix9 compute_membrane_stiffness(const Vec3& p1, const Vec3& p2, const Vec3& p3, const MembraneProperties& m);

// 3 x 3 discrete Laplacian L_ij = A ∇N_i·∇N_j of the linear triangle (m^0). N0·L is the
// transverse stiffness of a membrane under isotropic tension N0 (Cook et al., Concepts and
// Applications of FEA, 4th ed., §18.3).
Eigen::Matrix3d compute_membrane_laplacian(const Vec3& p1, const Vec3& p2, const Vec3& p3);

// In-plane strain (εx, εy, γxy) in the element's own axes (x along p1->p2, y in-plane,
// normal = x × (p3 − p1)), from the global nodal translations.
Eigen::Vector3d compute_membrane_strain(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vector9& u);

// Unit normal and area of the triangle.
Vec3 membrane_normal(const Vec3& p1, const Vec3& p2, const Vec3& p3);
double membrane_area(const Vec3& p1, const Vec3& p2, const Vec3& p3);

}  // namespace seatsim
