#pragma once
// Head Injury Criterion, HIC = max over t1 < t2, t2 - t1 <= W of
// (t2 - t1) [ (1/(t2 - t1)) \int_{t1}^{t2} a dt ]^2.5, a = resultant head acceleration in g
// (FMVSS 208 S6.2; 14 CFR 25.562(c)(5); criteria.md §1.1).
#include <cstddef>
#include <limits>
#include <span>

namespace seatsim {

inline constexpr double kUnlimitedWindow = std::numeric_limits<double>::infinity();

struct HicResult {
  double value = 0.0;  // HIC (dimensionless, from a in g and t in s)
  double t1_s = 0.0;   // start of the maximising interval, s
  double t2_s = 0.0;   // end of the maximising interval, s
};

// Exact maximum over all sample-instant pairs (t_i, t_j), j > i, t_j - t_i <= max_window_s, of
// the HIC of the piecewise-linear interpolant of a_g (integral by the trapezoidal rule, exact for
// that interpolant). Sample i is at t0_s + i dt_s. Samples first..last (inclusive) are used.
// Pairs are pruned with two upper bounds that cannot miss the maximum (see docs/injury.md §HIC).
// No positive-integral pair: value 0 and t1 = t2 = time of `first`.
HicResult compute_hic(std::span<const double> a_g, double dt_s, double t0_s, double max_window_s,
                      std::size_t first, std::size_t last);

// Whole record.
HicResult compute_hic(std::span<const double> a_g, double dt_s, double t0_s, double max_window_s);

// HIC restricted to the head-contact interval [ta_s, tb_s] (samples inside it), with the rule's
// window (kUnlimitedWindow for 25.562, 0.05 s for 23/27/29.562 [R]). Empty interval: value 0.
HicResult compute_hic_in_interval(std::span<const double> a_g, double dt_s, double t0_s,
                                  double max_window_s, double ta_s, double tb_s);

}  // namespace seatsim
