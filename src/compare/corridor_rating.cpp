// ISO/TS 18571 corridor rating (criteria.md 7.1, "Corridor Z").
#include <algorithm>
#include <cmath>

#include "compare/iso18571.hpp"

namespace seatsim {

double corridor_rating(std::span<const double> t, std::span<const double> c) {
  if (t.empty()) return 0.0;
  double t_norm = 0.0;
  for (double x : t) t_norm = std::max(t_norm, std::abs(x));
  const double di = kCorridorInner * t_norm, dout = kCorridorOuter * t_norm;
  double sum = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double d = std::abs(t[i] - c[i]);
    if (d <= di) sum += 1.0;  // a zero reference (t_norm = 0) rates C = T as inside
    else if (d < dout) sum += std::pow((dout - d) / (dout - di), kCorridorExponent);
  }
  return sum / static_cast<double>(t.size());
}

}  // namespace seatsim
