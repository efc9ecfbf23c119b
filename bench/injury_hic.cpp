// Injury post-processing speed on a 10,000-sample (0.5 s at 20 kHz) channel. Target (brief,
// issue 6): HIC on such a channel in under 5 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "injury/compute_injury.hpp"
#include "injury/dynamic_response_index.hpp"
#include "injury/head_injury_criterion.hpp"
#include "injury/j211_filter.hpp"
#include "math/types.hpp"

namespace {

using namespace seatsim;

// Head resultant shaped like a sled test: a 30 g, 120 ms body pulse, a 120 g, 8 ms head strike
// and 3 g of noise (rectified, as a resultant is).
std::vector<double> head_record() {
  const std::size_t n = 10000;
  std::vector<double> a(n);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * kInjuryDt;
    double v = 0.0;
    if (t > 0.05 && t < 0.17) v += 30.0 * std::sin(kPi * (t - 0.05) / 0.12);
    if (t > 0.11 && t < 0.118) v += 120.0 * std::sin(kPi * (t - 0.11) / 0.008);
    a[k] = std::abs(v + noise(rng));
  }
  return a;
}

void BM_Hic(benchmark::State& state, double window) {
  const std::vector<double> a = head_record();
  for (auto _ : state) benchmark::DoNotOptimize(compute_hic(a, kInjuryDt, 0.0, window));
}
BENCHMARK_CAPTURE(BM_Hic, hic15, 0.015)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Hic, hic36, 0.036)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Hic, unlimited, kUnlimitedWindow)->Unit(benchmark::kMillisecond);

void BM_J211Cfc1000(benchmark::State& state) {
  const std::vector<double> a = head_record();
  for (auto _ : state) benchmark::DoNotOptimize(filter_j211(a, kInjuryDt, 1000.0));
}
BENCHMARK(BM_J211Cfc1000)->Unit(benchmark::kMillisecond);

void BM_Dri(benchmark::State& state) {
  const std::vector<double> a = head_record();
  for (auto _ : state) benchmark::DoNotOptimize(compute_dri(a, kInjuryDt, 0.0));
}
BENCHMARK(BM_Dri)->Unit(benchmark::kMillisecond);

// Every criterion from a full channel set (head, chest, pelvis, neck, lumbar, femurs, straps).
void BM_ComputeInjury(benchmark::State& state) {
  const std::vector<double> a = head_record();
  ChannelSet s;
  for (const ChannelInfo& c : channel_table()) {
    s[c.id] = a;
    for (double& v : s[c.id]) v *= c.quantity == ChannelQuantity::kAcceleration ? kStandardGravity : 50.0;
  }
  for (auto _ : state) benchmark::DoNotOptimize(compute_injury(s, {}));
}
BENCHMARK(BM_ComputeInjury)->Unit(benchmark::kMillisecond);

}  // namespace
