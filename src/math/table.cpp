#include "math/table.hpp"

#include <algorithm>

namespace seatsim {
namespace {
// Index i of the segment [x[i], x[i+1]] that holds xq (clamped to the first/last segment).
std::size_t segment_of(const std::vector<double>& xs, double xq) {
  auto it = std::upper_bound(xs.begin(), xs.end(), xq);
  std::size_t i = static_cast<std::size_t>(it - xs.begin());
  if (i == 0) return 0;
  return std::min(i - 1, xs.size() - 2);
}
}  // namespace

double interpolate(const Table& t, double xq) {
  if (t.x.empty()) return 0.0;
  if (t.x.size() == 1 || xq <= t.x.front()) return t.y.front();
  if (xq >= t.x.back()) return t.y.back();
  return interpolate_extrapolate(t, xq);
}

double interpolate_extrapolate(const Table& t, double xq) {
  if (t.x.empty()) return 0.0;
  if (t.x.size() == 1) return t.y.front();
  const std::size_t i = segment_of(t.x, xq);
  const double s = (xq - t.x[i]) / (t.x[i + 1] - t.x[i]);
  return t.y[i] + s * (t.y[i + 1] - t.y[i]);
}

double integrate_to(const Table& t, double xq) {
  if (t.x.empty()) return 0.0;
  double sum = 0.0;
  if (xq < t.x.front()) return (xq - t.x.front()) * t.y.front();
  for (std::size_t i = 0; i + 1 < t.x.size(); ++i) {
    if (xq <= t.x[i]) break;
    const double x1 = std::min(xq, t.x[i + 1]);
    const double y1 = interpolate(t, x1);
    sum += 0.5 * (t.y[i] + y1) * (x1 - t.x[i]);
  }
  if (xq > t.x.back()) sum += (xq - t.x.back()) * t.y.back();
  return sum;
}

}  // namespace seatsim
