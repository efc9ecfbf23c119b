#pragma once
// Random sampling for sweeps, written out over std::mt19937_64 (whose output sequence the C++
// standard fixes, [rand.predef]) because the standard library's distributions differ between
// implementations: the same seed must give the same variants with any compiler.
#include <cstdint>
#include <random>
#include <vector>

namespace seatsim {

// SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators"):
// one step of the mixer, used to derive well-separated seeds from (sweep seed, run index).
std::uint64_t splitmix64(std::uint64_t x);

// The seed of run `index` of a sweep with seed `sweep_seed`: splitmix64(sweep_seed ^ index).
std::uint64_t run_seed(std::uint64_t sweep_seed, std::uint64_t index);

// Uniform on the open interval (0, 1): the top 53 bits of one draw, offset by half a step, so
// neither 0 nor 1 can occur (inverse CDFs are then finite).
double uniform_open01(std::mt19937_64& rng);

// Uniform integer in [0, n) by rejection (no modulo bias); n >= 1.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n);

// Inverse of the standard normal CDF, p in (0, 1): Acklam's rational approximation (relative
// error 1.15e-9) refined by one Halley step on erfc, giving full double precision.
double normal_quantile(double p);

enum class DistributionKind { uniform, normal, lognormal };

// A distribution of one parameter, in SI: uniform on [a, b]; normal with mean a, standard
// deviation b; lognormal with median a (> 0) and log-space standard deviation b (ln X ~ N(ln a, b)).
struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  double a = 0.0, b = 0.0;
};

// The value at cumulative probability u in (0, 1) (inverse transform sampling).
double distribution_quantile(const Distribution& d, double u);

// Latin hypercube design (McKay, Beckman & Conover 1979): for each of `dims` dimensions a random
// permutation of the `runs` strata (Fisher-Yates with `design_rng`), and within each stratum a
// uniform offset drawn from run i's own generator seeded with run_seed(sweep_seed, i).
// Returns u[i][k] in (0, 1), each column having exactly one value in each [j/runs, (j+1)/runs).
std::vector<std::vector<double>> latin_hypercube(std::size_t runs, std::size_t dims, std::uint64_t sweep_seed);

// Plain Monte Carlo: u[i][k] drawn in order k = 0.. from run i's generator (run_seed).
std::vector<std::vector<double>> monte_carlo(std::size_t runs, std::size_t dims, std::uint64_t sweep_seed);

}  // namespace seatsim
