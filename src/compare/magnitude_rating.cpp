// ISO/TS 18571 magnitude rating (criteria.md 7.1, "Magnitude E_M"): dynamic time warping with a
// Sakoe-Chiba band, squared-difference cost, then the relative L1 error of the warped pair.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "compare/iso18571.hpp"

namespace seatsim {

MagnitudeResult magnitude_rating(std::span<const double> t, std::span<const double> c) {
  const std::size_t n = t.size();
  MagnitudeResult r;
  if (n == 0) return r;
  const std::size_t w = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(kDtwBand * static_cast<double>(n))));
  const double inf = std::numeric_limits<double>::infinity();
  // Accumulated cost D(i, j) for |i - j| <= w, stored row-wise with column offset j - i + w.
  const std::size_t width = 2 * w + 1;
  std::vector<double> d(n * width, inf);
  auto at = [&](std::size_t i, std::size_t j) -> double& { return d[i * width + (j + w - i)]; };
  auto get = [&](std::size_t i, std::size_t j) {
    return (j + w < i || j > i + w) ? inf : d[i * width + (j + w - i)];
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j0 = i > w ? i - w : 0, j1 = std::min(n - 1, i + w);
    for (std::size_t j = j0; j <= j1; ++j) {
      const double cost = (t[i] - c[j]) * (t[i] - c[j]);
      double prev = 0.0;
      if (i > 0 || j > 0) {
        prev = inf;
        if (i > 0 && j > 0) prev = get(i - 1, j - 1);
        if (i > 0) prev = std::min(prev, get(i - 1, j));
        if (j > 0) prev = std::min(prev, get(i, j - 1));
      }
      at(i, j) = cost + prev;
    }
  }
  // Back-track the optimal path from (n-1, n-1); ties prefer the diagonal.
  double num = 0.0, den = 0.0;
  std::size_t i = n - 1, j = n - 1;
  while (true) {
    num += std::abs(c[j] - t[i]);
    den += std::abs(t[i]);
    if (i == 0 && j == 0) break;
    if (i == 0) { --j; continue; }
    if (j == 0) { --i; continue; }
    const double dg = get(i - 1, j - 1), up = get(i - 1, j), left = get(i, j - 1);
    if (dg <= up && dg <= left) --i, --j;
    else if (up <= left) --i;
    else --j;
  }
  r.error = den > 0 ? num / den : (num > 0 ? inf : 0.0);
  const double e = r.error;
  r.rating = e <= 0 ? 1.0 : e >= kMagnitudeMaxError ? 0.0
                                                   : std::pow((kMagnitudeMaxError - e) / kMagnitudeMaxError, kMagnitudeExponent);
  return r;
}

}  // namespace seatsim
