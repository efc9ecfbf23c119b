// Nij against the criteria.md §9 oracles.
#include "injury/neck_injury.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace seatsim {
namespace neck_injury_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace neck_injury_test;
namespace neck_injury_test {

// Fz = +3403 N, M_OCy = +155 N m -> NTF = 3403/6806 + 155/310 = 1.000; Fz = -3080 N,
// M_OCy = -67.5 N m -> NCE = 3080/6160 + 67.5/135 = 1.000; other cases 0 (criteria.md §9 [C]).
TEST(Nij, HybridIIIInterceptOracles) {
  const std::vector<double> fx(5, 0.0);
  NijResult r = compute_nij(fx, std::vector<double>(5, 3403.0), std::vector<double>(5, 155.0),
                            1e-4, 0.0);
  EXPECT_NEAR(r.ntf, 1.0, 1e-12);
  EXPECT_EQ(r.nte, 0.0);
  EXPECT_EQ(r.nce, 0.0);
  EXPECT_EQ(r.ncf, 0.0);
  EXPECT_EQ(r.load_case, "NTF");
  r = compute_nij(fx, std::vector<double>(5, -3080.0), std::vector<double>(5, -67.5), 1e-4, 0.0);
  EXPECT_NEAR(r.nce, 1.0, 1e-12);
  EXPECT_EQ(r.ntf, 0.0);
  EXPECT_EQ(r.load_case, "NCE");
}

// M_OCy = My - D Fx with D = 0.01778 m: My = 155 + D Fx at Fx = 2000 N is the same NTF point.
TEST(Nij, OccipitalCondyleMomentUsesOffset) {
  const double fx = 2000.0, my = 155.0 + 0.01778 * fx;
  const NijResult r = compute_nij(std::vector<double>(3, fx), std::vector<double>(3, 3403.0),
                                  std::vector<double>(3, my), 1e-4, 0.0);
  EXPECT_NEAR(r.nij, 1.0, 1e-12);
}

// The case follows the instantaneous signs: a record that passes through all four quadrants
// records each case's own maximum and the time of the overall maximum.
TEST(Nij, EachCaseTakesItsOwnMaximum) {
  const std::vector<double> fx(4, 0.0);
  const std::vector<double> fz{6806.0 * 0.2, 6806.0 * 0.1, -6160.0 * 0.3, -6160.0 * 0.1};
  const std::vector<double> my{-135.0 * 0.1, 310.0 * 0.5, -135.0 * 0.1, 310.0 * 0.2};
  const NijResult r = compute_nij(fx, fz, my, 0.001, 1.0);
  EXPECT_NEAR(r.nte, 0.3, 1e-12);
  EXPECT_NEAR(r.ntf, 0.6, 1e-12);
  EXPECT_NEAR(r.nce, 0.4, 1e-12);
  EXPECT_NEAR(r.ncf, 0.3, 1e-12);
  EXPECT_EQ(r.load_case, "NTF");
  EXPECT_NEAR(r.t_s, 1.001, 1e-12);
}

}  // namespace
}  // namespace seatsim
