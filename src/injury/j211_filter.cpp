#include "injury/j211_filter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "math/pack4.hpp"
#include "math/types.hpp"


namespace seatsim {

J211Coefficients compute_j211_coefficients(double cfc, double dt_s) {
  // criteria.md §6.2: omega_d = 2 pi CFC 2.0775, omega_a = tan(omega_d T / 2).
  const double wd = 2.0 * kPi * cfc * kJ211DesignConstant;
  const double wa = std::tan(wd * dt_s / 2.0);
  const double den = 1.0 + std::sqrt(2.0) * wa + wa * wa;
  J211Coefficients c;
  c.a0 = wa * wa / den;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (wa * wa - 1.0) / den;
  c.b2 = (-1.0 + std::sqrt(2.0) * wa - wa * wa) / den;
  return c;
}

namespace {

using pack4::Pack4;

// The passes are written once for a double and for a pack of four channels: each lane of a
// Pack4 does exactly the double's operations, so a channel filtered in a pack gets the same bits.
template <typename T>
T splat(double v) {
  if constexpr (std::is_same_v<T, double>)
    return v;
  else
    return pack4::broadcast(v);
}

// One pass of the 2-pole recursion in place, outputs 0 and 1 initialised with the mean of the
// first (up to) 10 inputs (ISO 6487 Annex A start-up).
template <typename T>
void run_two_pole(const J211Coefficients& c, T* x, std::size_t n) {
  if (n < 3) return;
  const std::size_t m = std::min<std::size_t>(10, n);
  T mean = splat<T>(0.0);
  for (std::size_t i = 0; i < m; ++i) mean += x[i];
  mean /= splat<T>(static_cast<double>(m));
  const T a0 = splat<T>(c.a0), a1 = splat<T>(c.a1), a2 = splat<T>(c.a2), b1 = splat<T>(c.b1),
          b2 = splat<T>(c.b2);
  T x2 = x[0], x1 = x[1];  // X[t-2], X[t-1]
  T y2 = mean, y1 = mean;  // Y[t-2], Y[t-1]
  x[0] = mean;
  x[1] = mean;
  for (std::size_t t = 2; t < n; ++t) {
    const T x0 = x[t];
    const T y0 = a0 * x0 + a1 * x1 + a2 * x2 + b1 * y1 + b2 * y2;
    x2 = x1;
    x1 = x0;
    y2 = y1;
    y1 = y0;
    x[t] = y0;
  }
}

// The second (backward) pass: run_two_pole over w read from its end, as if w were reversed,
// with the same operations in the same order (so the same numbers as reversing, filtering and
// reversing back), and only the outputs that land on w[ext, ext + n) kept, by put(k, value)
// for output k = index - ext. The pass stops once it has passed w[ext]: the outputs beyond are
// discarded anyway.
template <typename T, typename Put>
void run_two_pole_backward(const J211Coefficients& c, const T* w, std::size_t size, std::size_t ext, std::size_t n,
                           Put put) {
  const auto at = [&](std::size_t t) { return w[size - 1 - t]; };  // the reversed sequence
  if (size < 3) {  // run_two_pole leaves so short a sequence as it is
    for (std::size_t k = 0; k < n; ++k) put(k, w[ext + k]);
    return;
  }
  const std::size_t m = std::min<std::size_t>(10, size);
  T mean = splat<T>(0.0);
  for (std::size_t i = 0; i < m; ++i) mean += at(i);
  mean /= splat<T>(static_cast<double>(m));
  // Reversed index t is w's index size - 1 - t; kept when that is in [ext, ext + n).
  const auto keep = [&](std::size_t t, T v) {
    const std::size_t j = size - 1 - t;
    if (j >= ext && j < ext + n) put(j - ext, v);
  };
  const T a0 = splat<T>(c.a0), a1 = splat<T>(c.a1), a2 = splat<T>(c.a2), b1 = splat<T>(c.b1),
          b2 = splat<T>(c.b2);
  T x2 = at(0), x1 = at(1);
  T y2 = mean, y1 = mean;
  keep(0, mean);
  keep(1, mean);
  const std::size_t t_end = size - ext;  // reversed index of w[ext], plus one
  // Below t = ext the outputs land on the extension past x's end (w index >= ext + n), from
  // there on on x itself (t < t_end keeps the index >= ext): two loops, no test per sample.
  const auto step = [&](std::size_t t) {
    const T x0 = at(t);
    const T y0 = a0 * x0 + a1 * x1 + a2 * x2 + b1 * y1 + b2 * y2;
    x2 = x1;
    x1 = x0;
    y2 = y1;
    y1 = y0;
    return y0;
  };
  const std::size_t t_kept = std::min(std::max<std::size_t>(ext, 2), t_end);
  for (std::size_t t = 2; t < t_kept; ++t) step(t);
  for (std::size_t t = t_kept; t < t_end; ++t) put(size - 1 - t - ext, step(t));
}

// Extension length (see the header): at least ISO 6487's 10 ms (and 100 samples), and long
// enough for the start-up transient of each pass to decay by 1e-7: the complex pole pair has
// radius sqrt(-b2).
std::size_t extension(const J211Coefficients& c, double dt_s, std::size_t n) {
  const auto ten_ms = static_cast<std::size_t>(std::lround(0.01 / dt_s));
  const double radius = std::sqrt(std::max(-c.b2, 1e-300));
  const auto decay = static_cast<std::size_t>(std::ceil(std::log(1e-7) / std::log(radius)));
  return std::min(n - 1, std::max({std::size_t{100}, ten_ms, decay}));
}

// Point-reflected extension keeps value and slope continuous at both ends:
// w[ext - 1 - k] = 2 x[0] - x[k + 1], w[ext + n + k] = 2 x[n - 1] - x[n - 2 - k]; then both
// passes, the result by put(k, value), k in [0, n).
template <typename T, typename At, typename Put>
void filter_extended(const J211Coefficients& c, std::size_t n, std::size_t ext, At x, Put put) {
  // Uninitialised, and written through a pointer: every element is written once, first.
  const std::size_t size = n + 2 * ext;
  const auto work = std::make_unique_for_overwrite<T[]>(size);
  T* const w = work.get();
  const T two = splat<T>(2.0);
  const T x0 = x(0), xn = x(n - 1);
  for (std::size_t k = 0; k < ext; ++k) w[ext - 1 - k] = two * x0 - x(k + 1);
  for (std::size_t k = 0; k < n; ++k) w[ext + k] = x(k);
  for (std::size_t k = 0; k < ext; ++k) w[ext + n + k] = two * xn - x(n - 2 - k);
  run_two_pole(c, w, size);
  run_two_pole_backward(c, w, size, ext, n, put);
}

}  // namespace

std::vector<double> filter_j211(std::span<const double> x, double dt_s, double cfc) {
  const std::size_t n = x.size();
  if (n < 2) return {x.begin(), x.end()};
  const J211Coefficients c = compute_j211_coefficients(cfc, dt_s);
  std::vector<double> y(n);
  double* const out = y.data();
  filter_extended<double>(c, n, extension(c, dt_s, n), [&](std::size_t k) { return x[k]; },
                          [out](std::size_t k, double v) { out[k] = v; });
  return y;
}

std::array<std::vector<double>, 4> filter_j211_x4(const std::array<std::span<const double>, 4>& x,
                                                  double dt_s, double cfc) {
  const std::size_t n = x[0].size();
  std::array<std::vector<double>, 4> out;
  for (std::size_t l = 0; l < 4; ++l)
    if (x[l].size() != n) throw std::invalid_argument("filter_j211_x4: channels differ in length");
  if (n < 2) {
    for (std::size_t l = 0; l < 4; ++l) out[l].assign(x[l].begin(), x[l].end());
    return out;
  }
  const J211Coefficients c = compute_j211_coefficients(cfc, dt_s);
  // The backward pass writes each lane straight into its channel (no pack scratch to transpose).
  std::array<double*, 4> lane{};
  for (std::size_t l = 0; l < 4; ++l) {
    out[l].resize(n);
    lane[l] = out[l].data();
  }
  filter_extended<Pack4>(c, n, extension(c, dt_s, n),
                         [&](std::size_t k) { return Pack4{x[0][k], x[1][k], x[2][k], x[3][k]}; },
                         [lane](std::size_t k, const Pack4& v) {
                           for (std::size_t l = 0; l < 4; ++l) lane[l][k] = v[l];
                         });
  return out;
}

double j211_gain(double cfc, double dt_s, double f_hz) {
  const J211Coefficients c = compute_j211_coefficients(cfc, dt_s);
  const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * f_hz * dt_s);  // z^-1
  const std::complex<double> z2 = z1 * z1;
  const std::complex<double> h = (c.a0 + c.a1 * z1 + c.a2 * z2) / (1.0 - c.b1 * z1 - c.b2 * z2);
  return std::norm(h);  // forward + backward: |H|^2
}

}  // namespace seatsim
