// The Dormand-Prince tableau and its continuous extension satisfy the Runge-Kutta order
// conditions (Butcher's rooted-tree conditions, Hairer, Norsett & Wanner I, Table 2.2 of
// Sec. II.2): the propagated solution to order 5, the embedded one to order 4, the dense
// output b(theta) to order 4 for every theta.
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "integrate/dormand_prince.hpp"

namespace seatsim {
namespace dormand_prince_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace dormand_prince_test;
namespace dormand_prince_test {

using T = DormandPrinceTableau;
using Vec7 = std::array<double, 7>;

Vec7 times(const Vec7& x, const Vec7& y) {
  Vec7 r{};
  for (int i = 0; i < 7; ++i) r[i] = x[i] * y[i];
  return r;
}
Vec7 apply_a(const Vec7& x) {  // (A x)_i = sum_j a_ij x_j
  Vec7 r{};
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 6; ++j) r[i] += T::a[i][j] * x[j];
  return r;
}
double dot(const Vec7& b, const Vec7& x) {
  double s = 0.0;
  for (int i = 0; i < 7; ++i) s += b[i] * x[i];
  return s;
}

// Order conditions sum_i b_i Phi_i(tree) = theta^order / gamma(tree), up to order 5 (17 trees).
// For theta = 1 these are the classical conditions.
struct Condition {
  int order;
  double gamma;
  Vec7 phi;
};

std::vector<Condition> conditions() {
  Vec7 one, c;
  for (int i = 0; i < 7; ++i) {
    one[i] = 1.0;
    c[i] = T::c[i];
  }
  const Vec7 c2 = times(c, c), c3 = times(c2, c), c4 = times(c3, c);
  const Vec7 ac = apply_a(c), ac2 = apply_a(c2), ac3 = apply_a(c3);
  const Vec7 aac = apply_a(ac), aac2 = apply_a(ac2), aaac = apply_a(aac), acac = apply_a(times(c, ac));
  return {
      {1, 1, one},
      {2, 2, c},
      {3, 3, c2}, {3, 6, ac},
      {4, 4, c3}, {4, 8, times(c, ac)}, {4, 12, ac2}, {4, 24, aac},
      {5, 5, c4}, {5, 10, times(c2, ac)}, {5, 15, times(c, ac2)}, {5, 30, times(c, aac)},
      {5, 20, times(ac, ac)}, {5, 20, ac3}, {5, 40, acac}, {5, 60, aac2}, {5, 120, aaac},
  };
}

TEST(DormandPrinceTableau, RowSumsEqualNodes) {
  for (int i = 0; i < 7; ++i) {
    double s = 0.0;
    for (int j = 0; j < 6; ++j) s += T::a[i][j];
    EXPECT_NEAR(s, T::c[i], 1e-15) << "row " << i;
  }
}

TEST(DormandPrinceTableau, FifthOrderSolutionSatisfiesOrderConditions) {
  Vec7 b;
  for (int i = 0; i < 7; ++i) b[i] = T::b[i];
  for (const auto& k : conditions()) EXPECT_NEAR(dot(b, k.phi), 1.0 / k.gamma, 1e-14) << "gamma " << k.gamma;
}

TEST(DormandPrinceTableau, EmbeddedSolutionIsFourthNotFifthOrder) {
  Vec7 b;
  for (int i = 0; i < 7; ++i) b[i] = T::bhat[i];
  double worst5 = 0.0;
  for (const auto& k : conditions()) {
    if (k.order <= 4) {
      EXPECT_NEAR(dot(b, k.phi), 1.0 / k.gamma, 1e-14) << "gamma " << k.gamma;
    } else {
      worst5 = std::max(worst5, std::abs(dot(b, k.phi) - 1.0 / k.gamma));
    }
  }
  EXPECT_GT(worst5, 1e-6);  // else the error estimate b - bhat would vanish at order 5
}

// Weights of the continuous extension as used in DormandPrinceStepper::interpolate:
// y(theta) = y0 + h sum_i b_i(theta) k_i with
// b_i(theta) = theta (b_i + r (e1_i - b_i + theta (b_i - e7_i - (e1_i - b_i) + r d_i))), r = 1 - theta.
Vec7 dense_weights(double theta) {
  const double r = 1.0 - theta;
  Vec7 w;
  for (int i = 0; i < 7; ++i) {
    const double e1 = i == 0 ? 1.0 : 0.0, e7 = i == 6 ? 1.0 : 0.0;
    const double bspl = e1 - T::b[i];
    w[i] = theta * (T::b[i] + r * (bspl + theta * (T::b[i] - e7 - bspl + r * T::d[i])));
  }
  return w;
}

TEST(DormandPrinceTableau, DenseOutputSatisfiesFourthOrderConditionsAtEveryTheta) {
  for (double theta : {0.1, 0.25, 0.5, 0.75, 0.9, 1.0}) {
    const Vec7 w = dense_weights(theta);
    for (const auto& k : conditions()) {
      if (k.order > 4) continue;
      EXPECT_NEAR(dot(w, k.phi), std::pow(theta, k.order) / k.gamma, 1e-14)
          << "theta " << theta << " gamma " << k.gamma;
    }
  }
  // theta = 1 reproduces the propagated 5th-order solution.
  const Vec7 w1 = dense_weights(1.0);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(w1[i], T::b[i], 1e-15);
}

}  // namespace
}  // namespace seatsim
