#include "injury/j211_filter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "math/types.hpp"

namespace seatsim {

J211Coefficients compute_j211_coefficients(double cfc, double dt_s) {
  // criteria.md §6.2: omega_d = 2 pi CFC 2.0775, omega_a = tan(omega_d T / 2).
  const double wd = 2.0 * kPi * cfc * kJ211DesignConstant;
  const double wa = std::tan(wd * dt_s / 2.0);
  const double den = 1.0 + std::sqrt(2.0) * wa + wa * wa;
  J211Coefficients c;
  c.a0 = wa * wa / den;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (wa * wa - 1.0) / den;
  c.b2 = (-1.0 + std::sqrt(2.0) * wa - wa * wa) / den;
  return c;
}

namespace {

// One pass of the 2-pole recursion in place, outputs 0 and 1 initialised with the mean of the
// first (up to) 10 inputs (ISO 6487 Annex A start-up).
void run_two_pole(const J211Coefficients& c, std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 3) return;
  const std::size_t m = std::min<std::size_t>(10, n);
  double mean = 0.0;
  for (std::size_t i = 0; i < m; ++i) mean += x[i];
  mean /= static_cast<double>(m);
  double x2 = x[0], x1 = x[1];  // X[t-2], X[t-1]
  double y2 = mean, y1 = mean;  // Y[t-2], Y[t-1]
  x[0] = mean;
  x[1] = mean;
  for (std::size_t t = 2; t < n; ++t) {
    const double x0 = x[t];
    const double y0 = c.a0 * x0 + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = x0;
    y2 = y1;
    y1 = y0;
    x[t] = y0;
  }
}

// The second (backward) pass: run_two_pole over w read from its end, as if w were reversed,
// with the same operations in the same order (so the same numbers as reversing, filtering and
// reversing back), and only the outputs that land on w[ext, ext + n) kept, in y. The pass stops
// once it has passed w[ext]: the outputs beyond are discarded anyway.
void run_two_pole_backward(const J211Coefficients& c, const std::vector<double>& w, std::size_t ext, std::size_t n,
                           double* y) {
  const std::size_t size = w.size();
  const auto at = [&](std::size_t t) { return w[size - 1 - t]; };  // the reversed sequence
  if (size < 3) {  // run_two_pole leaves so short a sequence as it is
    for (std::size_t k = 0; k < n; ++k) y[k] = w[ext + k];
    return;
  }
  const std::size_t m = std::min<std::size_t>(10, size);
  double mean = 0.0;
  for (std::size_t i = 0; i < m; ++i) mean += at(i);
  mean /= static_cast<double>(m);
  // Reversed index t is w's index size - 1 - t; kept when that is in [ext, ext + n).
  const auto keep = [&](std::size_t t, double v) {
    const std::size_t j = size - 1 - t;
    if (j >= ext && j < ext + n) y[j - ext] = v;
  };
  double x2 = at(0), x1 = at(1);
  double y2 = mean, y1 = mean;
  keep(0, mean);
  keep(1, mean);
  const std::size_t t_end = size - ext;  // reversed index of w[ext], plus one
  // Below t = ext the outputs land on the extension past x's end (w index >= ext + n), from
  // there on on x itself (t < t_end keeps the index >= ext): two loops, no test per sample.
  const auto step = [&](std::size_t t) {
    const double x0 = at(t);
    const double y0 = c.a0 * x0 + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = x0;
    y2 = y1;
    y1 = y0;
    return y0;
  };
  const std::size_t t_kept = std::min(std::max<std::size_t>(ext, 2), t_end);
  for (std::size_t t = 2; t < t_kept; ++t) step(t);
  for (std::size_t t = t_kept; t < t_end; ++t) y[size - 1 - t - ext] = step(t);
}

}  // namespace

std::vector<double> filter_j211(std::span<const double> x, double dt_s, double cfc) {
  const std::size_t n = x.size();
  if (n < 2) return {x.begin(), x.end()};
  const J211Coefficients c = compute_j211_coefficients(cfc, dt_s);
  // Extension: at least ISO 6487's 10 ms (and 100 samples), and long enough for the start-up
  // transient of each pass to decay by 1e-7: the complex pole pair has radius sqrt(-b2).
  const auto ten_ms = static_cast<std::size_t>(std::lround(0.01 / dt_s));
  const double radius = std::sqrt(std::max(-c.b2, 1e-300));
  const auto decay = static_cast<std::size_t>(std::ceil(std::log(1e-7) / std::log(radius)));
  const std::size_t ext = std::min(n - 1, std::max({std::size_t{100}, ten_ms, decay}));
  // Point-reflected extension keeps value and slope continuous at both ends:
  // w[ext - 1 - k] = 2 x[0] - x[k + 1], w[ext + n + k] = 2 x[n - 1] - x[n - 2 - k].
  std::vector<double> w;
  w.reserve(n + 2 * ext);
  for (std::size_t k = ext; k-- > 0;) w.push_back(2.0 * x[0] - x[k + 1]);
  w.insert(w.end(), x.begin(), x.end());
  for (std::size_t k = 0; k < ext; ++k) w.push_back(2.0 * x[n - 1] - x[n - 2 - k]);
  run_two_pole(c, w);
  std::vector<double> y(n);
  run_two_pole_backward(c, w, ext, n, y.data());
  return y;
}

double j211_gain(double cfc, double dt_s, double f_hz) {
  const J211Coefficients c = compute_j211_coefficients(cfc, dt_s);
  const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * f_hz * dt_s);  // z^-1
  const std::complex<double> z2 = z1 * z1;
  const std::complex<double> h = (c.a0 + c.a1 * z1 + c.a2 * z2) / (1.0 - c.b1 * z1 - c.b2 * z2);
  return std::norm(h);  // forward + backward: |H|^2
}

}  // namespace seatsim
