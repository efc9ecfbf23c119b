#include "sweep/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace seatsim {

std::uint64_t splitmix64(std::uint64_t x) {
  // Constants of the reference implementation (Vigna, splitmix64.c).
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t run_seed(std::uint64_t sweep_seed, std::uint64_t index) { return splitmix64(sweep_seed ^ index); }

double uniform_open01(std::mt19937_64& rng) {
  const std::uint64_t top53 = rng() >> 11;
  return (static_cast<double>(top53) + 0.5) * 0x1.0p-53;
}

std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  // Accept draws below the largest multiple of n that fits, so every residue is equally likely.
  const std::uint64_t limit = std::uint64_t(-1) - std::uint64_t(-1) % n;
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

double normal_quantile(double p) {
  // Acklam (2003), "An algorithm for computing the inverse normal cumulative distribution
  // function": coefficients of the central and tail rational approximations.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  double x;
  if (p < p_low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - p_low) {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One Halley step (Acklam's refinement): e = Phi(x) - p with Phi(x) = erfc(-x/sqrt2)/2.
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double distribution_quantile(const Distribution& d, double u) {
  switch (d.kind) {
    case DistributionKind::uniform: return d.a + (d.b - d.a) * u;
    case DistributionKind::normal: return d.a + d.b * normal_quantile(u);
    case DistributionKind::lognormal: return d.a * std::exp(d.b * normal_quantile(u));
  }
  return d.a;
}

std::vector<std::vector<double>> monte_carlo(std::size_t runs, std::size_t dims, std::uint64_t sweep_seed) {
  std::vector<std::vector<double>> u(runs, std::vector<double>(dims));
  for (std::size_t i = 0; i < runs; ++i) {
    std::mt19937_64 rng(run_seed(sweep_seed, i));
    for (std::size_t k = 0; k < dims; ++k) u[i][k] = uniform_open01(rng);
  }
  return u;
}

std::vector<std::vector<double>> latin_hypercube(std::size_t runs, std::size_t dims, std::uint64_t sweep_seed) {
  std::vector<std::vector<double>> u(runs, std::vector<double>(dims));
  // The permutations come from one generator of the design (seeded apart from every run's).
  std::mt19937_64 design_rng(splitmix64(~sweep_seed));
  std::vector<std::vector<std::size_t>> stratum(dims, std::vector<std::size_t>(runs));
  for (std::size_t k = 0; k < dims; ++k) {
    auto& perm = stratum[k];
    for (std::size_t i = 0; i < runs; ++i) perm[i] = i;
    for (std::size_t i = runs; i > 1; --i) std::swap(perm[i - 1], perm[uniform_below(design_rng, i)]);
  }
  for (std::size_t i = 0; i < runs; ++i) {
    std::mt19937_64 rng(run_seed(sweep_seed, i));
    for (std::size_t k = 0; k < dims; ++k)
      // Rounding can carry the top stratum to exactly 1; keep u inside (0, 1).
      u[i][k] = std::min((static_cast<double>(stratum[k][i]) + uniform_open01(rng)) / static_cast<double>(runs),
                         std::nextafter(1.0, 0.0));
  }
  return u;
}

}  // namespace seatsim
