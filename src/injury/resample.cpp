#include "injury/resample.hpp"

#include <cmath>

namespace seatsim {

UniformGrid make_uniform_grid(double t_first_s, double t_last_s, double dt_s) {
  UniformGrid g;
  g.t0_s = t_first_s;
  g.dt_s = dt_s;
  if (!(t_last_s >= t_first_s)) return g;
  // 1e-9 guards against a last sample that lands on the grid up to rounding.
  g.count = static_cast<std::size_t>(std::floor((t_last_s - t_first_s) / dt_s + 1e-9)) + 1;
  return g;
}

std::vector<double> resample_linear(std::span<const double> time_s, std::span<const double> value,
                                    const UniformGrid& grid) {
  std::vector<double> out(grid.count, 0.0);
  const std::size_t n = std::min(time_s.size(), value.size());
  if (n == 0) return out;
  std::size_t k = 0;  // time_s[k] <= t < time_s[k+1]; grid times increase so k only advances
  for (std::size_t i = 0; i < grid.count; ++i) {
    const double t = grid.t0_s + static_cast<double>(i) * grid.dt_s;
    if (t <= time_s[0]) {
      out[i] = value[0];
      continue;
    }
    if (t >= time_s[n - 1]) {
      out[i] = value[n - 1];
      continue;
    }
    while (k + 1 < n && time_s[k + 1] <= t) ++k;
    const double f = (t - time_s[k]) / (time_s[k + 1] - time_s[k]);
    out[i] = value[k] + f * (value[k + 1] - value[k]);
  }
  return out;
}

}  // namespace seatsim
