// HIC against the closed forms of criteria.md §1.4 / §9 and a brute-force O(n^2) search.
#include "injury/head_injury_criterion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <random>
#include <vector>

#include "pulses.hpp"

namespace seatsim {
namespace head_injury_criterion_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace head_injury_criterion_test;
namespace head_injury_criterion_test {

constexpr double kDt = 5e-5;  // 20 kHz criteria rate

// The search as it was before its rows took running maxima (git 561ea26), kept to check the new
// one gives the same bits and times: each j tested in turn for a strict record.
constexpr std::size_t kPrevMinBlock = 64;
constexpr std::size_t kPrevMaxBlocks = 1024;
double prev_pow5(double d) {
  const double d2 = d * d;
  return d2 * d2 * d;
}
struct PrevBlockPair {
  double bound;
  std::size_t bi, bj;
};

HicResult previous_compute_hic(std::span<const double> a_g, double dt_s, double t0_s, double max_window_s,
                               std::size_t first, std::size_t last) {
  HicResult result;
  const std::size_t n_all = a_g.size();
  if (n_all == 0) return result;
  last = std::min(last, n_all - 1);
  result.t1_s = result.t2_s = t0_s + static_cast<double>(first) * dt_s;
  if (first >= last) return result;
  const std::size_t n = last - first + 1;
  const std::span<const double> a = a_g.subspan(first, n);

  // Longest pair in samples; 1e-9 accepts windows that are a whole number of samples.
  std::size_t w = n - 1;
  if (std::isfinite(max_window_s)) {
    const double ws = std::floor(max_window_s / dt_s + 1e-9);
    if (ws < 1.0) return result;
    w = std::min(w, static_cast<std::size_t>(ws));
  }

  std::vector<double> c(n), s(n);
  c[0] = s[0] = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    c[k] = c[k - 1] + 0.5 * (a[k - 1] + a[k]);
    const double p0 = std::max(a[k - 1], 0.0), p1 = std::max(a[k], 0.0);
    s[k] = s[k - 1] + 0.5 * (p0 * p0 * std::sqrt(p0) + p1 * p1 * std::sqrt(p1));
  }
  std::vector<double> inv_k3(w + 1, 0.0);
  for (std::size_t k = 1; k <= w; ++k) {
    const double kd = static_cast<double>(k);
    inv_k3[k] = 1.0 / (kd * kd * kd);
  }

  const std::size_t block = std::max(kPrevMinBlock, (n + kPrevMaxBlocks - 1) / kPrevMaxBlocks);
  const std::size_t nb = (n + block - 1) / block;
  std::vector<double> cmin(nb), cmax(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t lo = b * block, hi = std::min(n, lo + block);
    const auto [mn, mx] = std::minmax_element(c.begin() + static_cast<std::ptrdiff_t>(lo),
                                              c.begin() + static_cast<std::ptrdiff_t>(hi));
    cmin[b] = *mn;
    cmax[b] = *mx;
  }

  std::vector<PrevBlockPair> pairs;
  for (std::size_t bi = 0; bi < nb; ++bi) {
    const std::size_t ia = bi * block, ib = std::min(n, ia + block) - 1;
    for (std::size_t bj = bi; bj < nb; ++bj) {
      const std::size_t ja = bj * block, jb = std::min(n, ja + block) - 1;
      if (ja > ib && ja - ib > w) break;  // every pair of this and later blocks is too long
      const double d = cmax[bj] - cmin[bi];
      if (d <= 0.0) continue;
      const double si = s[jb] - s[ia];
      double bound = si * si;
      if (bj > bi) {
        const double k = static_cast<double>(ja - ib);
        bound = std::min(bound, prev_pow5(d) / (k * k * k));
      }
      // Relative safety margin so that rounding in the bound can never prune the maximiser.
      pairs.push_back({bound * (1.0 + 1e-9), bi, bj});
    }
  }
  double best = 0.0;
  std::size_t bi_best = 0, bj_best = 0;
  auto evaluate = [&](const PrevBlockPair& p) {
    const std::size_t ia = p.bi * block, ib = std::min(n, ia + block) - 1;
    const std::size_t ja = p.bj * block, jb = std::min(n, ja + block) - 1;
    for (std::size_t i = ia; i <= ib; ++i) {
      const std::size_t j_lo = std::max(ja, i + 1);
      const std::size_t j_hi = std::min(jb, i + w);
      if (j_lo > j_hi) continue;
      const double ci = c[i];
      // Row bounds (1) and (2) for this i alone; same safety margin as the block bounds.
      const double d_row = cmax[p.bj] - ci;
      if (d_row <= 0.0) continue;
      const double si_row = s[j_hi] - s[i];
      const double k_lo = static_cast<double>(j_lo - i);
      if (std::min(si_row * si_row, prev_pow5(d_row) / (k_lo * k_lo * k_lo)) * (1.0 + 1e-9) <= best)
        continue;
      for (std::size_t j = j_lo; j <= j_hi; ++j) {
        const double d = c[j] - ci;
        if (d <= 0.0) continue;
        const double v = prev_pow5(d) * inv_k3[j - i];
        if (v > best) {
          best = v;
          bi_best = i;
          bj_best = j;
        }
      }
    }
  };
  auto by_bound = [](const PrevBlockPair& x, const PrevBlockPair& y) { return x.bound > y.bound; };
  // A good incumbent first (the few most promising block pairs), then only the pairs whose
  // bound still exceeds it, in decreasing bound order, until the bound falls below the best.
  const std::size_t head = std::min<std::size_t>(8, pairs.size());
  std::partial_sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(head), pairs.end(),
                    by_bound);
  for (std::size_t k = 0; k < head; ++k) evaluate(pairs[k]);
  const auto rest_end = std::remove_if(pairs.begin() + static_cast<std::ptrdiff_t>(head),
                                       pairs.end(), [&](const PrevBlockPair& p) {
                                         return p.bound <= best;
                                       });
  std::sort(pairs.begin() + static_cast<std::ptrdiff_t>(head), rest_end, by_bound);
  for (auto it = pairs.begin() + static_cast<std::ptrdiff_t>(head); it != rest_end; ++it) {
    if (it->bound <= best) break;
    evaluate(*it);
  }
  if (best <= 0.0) return result;
  result.value = dt_s * std::sqrt(best);
  result.t1_s = t0_s + static_cast<double>(first + bi_best) * dt_s;
  result.t2_s = t0_s + static_cast<double>(first + bj_best) * dt_s;
  return result;
}


