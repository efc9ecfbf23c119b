// filter_j211_x4 against filter_j211 channel by channel: the same bits in every lane, for
// every class, short and long series (the < 3 sample and the clipped-extension cases), rough
// random inputs, repeated lanes, and a NaN in one lane that must not reach the others.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

#include "injury/j211_filter.hpp"

namespace seatsim {
namespace j211_x4_test {

void expect_same_bits(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got[k]), std::bit_cast<std::uint64_t>(want[k])) << k;
}

TEST(J211x4, EachLaneIsFilterJ211BitForBit) {
  std::mt19937 rng(211);
  std::normal_distribution<double> g(0.0, 50.0);
  for (double dt : {5e-5, 1e-4}) {
    for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
      for (std::size_t n : {0u, 1u, 2u, 3u, 5u, 11u, 150u, 1200u, 4001u}) {
        std::array<std::vector<double>, 4> x;
        for (auto& v : x) {
          v.resize(n);
          double level = g(rng);
          for (double& e : v) e = (level += 0.1 * g(rng)) + g(rng);
        }
        if (n > 7) x[2][n / 2] = std::nan("");  // lane 2 only
        const auto y = filter_j211_x4({x[0], x[1], x[2], x[3]}, dt, cfc);
        for (std::size_t l = 0; l < 4; ++l) {
          SCOPED_TRACE(testing::Message() << "dt " << dt << " cfc " << cfc << " n " << n << " lane " << l);
          expect_same_bits(y[l], filter_j211(x[l], dt, cfc));
        }
        // One channel in every lane, as compute_injury pads a short group.
        const auto r = filter_j211_x4({x[1], x[1], x[1], x[1]}, dt, cfc);
        for (std::size_t l = 0; l < 4; ++l) expect_same_bits(r[l], filter_j211(x[1], dt, cfc));
      }
    }
  }
}

TEST(J211x4, LengthsMustAgree) {
  const std::vector<double> a(100, 1.0), b(99, 1.0);
  EXPECT_THROW(filter_j211_x4({a, a, b, a}, 5e-5, 1000.0), std::invalid_argument);
}

}  // namespace j211_x4_test
}  // namespace seatsim
