// The variable-coefficient Adams weights: at constant step they are the classical
// Adams-Bashforth (55, -59, 37, -9)/24 and Adams-Moulton (9, 19, -5, 1)/24 coefficients and
// Milne's constant is -19/270 (Hairer, Norsett & Wanner I, Sec. III.1, Tables 1.1-1.2);
// on any spacing they integrate cubics exactly.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "integrate/adams_moulton.hpp"

namespace seatsim {
namespace adams_weights_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace adams_weights_test;
namespace adams_weights_test {

TEST(AdamsWeights, ConstantStepGivesClassicalCoefficients) {
  const double h = 0.01;
  const AdamsWeights p = compute_adams_weights({0.0, -h, -2 * h, -3 * h}, h);
  const AdamsWeights c = compute_adams_weights({h, 0.0, -h, -2 * h}, h);
  const std::array<double, 4> ab = {55.0 / 24, -59.0 / 24, 37.0 / 24, -9.0 / 24};
  const std::array<double, 4> am = {9.0 / 24, 19.0 / 24, -5.0 / 24, 1.0 / 24};
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(p.w[j] / h, ab[j], 1e-13);
    EXPECT_NEAR(c.w[j] / h, am[j], 1e-13);
  }
  EXPECT_NEAR(c.error_constant / (p.error_constant - c.error_constant), -19.0 / 270.0, 1e-13);
  // Error constants: int_0^1 s(s+1)(s+2)(s+3) ds = 251/30 and int_0^1 (s-1)s(s+1)(s+2) ds = -19/30.
  EXPECT_NEAR(p.error_constant / std::pow(h, 5), 251.0 / 30.0, 1e-10);
  EXPECT_NEAR(c.error_constant / std::pow(h, 5), -19.0 / 30.0, 1e-10);
}

TEST(AdamsWeights, WeightsIntegrateCubicsExactlyOnUnevenNodes) {
  const double h = 0.013;
  const std::array<double, 4> nodes = {0.0, -0.004, -0.0175, -0.02};
  const AdamsWeights w = compute_adams_weights(nodes, h);
  for (int k = 0; k <= 3; ++k) {
    double quadrature = 0.0;
    for (int j = 0; j < 4; ++j) quadrature += w.w[j] * std::pow(nodes[j], k);
    const double exact = std::pow(h, k + 1) / (k + 1);  // int_0^h s^k ds
    EXPECT_NEAR(quadrature, exact, 1e-15 + 1e-12 * std::abs(exact)) << "degree " << k;
  }
}

}  // namespace
}  // namespace seatsim
