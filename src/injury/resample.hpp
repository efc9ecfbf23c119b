#pragma once
// Linear resampling of a measured channel onto the uniform 20 kHz time base on which seatsim
// computes every injury criterion (criteria are defined on a fixed rate so that simulated and
// measured records are treated alike).
#include <span>
#include <vector>

namespace seatsim {

// Criteria sample rate: 20 kHz = 2x J211's 10 x F_H recommendation for CFC 1000 (criteria.md
// §6.1-6.2: the bilinear warping of the CFC 1000 filter stays < 0.2 % in cut-off at 20 kHz).
inline constexpr double kInjurySampleRate = 20000.0;       // Hz
inline constexpr double kInjuryDt = 1.0 / kInjurySampleRate;  // s

struct UniformGrid {
  double t0_s = 0.0;      // time of the first sample, s
  double dt_s = kInjuryDt;  // sample period, s
  std::size_t count = 0;  // number of samples
};

// Grid of period dt_s from t_first to the last multiple of dt_s not after t_last.
UniformGrid make_uniform_grid(double t_first_s, double t_last_s, double dt_s = kInjuryDt);

// Piecewise-linear interpolation of (time, value) onto `grid`. `time_s` must be strictly
// increasing (checked by the reader); grid points outside [time.front(), time.back()] hold the
// end value.
std::vector<double> resample_linear(std::span<const double> time_s, std::span<const double> value,
                                    const UniformGrid& grid);

}  // namespace seatsim
