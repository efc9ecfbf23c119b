#include "report/plot_axis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seatsim {

AxisRange nice_axis(std::span<const double> values, double margin) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return nice_axis(lo, hi, margin);
}

AxisRange nice_axis(double lo, double hi, double margin_fraction) {
  if (!(lo <= hi)) lo = hi = 0.0;  // no finite value
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double half = std::abs(lo) > 10.0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= half;
    hi += half;
  }
  // A margin, so a peak does not sit on the frame; an end at exactly 0 stays there.
  const double margin = margin_fraction * (hi - lo);
  if (lo != 0.0) lo -= margin;
  if (hi != 0.0) hi += margin;
  // Step: the smallest 1-2-5 x 10^k that covers the span in at most 10 intervals (then at least
  // 4, since the next smaller step would have needed more than 10).
  const double span = hi - lo;
  const double decade = std::pow(10.0, std::floor(std::log10(span / 10.0)));
  double step = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * decade;
    if (std::ceil(hi / step - 1e-9) - std::floor(lo / step + 1e-9) <= 10.0) break;
  }
  AxisRange r;
  r.step = step;
  r.lo = std::floor(lo / step + 1e-9) * step;
  r.hi = std::ceil(hi / step - 1e-9) * step;
  return r;
}

}  // namespace seatsim
