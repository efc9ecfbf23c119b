// filter_j211's second pass, run backwards over the first pass's output and stopped where its
// outputs are no longer kept, against the textbook procedure it replaces (ISO 6487 Annex A /
// SAE J211-1: extend, filter forward, reverse, filter forward again, reverse back, trim),
// written out here: the same numbers bit for bit, for short and long series and every class.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "injury/j211_filter.hpp"

namespace seatsim {
namespace j211_two_pass_test {

void forward_pass(const J211Coefficients& c, std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 3) return;
  const std::size_t m = std::min<std::size_t>(10, n);
  double mean = 0.0;
  for (std::size_t i = 0; i < m; ++i) mean += x[i];
  mean /= static_cast<double>(m);
  double x2 = x[0], x1 = x[1], y2 = mean, y1 = mean;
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

std::vector<double> reverse_filter_reverse(const std::vector<double>& x, double dt, double cfc) {
  const std::size_t n = x.size();
  if (n < 2) return x;
  const J211Coefficients c = compute_j211_coefficients(cfc, dt);
  const auto ten_ms = static_cast<std::size_t>(std::lround(0.01 / dt));
  const double radius = std::sqrt(std::max(-c.b2, 1e-300));
  const auto decay = static_cast<std::size_t>(std::ceil(std::log(1e-7) / std::log(radius)));
  const std::size_t ext = std::min(n - 1, std::max({std::size_t{100}, ten_ms, decay}));
  std::vector<double> w(n + 2 * ext);
  for (std::size_t k = 0; k < ext; ++k) {
    w[ext - 1 - k] = 2.0 * x[0] - x[k + 1];
    w[ext + n + k] = 2.0 * x[n - 1] - x[n - 2 - k];
  }
  std::copy(x.begin(), x.end(), w.begin() + static_cast<std::ptrdiff_t>(ext));
  forward_pass(c, w);
  std::reverse(w.begin(), w.end());
  forward_pass(c, w);
  std::reverse(w.begin(), w.end());
  return {w.begin() + static_cast<std::ptrdiff_t>(ext), w.begin() + static_cast<std::ptrdiff_t>(ext + n)};
}

}  // namespace j211_two_pass_test

TEST(J211TwoPass, BackwardPassGivesTheReversedFiltersBits) {
  std::mt19937_64 rng(211);
  std::normal_distribution<double> noise(0.0, 50.0);
  for (std::size_t n : {2u, 3u, 4u, 5u, 11u, 12u, 101u, 102u, 250u, 4001u}) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = 200.0 * std::sin(0.01 * static_cast<double>(i)) + noise(rng);
    for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
      for (double dt : {5e-5, 1e-4}) {
        const std::vector<double> got = filter_j211(x, dt, cfc);
        const std::vector<double> want = j211_two_pass_test::reverse_filter_reverse(x, dt, cfc);
        ASSERT_EQ(got.size(), want.size());
        EXPECT_EQ(std::memcmp(got.data(), want.data(), n * sizeof(double)), 0) << "n " << n << " cfc " << cfc << " dt " << dt;
      }
    }
  }
}

}  // namespace seatsim