// Rectangle A x T: the optimum window is the whole pulse, HIC = A^2.5 min(T, W) (criteria.md
// §1.4 [C]): 100 g x 10 ms -> 1000; 100 g x 20 ms -> HIC15 1500, HIC36 2000.
TEST(Hic, RectanglePulseGivesA25TimesShorterOfPulseAndWindow) {
  double t0 = 0;
  const auto a10 = test::rectangle(100.0, 0.010, kDt, 0.02, &t0);
  EXPECT_NEAR(compute_hic(a10, kDt, t0, 0.015).value, 1000.0, 1e-6);
  EXPECT_NEAR(compute_hic(a10, kDt, t0, 0.036).value, 1000.0, 1e-6);
  const HicResult h = compute_hic(a10, kDt, t0, 0.036);
  EXPECT_NEAR(h.t1_s, 0.0, 1e-9);
  EXPECT_NEAR(h.t2_s, 0.010, 1e-9);
  const auto a20 = test::rectangle(100.0, 0.020, kDt, 0.02, &t0);
  EXPECT_NEAR(compute_hic(a20, kDt, t0, 0.015).value, 1500.0, 1e-6);
  EXPECT_NEAR(compute_hic(a20, kDt, t0, 0.036).value, 2000.0, 1e-6);
  EXPECT_NEAR(compute_hic(a20, kDt, t0, kUnlimitedWindow).value, 2000.0, 1e-6);
}

// Half-sine A sin(pi t/T): optimum centred, dt* = 0.670230 T from tan u = 5u/3, HIC =
// 0.414646 A^2.5 T (criteria.md §1.4): 100 g, 10 ms -> 414.65, t1 = 1.649 ms, t2 = 8.351 ms.
// The optimum (6.70 ms) is shorter than either window: a full-window shortcut would give ~176.
TEST(Hic, HalfSineOptimumIsInteriorWindow) {
  double t0 = 0;
  const auto a = test::half_sine(100.0, 0.010, kDt, 0.05, &t0);
  for (double w : {0.015, 0.036, kUnlimitedWindow}) {
    const HicResult h = compute_hic(a, kDt, t0, w);
    EXPECT_NEAR(h.value, 414.646, 414.646 * 2e-4);
    EXPECT_NEAR(h.t1_s, 0.001649, 1e-4);
    EXPECT_NEAR(h.t2_s, 0.008351, 1e-4);
  }
}

// Half-sine 50 g, 40 ms: optimum 26.81 ms > 15 ms, so HIC15 = A^2.5 T (2/pi) sin^2.5 u / u^1.5,
// u = pi W/(2T) -> 229.08; HIC36 unconstrained 0.414646 A^2.5 T = 293.20 (criteria.md §1.4).
TEST(Hic, HalfSineWindowLimited) {
  double t0 = 0;
  const auto a = test::half_sine(50.0, 0.040, kDt, 0.05, &t0);
  EXPECT_NEAR(compute_hic(a, kDt, t0, 0.015).value, 229.08, 229.08 * 2e-4);
  EXPECT_NEAR(compute_hic(a, kDt, t0, 0.036).value, 293.20, 293.20 * 2e-4);
}

