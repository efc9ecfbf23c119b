#include "injury/head_injury_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "math/pack4.hpp"

namespace seatsim {

namespace {

using pack4::broadcast;
using pack4::load_pack;
using pack4::Pack4;

// Block size of the branch-and-bound search (samples): 64 keeps each exact block evaluation
// (<= 4096 pairs) cache-resident; long records use larger blocks so that at most 1024 blocks
// (~0.5 M block pairs for an unlimited window) are listed.
constexpr std::size_t kMinBlock = 64;
constexpr std::size_t kMaxBlocks = 1024;
// Row chunk of the exact evaluation (samples): 16 measured best on cami-sled (8: 3.06 M, 16:
// 2.62 M, 32: 2.74 M instructions for the four whole-record searches, against 2.93 M unchunked).
constexpr std::size_t kChunk = 16;

double pow5(double d) {
  const double d2 = d * d;
  return d2 * d2 * d;
}

struct BlockPair {
  double bound;  // upper bound of v = C^5 / k^3 over the pair (see below)
  std::size_t bi, bj;
};

}  // namespace

// Working in sample units: C = \int a dt / dt (g x samples), k = j - i (samples). Then
// HIC = dt C^2.5 / k^1.5 = dt sqrt(v) with v = C^5 / k^3, so the search compares v (no pow).
// Two bounds hold for every pair in blocks (I, J):
//  (1) Jensen / power means: C^2.5 / k^1.5 <= \int a+^2.5 (the Gadd SI of the interval), and the
//      trapezoid of the convex a+^2.5 over-estimates that integral, so v <= (S_jb - S_ia)^2;
//  (2) C_ij <= max_J C - min_I C and k >= ja - ib, so v <= D^5 / (ja - ib)^3 when J follows I.
// The most promising block pairs are evaluated first; then the remaining pairs whose bound
// exceeds the best exact value, in decreasing bound order, until the bound drops below it: no
// pair that could exceed the best is skipped. Rows inside a block pair are pruned alike.
HicResult compute_hic(std::span<const double> a_g, double dt_s, double t0_s, double max_window_s,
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

  const std::size_t block = std::max(kMinBlock, (n + kMaxBlocks - 1) / kMaxBlocks);
  const std::size_t nb = (n + block - 1) / block;
  // One uninitialised workspace, every element written before it is read: zero-filling the five
  // arrays cost more (1.1 M instructions over cami-sled's four searches) than their use.
  const std::size_t nq = (n + kChunk - 1) / kChunk;
  const auto work = std::make_unique_for_overwrite<double[]>(2 * n + (w + 1) + 2 * nb + nq);
  double* const c = work.get();
  double* const s = c + n;
  double* const inv_k3 = s + n;
  double* const cmin = inv_k3 + (w + 1);
  double* const cmax = cmin + nb;
  double* const chunk_max = cmax + nb;
  c[0] = s[0] = 0.0;
  // a+^2.5 of each sample once (the same product as before, so the same trapezoid sums).
  const auto p25 = [&](std::size_t k) {
    const double p = std::max(a[k], 0.0);
    return p * p * std::sqrt(p);
  };
  double q0 = p25(0);
  for (std::size_t k = 1; k < n; ++k) {
    c[k] = c[k - 1] + 0.5 * (a[k - 1] + a[k]);
    const double q1 = p25(k);
    s[k] = s[k - 1] + 0.5 * (q0 + q1);
    q0 = q1;
  }
  inv_k3[0] = 0.0;
  for (std::size_t k = 1; k <= w; ++k) {
    const double kd = static_cast<double>(k);
    inv_k3[k] = 1.0 / (kd * kd * kd);
  }

  for (std::size_t q = 0; q < nq; ++q)
    chunk_max[q] = *std::max_element(c + q * kChunk, c + std::min(n, q * kChunk + kChunk));
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t lo = b * block, hi = std::min(n, lo + block);
    const auto [mn, mx] = std::minmax_element(c + lo, c + hi);
    cmin[b] = *mn;
    cmax[b] = *mx;
  }

