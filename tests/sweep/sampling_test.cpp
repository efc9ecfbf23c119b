// Sampling for sweeps (src/sweep/sampling.cpp) against independent answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "sweep/sampling.hpp"

namespace seatsim {
namespace sampling_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace sampling_test;
namespace sampling_test {

// Vigna's reference splitmix64.c: state += 0x9e3779b97f4a7c15 before each output, so the k-th
// output (k = 0, 1, ...) of a generator seeded with s is splitmix64(s + k * gamma).
TEST(Sampling, SplitMix64MatchesTheReferenceSequence) {
  constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;
  const std::uint64_t s = 1234567;
  // Outputs of splitmix64.c seeded with 1234567 (the test vector published with Vigna's code and
  // reproduced by e.g. the Rust rand_xoshiro SplitMix64 tests).
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                                    4593380528125082431ULL, 16408922859458223821ULL};
  for (std::uint64_t k = 0; k < 5; ++k) EXPECT_EQ(splitmix64(s + k * kGamma), expected[k]) << k;
}

TEST(Sampling, RunSeedsDifferPerIndexAndRepeatPerSeed) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t i = 0; i < 1000; ++i) seen.insert(run_seed(42, i));
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_EQ(run_seed(42, 7), run_seed(42, 7));
  EXPECT_NE(run_seed(42, 7), run_seed(43, 7));
}

// The standard fixes mt19937_64's output ([rand.predef]: the 10000th of a default-constructed
// engine is 9981545732273789042), so what is built on it is the same on every library.
TEST(Sampling, Mt19937_64IsTheStandardSequence) {
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
}

TEST(Sampling, UniformOpenIntervalNeverHitsTheEnds) {
  std::mt19937_64 rng(1);
  double lo = 1, hi = 0, sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform_open01(rng);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  // Mean 1/2, standard error sqrt(1/12/n) = 6.5e-4: 5 sigma.
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12.0 / n));
}

TEST(Sampling, UniformBelowIsUnbiased) {
  std::mt19937_64 rng(3);
  const int n = 60000;
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) ++counts[uniform_below(rng, 3)];
  // Binomial(n, 1/3): sd = sqrt(n 1/3 2/3) = 115; 5 sigma.
  for (int c : counts) EXPECT_NEAR(c, n / 3.0, 5 * std::sqrt(n * 2.0 / 9.0));
}

// Quantiles of the standard normal by a second algorithm: Wichura (1988), AS 241, as computed by
// Python 3 statistics.NormalDist().inv_cdf (they agree with Abramowitz & Stegun, Table 26.5).
TEST(Sampling, NormalQuantileMatchesTables) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(normal_quantile(0.95), 1.644853626951472, 1e-13);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167813, 1e-12);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-10);
}

// Second method: Phi(x) = erfc(-x/sqrt2)/2 must give back p over the whole range.
TEST(Sampling, NormalQuantileInvertsTheCdf) {
  for (double p : {1e-300, 1e-12, 1e-6, 0.01, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97575, 0.99, 1 - 1e-9}) {
    const double x = normal_quantile(p);
    const double back = 0.5 * std::erfc(-x / std::numbers::sqrt2);
    EXPECT_NEAR(back / p, 1.0, 1e-12) << p;
  }
}

TEST(Sampling, QuantilesOfEachDistribution) {
  EXPECT_DOUBLE_EQ(distribution_quantile({DistributionKind::uniform, 2.0, 6.0}, 0.25), 3.0);
  EXPECT_DOUBLE_EQ(distribution_quantile({DistributionKind::normal, 10.0, 2.0}, 0.5), 10.0);
  EXPECT_NEAR(distribution_quantile({DistributionKind::normal, 10.0, 2.0}, 0.975), 10.0 + 2 * 1.959963984540054, 1e-12);
  // Lognormal: median a; the 97.5 % point is a exp(1.96 sigma).
  EXPECT_NEAR(distribution_quantile({DistributionKind::lognormal, 3.0, 0.2}, 0.5), 3.0, 1e-15);
  EXPECT_NEAR(distribution_quantile({DistributionKind::lognormal, 3.0, 0.2}, 0.975), 3.0 * std::exp(0.2 * 1.959963984540054), 1e-12);
}

TEST(Sampling, LatinHypercubeHasOnePointInEveryStratum) {
  const std::size_t runs = 200, dims = 5;
  const auto u = latin_hypercube(runs, dims, 2026);
  ASSERT_EQ(u.size(), runs);
  for (std::size_t k = 0; k < dims; ++k) {
    std::set<std::size_t> strata;
    for (std::size_t i = 0; i < runs; ++i) {
      ASSERT_GT(u[i][k], 0.0);
      ASSERT_LT(u[i][k], 1.0);
      strata.insert(static_cast<std::size_t>(u[i][k] * runs));
    }
    EXPECT_EQ(strata.size(), runs) << "dimension " << k;
  }
  EXPECT_EQ(latin_hypercube(runs, dims, 2026), u);
  EXPECT_NE(latin_hypercube(runs, dims, 2027), u);
}

TEST(Sampling, MonteCarloNormalHasItsMeanAndDeviation) {
  const std::size_t n = 20000;
  const auto u = monte_carlo(n, 2, 9);
  double s = 0, s2 = 0;
  for (const auto& row : u) {
    const double x = distribution_quantile({DistributionKind::normal, 1.75, 0.07}, row[1]);
    s += x;
    s2 += x * x;
  }
  const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.75, 5 * 0.07 / std::sqrt(double(n)));
  EXPECT_NEAR(sd, 0.07, 5 * 0.07 / std::sqrt(2.0 * n));  // standard error of sd: sigma / sqrt(2n)
  // Run i's draws depend on i alone: the first 10 of a longer sweep are those of a short one.
  const auto shorter = monte_carlo(10, 2, 9);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(shorter[i], u[i]);
}

}  // namespace
}  // namespace seatsim
