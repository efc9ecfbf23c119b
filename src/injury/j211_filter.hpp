#pragma once
// SAE J211-1 (Mar 1995) Appendix C channel-frequency-class filter: a 2-pole Butterworth low-pass
// run forward, then backward over the result (phaseless, 4-pole overall). criteria.md §6.2.
#include <array>
#include <span>
#include <vector>

namespace seatsim {

// Coefficients of Y[t] = a0 X[t] + a1 X[t-1] + a2 X[t-2] + b1 Y[t-1] + b2 Y[t-2] (J211-1 App. C).
struct J211Coefficients {
  double a0 = 0, a1 = 0, a2 = 0;  // feed-forward (dimensionless)
  double b1 = 0, b2 = 0;          // feedback (dimensionless, J211 sign convention: added)
};

// J211-1 App. C design constant: omega_d = 2 pi CFC * 2.0775. Chosen over ISO 6487's 1.25/0.6
// (= 2.0833); the two differ by 0.3 % in cut-off (criteria.md §6.2, [P]).
inline constexpr double kJ211DesignConstant = 2.0775;

// Coefficients for channel frequency class `cfc` (Hz, e.g. 60, 180, 600, 1000) at sample period
// dt_s (s). Requires cfc > 0 and the design frequency below Nyquist (checked by the caller).
J211Coefficients compute_j211_coefficients(double cfc, double dt_s);

// Phaseless CFC filter of a uniformly sampled channel. End treatment (ISO 6487 Annex A style):
// both ends are extended by point reflection x_ext = 2 x_end - x_mirror over
// min(n-1, max(100, 0.01 s / dt, start-up decay to 1e-7)) samples, the first two outputs of each
// pass are initialised with the mean of the first 10 samples fed to that pass, the extensions
// are dropped at the end.
// Returns a copy filtered; an empty or 1-sample input is returned unchanged.
std::vector<double> filter_j211(std::span<const double> x, double dt_s, double cfc);

// filter_j211 of four channels of equal length at once, one per lane of a four-wide pack: each
// output bit for bit filter_j211 of its input, for about the instructions of one channel.
// Throws std::invalid_argument if the lengths differ.
std::array<std::vector<double>, 4> filter_j211_x4(const std::array<std::span<const double>, 4>& x,
                                                  double dt_s, double cfc);

// Magnitude of the forward+backward filter at frequency f_hz (Hz): |H(e^{j w dt})|^2 of the
// 2-pole section. For documentation and corridor checks.
double j211_gain(double cfc, double dt_s, double f_hz);

}  // namespace seatsim
