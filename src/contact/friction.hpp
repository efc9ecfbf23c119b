#pragma once
// Regularised Coulomb friction between a body surface and a cushion, floor or cabin plane.
#include <algorithm>
#include <string_view>

#include "math/types.hpp"

namespace seatsim {

// Stick velocity v_eps of the regularisation, m/s. [D] Chosen, not measured: below v_eps the
// friction force grows linearly with slip speed (a stiff viscous "stick" zone), so a body under a
// tangential load below mu*Fn creeps at v = v_eps * Ft/(mu*Fn) < v_eps instead of sticking. 0.05 m/s
// is small against occupant sliding speeds in a crash (1-10 m/s) and keeps the creep over a 0.2 s
// event below 10 mm, while the stick-zone time constant m*v_eps/(mu*Fn) stays >= ~0.2 ms for a
// 20 kg pelvis at 10 kN with mu = 0.5 (an explicit step of 0.1 ms remains stable).
inline constexpr double kDefaultStickVelocity = 0.05;  // m/s
inline constexpr std::string_view kStickVelocityAssumption =
    "contact friction: regularised Coulomb, linear stick zone below v_eps = 0.05 m/s [D] (docs/contact.md)";

struct FrictionModel {
  double coefficient = 0.0;                        // Coulomb mu, -
  double stick_velocity = kDefaultStickVelocity;   // v_eps, m/s
};

// Friction force on the body: F_t = -mu Fn v_t / max(|v_t|, v_eps), v_t the tangential slip
// velocity of the body relative to the plane (m/s), Fn >= 0 the normal force (N). N.
inline Vec3 friction_force(const FrictionModel& f, double normal_force, const Vec3& slip_velocity) {
  const double speed = slip_velocity.norm();
  return (-f.coefficient * normal_force / std::max(speed, f.stick_velocity)) * slip_velocity;
}

}  // namespace seatsim
