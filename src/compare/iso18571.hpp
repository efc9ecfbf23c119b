#pragma once
// ISO/TS 18571 objective rating of a comparison (CAE) curve C against a reference (test) curve
// T sampled on the same uniform time base (criteria.md 7.1, from the ISO/TS 18571 reference
// implementation's definitions): corridor Z, phase E_P, magnitude E_M, slope E_S and the
// overall R = 0.4 Z + 0.2 E_P + 0.2 E_M + 0.2 E_S. One file per metric:
// corridor_rating.cpp, phase_rating.cpp, magnitude_rating.cpp, slope_rating.cpp, iso18571.cpp.
#include <span>
#include <string_view>
#include <vector>

namespace seatsim {

// Parameters (criteria.md 7.1 table, the standard's defaults).
inline constexpr double kCorridorInner = 0.05;  // a0: inner half-width / max|T|
inline constexpr double kCorridorOuter = 0.50;  // b0: outer half-width / max|T|
inline constexpr double kCorridorExponent = 2.0;  // k_Z
inline constexpr double kPhaseMaxShift = 0.20;    // eps_P*: largest shift / curve length
inline constexpr double kPhaseExponent = 1.0;     // k_P
inline constexpr double kMagnitudeMaxError = 0.5;  // eps_M*
inline constexpr double kMagnitudeExponent = 1.0;  // k_M
inline constexpr double kDtwBand = 0.10;           // Sakoe-Chiba band / curve length
inline constexpr double kSlopeMaxError = 2.0;      // eps_S*
inline constexpr double kWeightCorridor = 0.4, kWeightPhase = 0.2, kWeightMagnitude = 0.2, kWeightSlope = 0.2;

// Corridor rating Z in [0, 1]: mean over samples of 1 inside the inner corridor, 0 outside the
// outer, ((delta_o - |T - C|) / (delta_o - delta_i))^k_Z between.
double corridor_rating(std::span<const double> test, std::span<const double> cae);

struct PhaseResult {
  double rating = 0.0;   // E_P
  long shift = 0;        // n_eps, samples: C(t + n dt) pairs with T(t); > 0: C lags T
  std::vector<double> test, cae;  // the pair shifted by n_eps, truncated to the overlap
};
// Phase rating: the shift (both directions, at most 20 % of the length) maximising the Pearson
// correlation of the overlapping parts; E_P = ((K - |n|) / K)^k_P, 1 at n = 0, 0 at |n| >= K.
PhaseResult phase_rating(std::span<const double> test, std::span<const double> cae);

struct MagnitudeResult {
  double rating = 0.0;  // E_M
  double error = 0.0;   // eps_mag = ||C_w - T_w||_1 / ||T_w||_1
};
// Magnitude rating on the phase-shifted pair: dynamic time warping (squared-difference cost,
// Sakoe-Chiba band of 10 % of the length), then the relative L1 error of the warped pair.
MagnitudeResult magnitude_rating(std::span<const double> test, std::span<const double> cae);

struct SlopeResult {
  double rating = 0.0;  // E_S
  double error = 0.0;   // eps_slope
};
// Slope rating on the phase-shifted pair: central-difference derivatives, smoothed by a 9-point
// moving average (1, 3, 5, 7 points at the ends); E_S = (eps_S* - eps) / eps_S*, in [0, 1].
SlopeResult slope_rating(std::span<const double> test, std::span<const double> cae, double dt);
// The smoothed derivative used by slope_rating (exposed for tests).
std::vector<double> smoothed_derivative(std::span<const double> x, double dt);

struct Iso18571Rating {
  double corridor = 0.0, phase = 0.0, magnitude = 0.0, slope = 0.0, overall = 0.0;
  long phase_shift_samples = 0;
  double magnitude_error = 0.0, slope_error = 0.0;
};
// All components and the overall rating. The curves must have the same length (>= 3).
Iso18571Rating rate_iso18571(std::span<const double> test, std::span<const double> cae, double dt);

// ISO/TS 18571 grade of an overall rating (criteria.md 7.1 [R]): excellent R > 0.94, good
// 0.80 < R <= 0.94, fair 0.58 < R <= 0.80, poor R <= 0.58.
std::string_view iso18571_grade(double r);

}  // namespace seatsim
