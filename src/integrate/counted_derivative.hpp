#pragma once
// Calls System::derivative and counts the calls (the right-hand side is the cost of a run:
// kinematics, contacts, belts and a 29 x 29 solve for the occupant).
#include <cmath>

#include "integrate/ode_system.hpp"

namespace seatsim {

template <OdeSystem System>
struct CountedDerivative {
  System& system;
  long calls = 0;

  void operator()(double t, const StateOf<System>& y, StateOf<System>& dydt) {
    ++calls;
    system.derivative(t, y, dydt);
  }
};

// Outcome of one attempted step: weighted RMS error (<= 1 passes; see error_norm.hpp) and
// whether every state and derivative computed was finite.
struct StepTrial {
  double error = 0.0;
  bool finite = true;
};

// Elementary step-size factor for a method whose local error is O(h^(1/exponent)):
// safety * err^(-exponent), limited to [fac_min, fac_max]. Hairer, Norsett & Wanner I, Eq. (4.13).
inline double elementary_step_factor(double error, double exponent, double fac_min, double fac_max) {
  constexpr double kSafety = 0.9;  // Hairer I, Sec. II.4: 0.8-0.9 keeps rejections rare
  if (!(error > 0.0)) return fac_max;
  const double fac = kSafety * std::pow(error, -exponent);
  return fac < fac_min ? fac_min : (fac > fac_max ? fac_max : fac);
}

}  // namespace seatsim
