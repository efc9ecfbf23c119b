#pragma once
// The massless buckle B joining lap_left, lap_right and the shoulder section(s) (SOM-LA Fig. 5).
// Massless, so its position is where the section pulls and the body's push balance:
//   r(B) = sum_i T_i(B) e_i(B) + F_c(B) = 0,
// solved by damped Newton on the 3-vector, warm-started from the last accepted position.
// F_c is the pelvis pushing the buckle out when B sinks into the pelvis ellipsoid: a stiff
// penalty along the outward normal (docs/restraint.md §4).
#include "math/types.hpp"
#include "restraint/belt_wrap.hpp"

namespace seatsim {

struct BuckleContact {
  Vec3 force = Vec3::Zero();     // N, world: pelvis on buckle (the pelvis gets the opposite)
  Mat3 jacobian = Mat3::Zero();  // dF/dB, N/m
  double penetration = 0.0;      // m, approximate depth of B inside the pelvis ellipsoid (>= 0)
};

// Penalty contact of the buckle on the pelvis ellipsoid, stiffness k (N/m). The depth is the
// level-set value over its gradient, first order in the distance to the surface.
BuckleContact compute_buckle_contact(const BeltEllipsoid& pelvis, const RestraintBodyMotion& body, const Vec3& b,
                                     double stiffness);

// Linearisation of one section's pull on the buckle, tension T (N) along unit e (from B into
// the section), dT/dL = k (N/m), straight length l (m) of the part ending at B.
// dF/dB = -k e e^T - (T / l)(I - e e^T).
Mat3 section_pull_jacobian(const Vec3& e, double tension, double stiffness, double straight_length);

// One damped Newton step dB solving (J - lambda I) dB = -r. lambda keeps the step finite when
// every section is slack (J = 0): then r = 0 too and dB = 0.
Vec3 buckle_newton_step(const Vec3& residual, const Mat3& jacobian);

// Broyden's ("good") rank-one secant update of the iteration's Jacobian after a step dB that
// changed the residual by dr: J += (dr - J dB) dB^T / (dB^T dB), so that J dB = dr afterwards
// (Broyden 1965; Dennis & Schnabel, Numerical Methods for Unconstrained Optimization, §8.1). It
// corrects what the per-section linearisation misses (the lift-off point and the belt plane
// moving with B), which is what made the plain iteration converge only linearly.
void broyden_update(Mat3& jacobian, const Vec3& step, const Vec3& residual_change);

}  // namespace seatsim
