// Spearman's rho (src/sweep/rank_correlation.cpp) against the closed form without ties.
#include <gtest/gtest.h>

#include <cmath>

#include "sweep/rank_correlation.hpp"

namespace seatsim {
namespace rank_correlation_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace rank_correlation_test;
namespace rank_correlation_test {

TEST(RankCorrelation, TiesShareTheirAverageRank) {
  EXPECT_EQ(average_ranks({10, 20, 20, 30}), (std::vector<double>{1, 2.5, 2.5, 4}));
  EXPECT_EQ(average_ranks({3, 1, 2}), (std::vector<double>{3, 1, 2}));
}

// Without ties rho = 1 - 6 sum d^2 / (n (n^2 - 1)) (Spearman 1904); the example is the
// IQ / hours-of-TV table used in textbooks, sum d^2 = 194, rho = -29/165.
TEST(RankCorrelation, MatchesTheClosedFormWithoutTies) {
  const std::vector<double> iq = {106, 86, 100, 101, 99, 103, 97, 113, 112, 110};
  const std::vector<double> tv = {7, 0, 27, 50, 28, 29, 20, 12, 6, 17};
  const auto rx = average_ranks(iq), ry = average_ranks(tv);
  double d2 = 0;
  for (std::size_t i = 0; i < iq.size(); ++i) d2 += (rx[i] - ry[i]) * (rx[i] - ry[i]);
  EXPECT_EQ(d2, 194.0);
  const double n = 10;
  EXPECT_NEAR(*spearman_rho(iq, tv), 1 - 6 * d2 / (n * (n * n - 1)), 1e-15);
  EXPECT_NEAR(*spearman_rho(iq, tv), -29.0 / 165.0, 1e-15);
}

TEST(RankCorrelation, AnyMonotoneRelationScoresOne) {
  std::vector<double> x, up, down;
  for (int i = 1; i <= 20; ++i) {
    x.push_back(i);
    up.push_back(std::exp(0.3 * i));
    down.push_back(-std::pow(i, 3));
  }
  EXPECT_NEAR(*spearman_rho(x, up), 1.0, 1e-15);
  EXPECT_NEAR(*spearman_rho(x, down), -1.0, 1e-15);
}

TEST(RankCorrelation, NothingForTooFewOrConstant) {
  EXPECT_FALSE(spearman_rho({1, 2}, {3, 4}));
  EXPECT_FALSE(spearman_rho({1, 2, 3}, {5, 5, 5}));
}

}  // namespace
}  // namespace seatsim
