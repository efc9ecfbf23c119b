#include "injury/severity_index.hpp"

#include <cmath>

namespace seatsim {

namespace {
double pow25(double a) {
  const double x = std::abs(a);
  return x * x * std::sqrt(x);
}
}  // namespace

double compute_severity_index(std::span<const double> a_g, double dt_s, double t0_s,
                              double until_s) {
  double si = 0.0;
  for (std::size_t k = 1; k < a_g.size(); ++k) {
    const double ta = t0_s + static_cast<double>(k - 1) * dt_s;
    if (ta >= until_s) break;
    const double tb = ta + dt_s;
    if (tb <= until_s) {
      si += 0.5 * dt_s * (pow25(a_g[k - 1]) + pow25(a_g[k]));
    } else {
      const double f = (until_s - ta) / dt_s;
      const double a_end = a_g[k - 1] + f * (a_g[k] - a_g[k - 1]);
      si += 0.5 * (until_s - ta) * (pow25(a_g[k - 1]) + pow25(a_end));
      break;
    }
  }
  return si;
}

}  // namespace seatsim
