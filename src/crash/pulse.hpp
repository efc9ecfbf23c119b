#pragma once
// Built-in crash pulses: half-sine, triangle, trapezoid, given by two of peak, duration and
// velocity change. The pulse is the magnitude of the aircraft's deceleration along the impact
// vector; its integral is the velocity change.
#include <optional>
#include <string>

#include "math/types.hpp"

namespace seatsim {

enum class PulseShape { none, half_sine, triangle, trapezoid };

struct Pulse {
  PulseShape shape = PulseShape::none;
  double peak = 0.0;        // m/s^2
  double duration = 0.0;    // s, total
  double rise_time = 0.0;   // s: triangle time of peak; trapezoid onset
  double fall_time = 0.0;   // s: trapezoid offset
  double start_time = 0.0;  // s
  Vec3 impact_direction = Vec3::UnitX();  // unit vector in aircraft axes
};

struct PulseSpec {
  PulseShape shape = PulseShape::none;
  std::optional<double> peak, duration, velocity_change, rise_time, fall_time;
  double start_time = 0.0;
  double azimuth = 0.0, elevation = 0.0;  // rad
};

// Resolves a spec into a pulse. Throws std::invalid_argument with a message naming the missing
// or inconsistent keys (the case compiler turns it into a CaseError).
Pulse make_pulse(const PulseSpec& spec);

// Deceleration magnitude at time t (m/s^2); zero outside the pulse.
double pulse_magnitude(const Pulse& p, double t);
// Closed-form velocity change of the pulse: half-sine 2AT/pi, triangle AT/2, trapezoid
// A (T - (rise + fall)/2).
double pulse_velocity_change(const Pulse& p);
// Unit impact vector from azimuth (x towards y) and elevation (above the x-y plane).
Vec3 impact_direction(double azimuth, double elevation);

const char* to_string(PulseShape s);

}  // namespace seatsim
