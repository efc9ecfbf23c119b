// ISO/TS 18571 slope rating (criteria.md 7.1, "Slope E_S").
#include <algorithm>
#include <cmath>

#include "compare/iso18571.hpp"

namespace seatsim {

std::vector<double> smoothed_derivative(std::span<const double> x, double dt) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0), s(n, 0.0);
  if (n < 2) return s;
  // Central differences inside, one-sided at the two ends.
  d[0] = (x[1] - x[0]) / dt;
  d[n - 1] = (x[n - 1] - x[n - 2]) / dt;
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - x[i - 1]) / (2 * dt);
  // 9-point centred moving average; within 4 samples of an end the window shrinks to the
  // largest centred one that fits (1, 3, 5, 7 points).
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t h = std::min<std::size_t>({4, i, n - 1 - i});
    double sum = 0;
    for (std::size_t k = i - h; k <= i + h; ++k) sum += d[k];
    s[i] = sum / static_cast<double>(2 * h + 1);
  }
  return s;
}

SlopeResult slope_rating(std::span<const double> t, std::span<const double> c, double dt) {
  const std::vector<double> dt_t = smoothed_derivative(t, dt), dt_c = smoothed_derivative(c, dt);
  double num = 0, den = 0;
  for (std::size_t i = 0; i < dt_t.size(); ++i) num += std::abs(dt_c[i] - dt_t[i]), den += std::abs(dt_t[i]);
  SlopeResult r;
  r.error = den > 0 ? num / den : (num > 0 ? kSlopeMaxError : 0.0);
  r.rating = std::clamp((kSlopeMaxError - r.error) / kSlopeMaxError, 0.0, 1.0);
  return r;
}

}  // namespace seatsim