// Haversine: 0.302939 A^2.5 T (window 0.507592 T); symmetric triangle: (4/7)(5/7)^2.5 A^2.5 T
// (window 4T/7) (criteria.md §1.4 derivations).
TEST(Hic, HaversineAndTriangleClosedForms) {
  double t0 = 0;
  const HicResult hv = compute_hic(test::haversine(100.0, 0.010, kDt, 0.02, &t0), kDt, t0, 0.036);
  EXPECT_NEAR(hv.value, 302.939, 302.939 * 2e-4);
  EXPECT_NEAR(hv.t2_s - hv.t1_s, 0.507592 * 0.010, 1.01 * kDt);
  const HicResult ht = compute_hic(test::triangle(100.0, 0.010, kDt, 0.02, &t0), kDt, t0, 0.036);
  EXPECT_NEAR(ht.value, 246.401, 246.401 * 2e-4);
  EXPECT_NEAR(ht.t2_s - ht.t1_s, 4.0 * 0.010 / 7.0, 1.01 * kDt);
}

// AC 20-146 App. 1 worked example: t2 - t1 = 24 ms at a mean of 61 g -> 0.024 x 61^2.5 = 697.5
// (criteria.md §1.2 [V]+[C]; test 694 / analysis 706 reported).
TEST(Hic, Ac20146WorkedExample) {
  double t0 = 0;
  const auto a = test::rectangle(61.0, 0.024, kDt, 0.02, &t0);
  EXPECT_NEAR(compute_hic(a, kDt, t0, kUnlimitedWindow).value, 0.024 * std::pow(61.0, 2.5), 1e-6);
}

// Independent answer: every pair, integral summed directly from the samples, pow() per pair.
HicResult brute_force(const std::vector<double>& a, double dt, double t0, double w,
                      std::size_t lo, std::size_t hi) {
  HicResult best;
  best.t1_s = best.t2_s = t0 + static_cast<double>(lo) * dt;
  for (std::size_t i = lo; i <= hi; ++i) {
    double integral = 0.0;
    for (std::size_t j = i + 1; j <= hi; ++j) {
      integral += 0.5 * dt * (a[j - 1] + a[j]);
      const double span = static_cast<double>(j - i) * dt;
      if (span > w + 1e-12) break;
      if (integral <= 0.0) continue;
      const double hic = span * std::pow(integral / span, 2.5);
      if (hic > best.value) {
        best.value = hic;
        best.t1_s = t0 + static_cast<double>(i) * dt;
        best.t2_s = t0 + static_cast<double>(j) * dt;
      }
    }
  }
  return best;
}

// The pruned search must return exactly what trying every pair returns, on rough random records
// with negative excursions (several pulses, noise), for 15 ms, 36 ms and unlimited windows.
TEST(Hic, PrunedSearchAgreesWithBruteForce) {
  std::mt19937 rng(20261213);
  std::normal_distribution<double> noise(0.0, 8.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 8; ++trial) {
    const std::size_t n = 1200 + static_cast<std::size_t>(trial) * 37;
    std::vector<double> a(n, 0.0);
    for (int p = 0; p < 3; ++p) {
      const double c = u(rng) * static_cast<double>(n), width = 20 + 200 * u(rng);
      const double amp = 20 + 120 * u(rng);
      for (std::size_t k = 0; k < n; ++k) {
        const double x = (static_cast<double>(k) - c) / width;
        a[k] += amp * std::exp(-x * x);
      }
    }
    for (double& v : a) v += noise(rng);
    for (double w : {0.015, 0.036, kUnlimitedWindow}) {
      const HicResult fast = compute_hic(a, kDt, 0.1, w);
      const HicResult slow = brute_force(a, kDt, 0.1, w, 0, n - 1);
      EXPECT_NEAR(fast.value, slow.value, 1e-9 * slow.value) << "trial " << trial << " w " << w;
      EXPECT_NEAR(fast.t1_s, slow.t1_s, 1e-12);
      EXPECT_NEAR(fast.t2_s, slow.t2_s, 1e-12);
    }
    // A sub-range (head-contact interval).
    const HicResult fast = compute_hic(a, kDt, 0.1, 0.05, n / 5, 4 * n / 5);
    const HicResult slow = brute_force(a, kDt, 0.1, 0.05, n / 5, 4 * n / 5);
    EXPECT_NEAR(fast.value, slow.value, 1e-9 * slow.value);
  }
}

