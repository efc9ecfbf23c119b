#include "crash/pulse.hpp"

#include <cmath>
#include <stdexcept>

namespace seatsim {

const char* to_string(PulseShape s) {
  switch (s) {
    case PulseShape::none: return "none";
    case PulseShape::half_sine: return "half_sine";
    case PulseShape::triangle: return "triangle";
    case PulseShape::trapezoid: return "trapezoid";
  }
  return "?";
}

Vec3 impact_direction(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

Pulse make_pulse(const PulseSpec& s) {
  Pulse p;
  p.shape = s.shape;
  p.start_time = s.start_time;
  p.impact_direction = impact_direction(s.azimuth, s.elevation);
  if (s.shape == PulseShape::none) {
    if (s.peak || s.duration || s.velocity_change)
      throw std::invalid_argument("peak, duration or velocity_change given but shape is 'none'");
    return p;
  }
  // Area factor k: velocity change = k * peak * duration (half-sine 2/pi, triangle 1/2).
  const int given = (s.peak ? 1 : 0) + (s.duration ? 1 : 0) + (s.velocity_change ? 1 : 0);
  if (s.shape == PulseShape::trapezoid) {
    if (!s.peak || !s.rise_time) throw std::invalid_argument("a trapezoid needs peak and rise_time");
    const double rise = *s.rise_time;
    const double fall = s.fall_time ? *s.fall_time : rise;
    double duration = 0.0;
    if (s.duration && s.velocity_change)
      throw std::invalid_argument("give duration or velocity_change for a trapezoid, not both");
    if (s.duration) duration = *s.duration;
    else if (s.velocity_change) duration = *s.velocity_change / *s.peak + 0.5 * (rise + fall);
    else throw std::invalid_argument("a trapezoid needs duration or velocity_change");
    if (rise + fall > duration)
      throw std::invalid_argument("rise_time + fall_time exceed the trapezoid's duration");
    p.peak = *s.peak;
    p.duration = duration;
    p.rise_time = rise;
    p.fall_time = fall;
    return p;
  }
  if (s.fall_time) throw std::invalid_argument("fall_time applies to a trapezoid only");
  if (given != 2)
    throw std::invalid_argument("give exactly two of peak, duration and velocity_change");
  const double k = (s.shape == PulseShape::half_sine) ? 2.0 / kPi : 0.5;
  double peak = s.peak.value_or(0.0), duration = s.duration.value_or(0.0);
  if (!s.peak) peak = *s.velocity_change / (k * duration);
  if (!s.duration) duration = *s.velocity_change / (k * peak);
  p.peak = peak;
  p.duration = duration;
  if (s.shape == PulseShape::triangle) {
    p.rise_time = s.rise_time ? *s.rise_time : 0.5 * duration;
    if (p.rise_time > duration) throw std::invalid_argument("rise_time exceeds the duration");
  } else if (s.rise_time) {
    throw std::invalid_argument("rise_time applies to triangle and trapezoid pulses only");
  }
  return p;
}

double pulse_magnitude(const Pulse& p, double t) {
  const double s = t - p.start_time;
  if (p.shape == PulseShape::none || s <= 0.0 || s >= p.duration) return 0.0;
  switch (p.shape) {
    case PulseShape::half_sine: return p.peak * std::sin(kPi * s / p.duration);
    case PulseShape::triangle:
      if (s <= p.rise_time) return p.rise_time > 0 ? p.peak * s / p.rise_time : p.peak;
      return p.peak * (p.duration - s) / (p.duration - p.rise_time);
    case PulseShape::trapezoid:
      if (s < p.rise_time) return p.peak * s / p.rise_time;
      if (s > p.duration - p.fall_time) return p.peak * (p.duration - s) / p.fall_time;
      return p.peak;
    case PulseShape::none: break;
  }
  return 0.0;
}

double pulse_velocity_change(const Pulse& p) {
  switch (p.shape) {
    case PulseShape::none: return 0.0;
    case PulseShape::half_sine: return 2.0 * p.peak * p.duration / kPi;
    case PulseShape::triangle: return 0.5 * p.peak * p.duration;
    case PulseShape::trapezoid: return p.peak * (p.duration - 0.5 * (p.rise_time + p.fall_time));
  }
  return 0.0;
}

}  // namespace seatsim
