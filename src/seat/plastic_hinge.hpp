#pragma once
// Plastic hinges at beam ends (paper, "Seat Model": hinges at bar ends when bending moments reach
// limiting values based on the yield strength).
//
// Yield condition at an element end, on the end's generalised forces s = (N, My, Mz):
//   φ(s) = sqrt((My/Mpy)² + (Mz/Mpz)²) + (N/Np)² = 1,
// Mp = σy·Z (fully plastic moment), Np = σy·A (squash load). The circular biaxial term is the
// usual interaction for tubes; the (N/Np)² axial reduction is exact for a solid rectangle in
// uniaxial bending (Neal, The Plastic Methods of Structural Analysis, 3rd ed. 1977, §6.2) and
// within a few per cent for tubes. Torsion and shear are left out of the yield condition.
// Flow is normal to φ (plastic rotations and extension ∝ ∇φ), so a formed hinge keeps its
// moment on the surface while it rotates and the end can still carry forces tangent to it.
#include <Eigen/Core>
#include <limits>

#include "seat/frame_element.hpp"

namespace seatsim {

struct HingeCapacity {
  double squash_load = 0.0;       // Np, N
  double plastic_moment_y = 0.0;  // Mpy, N m
  double plastic_moment_z = 0.0;  // Mpz, N m
};

// s = (N tension-positive, My, Mz) at end 0 or 1 from the local end forces (forces on the element).
Eigen::Vector3d extract_end_forces(const Vector12& local_end_forces, int end);

// φ(s); 1 on the yield surface.
double evaluate_yield_function(const HingeCapacity& c, const Eigen::Vector3d& s);

// ∂φ/∂s (subgradient 0 in bending at My = Mz = 0).
Eigen::Vector3d compute_yield_gradient(const HingeCapacity& c, const Eigen::Vector3d& s);

// Smallest λ in [0, 1] with φ(s0 + λ ds) = 1 while loading (exact proportional stepping: φ is
// convex, so along the step it crosses 1 at most once from below). An end already on or above
// the surface returns 0 if the step pushes φ up, else no crossing. No crossing: +infinity.
double find_yield_crossing(const HingeCapacity& c, const Eigen::Vector3d& s0, const Eigen::Vector3d& ds);

// Column G (12) of the plastic deformation mode of a hinge at `end`: the element end's
// displacement relative to its node is G·μ with μ >= 0 while the hinge loads; G = −Mref ∇φ
// mapped to the local DOFs (u, θy, θz of that end), Mref = max(Mpy, Mpz) only scales μ.
Vector12 compute_hinge_flow(const HingeCapacity& c, const Vector12& local_end_forces, int end);

}  // namespace seatsim