// Bit for bit the previous search: value, t1 and t2, on records with plateaus (equal v in a row,
// so the first j must win), negative stretches, a NaN, for every window and sub-ranges.
TEST(Hic, RowMaximaGiveThePreviousSearchsBitsAndTimes) {
  std::mt19937 rng(562);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = 600 + static_cast<std::size_t>(trial) * 97;
    std::vector<double> a(n, 0.0);
    for (int p = 0; p < 4; ++p) {
      const double c = u(rng) * static_cast<double>(n), width = 10 + 300 * u(rng), amp = -30 + 150 * u(rng);
      for (std::size_t k = 0; k < n; ++k) {
        const double x = (static_cast<double>(k) - c) / width;
        a[k] += amp * std::exp(-x * x);
      }
    }
    if (trial % 3 == 0)  // a plateau: constant acceleration, equal averages for many pairs
      for (std::size_t k = n / 3; k < n / 3 + 150 && k < n; ++k) a[k] = 60.0;
    if (trial % 4 == 1)
      for (double& v : a) v = std::round(v);  // coarse values: exact ties
    if (trial == 7) a[n / 2] = std::nan("");
    for (double w : {0.015, 0.036, 0.05, kUnlimitedWindow}) {
      for (auto [first, last] : {std::pair<std::size_t, std::size_t>{0, n - 1}, {n / 7, n / 2}, {n / 3, n - 2}}) {
        const HicResult now = compute_hic(a, kDt, 0.1, w, first, last);
        const HicResult before = previous_compute_hic(a, kDt, 0.1, w, first, last);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(now.value), std::bit_cast<std::uint64_t>(before.value)) << trial << " " << w;
        EXPECT_EQ(now.t1_s, before.t1_s) << trial << " " << w;
        EXPECT_EQ(now.t2_s, before.t2_s) << trial << " " << w;
      }
    }
  }
}

// Several equal maxima in different block pairs (a periodic record of small integers, so equal
// windows give equal doubles), long flat stretches and a lone spike: the chunk-pruned, packed
// search still reports the previous search's value bits and its t1/t2 (the same tie-breaking).
TEST(Hic, RepeatedEqualMaximaGiveThePreviousSearchsTimes) {
  for (std::size_t period : {7u, 64u, 100u, 333u}) {
    for (std::size_t n : {700u, 2001u, 4001u}) {
      std::vector<double> a(n, 0.0);
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t ph = k % period;
        a[k] = ph < period / 2 ? static_cast<double>(10 + ph % 5) : -2.0;
      }
      std::vector<double> flat(n, 40.0);
      flat[n / 2] = 400.0;
      for (const auto* rec : {&a, &flat}) {
        for (double w : {0.0005, 0.015, 0.036, 0.05, kUnlimitedWindow}) {
          const HicResult now = compute_hic(*rec, kDt, 0.0, w, 0, n - 1);
          const HicResult before = previous_compute_hic(*rec, kDt, 0.0, w, 0, n - 1);
          EXPECT_EQ(std::bit_cast<std::uint64_t>(now.value), std::bit_cast<std::uint64_t>(before.value))
              << period << " " << n << " " << w;
          EXPECT_EQ(now.t1_s, before.t1_s) << period << " " << n << " " << w;
          EXPECT_EQ(now.t2_s, before.t2_s) << period << " " << n << " " << w;
        }
      }
    }
  }
}

// Head-contact HIC looks only inside [t_a, t_b]; the 23/27/29.562 rule caps t2 - t1 at 0.05 s:
// a 100 g x 60 ms rectangle gives 100^2.5 x 0.05 = 5000 there, 100^2.5 x 0.06 = 6000 without.
TEST(Hic, ContactIntervalAndRotorcraftWindow) {
  double t0 = 0;
  std::vector<double> a = test::rectangle(100.0, 0.060, kDt, 0.05, &t0);
  EXPECT_NEAR(compute_hic_in_interval(a, kDt, t0, 0.05, -0.01, 0.07).value, 5000.0, 1e-6);
  EXPECT_NEAR(compute_hic_in_interval(a, kDt, t0, kUnlimitedWindow, -0.01, 0.07).value, 6000.0,
              1e-6);
  // Only the first 20 ms of the plateau are inside the contact interval.
  EXPECT_NEAR(compute_hic_in_interval(a, kDt, t0, kUnlimitedWindow, 0.0, 0.020).value,
              std::pow(100.0, 2.5) * 0.020, 1e-6);
  EXPECT_EQ(compute_hic_in_interval(a, kDt, t0, 0.05, 0.2, 0.3).value, 0.0);
}

TEST(Hic, NonPositiveRecordGivesZero) {
  const std::vector<double> a(500, -3.0);
  EXPECT_EQ(compute_hic(a, kDt, 0.0, 0.036).value, 0.0);
}

}  // namespace
}  // namespace seatsim
