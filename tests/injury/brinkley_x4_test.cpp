// compute_brinkley, whose six SDOF responses now run four to a pack, against the one-by-one
// procedure it replaces (six compute_sdof_response calls, written out here): every field bit for
// bit, on rough random inputs of several lengths (including 0, 1 and 2 samples), with the
// default model and one with different parameters per axis and direction.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "injury/dynamic_response_index.hpp"
#include "math/types.hpp"

namespace seatsim {
namespace brinkley_x4_test {

// The previous compute_brinkley: the six responses one call each, then the shared second half.
BrinkleyResult one_by_one(std::span<const double> ax, std::span<const double> ay, std::span<const double> az,
                          double dt_s, double t0_s, const BrinkleyModel& model) {
  const std::array<std::span<const double>, 3> in{ax, ay, az};
  const std::size_t n = std::min({ax.size(), ay.size(), az.size()});
  std::array<std::vector<double>, 3> dr_pos, dr_neg;
  for (int axis = 0; axis < 3; ++axis) {
    dr_pos[axis] = compute_sdof_response(in[axis].first(n), dt_s, model.positive[axis].sdof);
    dr_neg[axis] = compute_sdof_response(in[axis].first(n), dt_s, model.negative[axis].sdof);
  }
  return brinkley_from_responses(dr_pos, dr_neg, n, dt_s, t0_s, model);
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(BrinkleyX4, PackedResponsesGiveTheOneByOneBits) {
  std::mt19937 rng(1975);
  std::normal_distribution<double> g(0.0, 40.0);
  BrinkleyModel varied;
  for (int a = 0; a < 3; ++a) {  // distinct parameters per lane
    varied.positive[a].sdof.omega_rad_s *= 1.0 + 0.1 * a;
    varied.negative[a].sdof.omega_rad_s *= 0.9 - 0.05 * a;
    varied.negative[a].sdof.zeta *= 1.2;
  }
  for (const BrinkleyModel& model : {BrinkleyModel{}, varied}) {
    for (std::size_t n : {0u, 1u, 2u, 3u, 257u, 4001u}) {
      std::array<std::vector<double>, 3> a;
      for (auto& v : a) {
        v.resize(n + 3);  // longer than n on purpose for one axis below
        double level = g(rng);
        for (double& e : v) e = ((level += 0.05 * g(rng)) + g(rng)) * kStandardGravity;
      }
      const std::span<const double> ax(a[0].data(), n), az(a[2].data(), n);
      const BrinkleyResult now = compute_brinkley(ax, a[1], az, 5e-5, 0.01, model);
      const BrinkleyResult ref = one_by_one(ax, a[1], az, 5e-5, 0.01, model);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(bits(now.dr_max[k]), bits(ref.dr_max[k])) << n << " " << k;
        EXPECT_EQ(bits(now.dr_min[k]), bits(ref.dr_min[k])) << n << " " << k;
        EXPECT_EQ(bits(now.beta[k]), bits(ref.beta[k])) << n << " " << k;
        EXPECT_EQ(bits(now.beta_t_s[k]), bits(ref.beta_t_s[k])) << n << " " << k;
      }
    }
  }
}

}  // namespace brinkley_x4_test
}  // namespace seatsim
