#pragma once
// Closed-form test pulses sampled on a uniform grid, with zero padding before and after, for
// the injury-criteria tests (criteria.md §1.4, §2, §3.1, §9).
#include <cmath>
#include <functional>
#include <vector>

#include "math/types.hpp"

namespace seatsim::test {

// Samples f(t) for t in [-pad, T + pad] (f = 0 outside [0, T]) every dt. Returns values; the
// first sample is at t0 = -pad (returned through *t0 when given).
inline std::vector<double> sample_pulse(const std::function<double(double)>& f, double T,
                                        double dt, double pad, double* t0 = nullptr) {
  const auto n_pad = static_cast<long>(std::lround(pad / dt));
  const auto n_pulse = static_cast<long>(std::lround(T / dt));
  std::vector<double> v;
  for (long k = -n_pad; k <= n_pulse + n_pad; ++k) {
    const double t = static_cast<double>(k) * dt;
    v.push_back(k >= 0 && k <= n_pulse ? f(t) : 0.0);
  }
  if (t0) *t0 = -static_cast<double>(n_pad) * dt;
  return v;
}

inline std::vector<double> half_sine(double A, double T, double dt, double pad, double* t0 = nullptr) {
  return sample_pulse([=](double t) { return A * std::sin(kPi * t / T); }, T, dt, pad, t0);
}
inline std::vector<double> haversine(double A, double T, double dt, double pad, double* t0 = nullptr) {
  return sample_pulse([=](double t) { return A * std::pow(std::sin(kPi * t / T), 2); }, T, dt, pad,
                      t0);
}
inline std::vector<double> triangle(double A, double T, double dt, double pad, double* t0 = nullptr) {
  return sample_pulse([=](double t) { return A * (1.0 - std::abs(2.0 * t / T - 1.0)); }, T, dt,
                      pad, t0);
}
inline std::vector<double> rectangle(double A, double T, double dt, double pad, double* t0 = nullptr) {
  return sample_pulse([=](double) { return A; }, T, dt, pad, t0);
}

}  // namespace seatsim::test