  std::vector<BlockPair> pairs;
  // At most every block pair, or for a window the pairs within w / block + 2 blocks of the
  // diagonal: no regrowth while listing.
  pairs.reserve(std::min(nb * (nb + 1) / 2, nb * (w / block + 2)));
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
        bound = std::min(bound, pow5(d) / (k * k * k));
      }
      // Relative safety margin so that rounding in the bound can never prune the maximiser.
      pairs.push_back({bound * (1.0 + 1e-9), bi, bj});
    }
  }
  double best = 0.0;
  std::size_t bi_best = 0, bj_best = 0;
  auto evaluate = [&](const BlockPair& p) {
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
      if (std::min(si_row * si_row, pow5(d_row) / (k_lo * k_lo * k_lo)) * (1.0 + 1e-9) <= best)
        continue;
      // The row's largest v, then (when it beats the best) its first j: what testing each j in
      // turn for a strict record (v > best) finds. A d <= 0 gives v <= 0 <= best, never a record,
      // and a NaN never wins a comparison, so neither needs a test of its own. Four running
      // maxima: no chain of dependent compares through the row.
      // The four maxima are the lanes of one pack: each lane does the scalar v_at's operations
      // (d * d, squared, times d, times 1/k^3; no FMA), so the same doubles, four at a time.
      const auto v_at = [&](std::size_t j) { return pow5(c[j] - ci) * inv_k3[j - i]; };
      const Pack4 ci4 = broadcast(ci);
      Pack4 m4 = broadcast(best);
      // The row in chunks of kChunk samples; a chunk whose largest C gives pow5(D) / k^3 <= best
      // at its shortest k holds no record. That bound is exact in floating point (each rounding
      // is monotone, inv_k3 non-increasing), and a skipped chunk has every v <= best < m, so
      // the first-j scan below finds the same j.
      double m0 = best;
      for (std::size_t cs = j_lo; cs <= j_hi;) {
        const std::size_t q = cs / kChunk;
        const std::size_t ce = std::min(j_hi, q * kChunk + kChunk - 1);
        const double dq = chunk_max[q] - ci;
        if (!(dq > 0.0) || pow5(dq) * inv_k3[cs - i] <= best) {
          cs = ce + 1;
          continue;
        }
        std::size_t j = cs;
        for (; j + 3 <= ce; j += 4) {
          const Pack4 d = load_pack<Pack4>(&c[j]) - ci4;
          const Pack4 d2 = d * d;
          const Pack4 v = d2 * d2 * d * load_pack<Pack4>(&inv_k3[j - i]);
          m4 = v > m4 ? v : m4;
        }
        for (; j <= ce; ++j) {
          const double v = v_at(j);
          m0 = v > m0 ? v : m0;
        }
        cs = ce + 1;
      }
      m0 = std::max(m0, m4[0]);
      const double m = std::max(std::max(m0, m4[1]), std::max(m4[2], m4[3]));
      if (m > best) {
        std::size_t j = j_lo;
        for (; v_at(j) != m; ++j) {
        }
        best = m;
        bi_best = i;
        bj_best = j;
      }
    }
  };
  auto by_bound = [](const BlockPair& x, const BlockPair& y) { return x.bound > y.bound; };
  // A good incumbent first (the few most promising block pairs), then only the pairs whose
  // bound still exceeds it, in decreasing bound order, until the bound falls below the best.
  const std::size_t head = std::min<std::size_t>(8, pairs.size());
  std::partial_sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(head), pairs.end(),
                    by_bound);
  for (std::size_t k = 0; k < head; ++k) evaluate(pairs[k]);
  const auto rest_end = std::remove_if(pairs.begin() + static_cast<std::ptrdiff_t>(head),
                                       pairs.end(), [&](const BlockPair& p) {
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

HicResult compute_hic(std::span<const double> a_g, double dt_s, double t0_s, double max_window_s) {
  if (a_g.empty()) return {};
  return compute_hic(a_g, dt_s, t0_s, max_window_s, 0, a_g.size() - 1);
}

HicResult compute_hic_in_interval(std::span<const double> a_g, double dt_s, double t0_s,
                                  double max_window_s, double ta_s, double tb_s) {
  HicResult empty;
  empty.t1_s = empty.t2_s = ta_s;
  if (a_g.empty() || !(tb_s > ta_s)) return empty;
  const double lo = std::ceil((ta_s - t0_s) / dt_s - 1e-9);
  const double hi = std::floor((tb_s - t0_s) / dt_s + 1e-9);
  const double last = static_cast<double>(a_g.size() - 1);
  if (hi < 0.0 || lo > last) return empty;
  return compute_hic(a_g, dt_s, t0_s, max_window_s, static_cast<std::size_t>(std::max(lo, 0.0)),
                     static_cast<std::size_t>(std::min(hi, last)));
}

}  // namespace seatsim
