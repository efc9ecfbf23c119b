// ISO/TS 18571 phase rating (criteria.md 7.1, "Phase E_P"): both shift directions are searched.
#include <cmath>
#include <cstdlib>

#include "compare/iso18571.hpp"

namespace seatsim {
namespace {

// Pearson correlation of a[0..n) and b[0..n); 0 when either is constant.
double pearson(const double* a, const double* b, std::size_t n) {
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double da = a[i] - ma, db = b[i] - mb;
    sab += da * db, saa += da * da, sbb += db * db;
  }
  return (saa > 0 && sbb > 0) ? sab / std::sqrt(saa * sbb) : 0.0;
}

}  // namespace

PhaseResult phase_rating(std::span<const double> t, std::span<const double> c) {
  const long n_total = static_cast<long>(t.size());
  const long k = static_cast<long>(std::floor(kPhaseMaxShift * static_cast<double>(n_total)));
  long best = 0;
  double best_rho = pearson(t.data(), c.data(), t.size());
  // Shifts in order 1, -1, 2, -2, ...: the smallest |n| wins a tie.
  for (long m = 1; m <= k && m < n_total - 1; ++m) {
    for (long n : {m, -m}) {
      const std::size_t len = static_cast<std::size_t>(n_total - m);
      const double rho = n > 0 ? pearson(t.data(), c.data() + m, len) : pearson(t.data() + m, c.data(), len);
      if (rho > best_rho) best_rho = rho, best = n;
    }
  }
  PhaseResult r;
  r.shift = best;
  const long a = std::labs(best);
  r.rating = a == 0 ? 1.0 : a >= k ? 0.0 : std::pow(static_cast<double>(k - a) / static_cast<double>(k), kPhaseExponent);
  const std::size_t len = static_cast<std::size_t>(n_total - a);
  const std::size_t ot = best < 0 ? static_cast<std::size_t>(a) : 0, oc = best > 0 ? static_cast<std::size_t>(a) : 0;
  r.test.assign(t.begin() + static_cast<long>(ot), t.begin() + static_cast<long>(ot + len));
  r.cae.assign(c.begin() + static_cast<long>(oc), c.begin() + static_cast<long>(oc + len));
  return r;
}

}  // namespace seatsim
