// Dormand-Prince's step-size controller (DormandPrinceStepper::propose): after an accepted step
// Hairer's PI controller of dopri5.f, unchanged; after a rejection the asymptotic exponent 1/5
// with safety 0.8, so a retry of a step whose error grows as h^5 lands at err = 0.8^5, one
// rejection and no second. Independent answers: dopri5.f's formulas written out here.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "integrate/dormand_prince.hpp"
#include "test_systems.hpp"

namespace seatsim::test {
namespace step_control_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace step_control_test;
namespace step_control_test {

using Stepper = DormandPrinceStepper<HarmonicOscillator>;

IntegratorSettings adaptive() {
  IntegratorSettings s;
  s.method = IntegrationMethod::dormand_prince;
  return s;
}

// dopri5.f after an accepted step: fac11 = err^expo1, fac = fac11 / facold^beta / safe, clamped
// to [1 / fac2, 1 / fac1], hnew = h / fac, facold = max(err, 1e-4).
struct Dopri5Accepted {
  double facold = 1.0e-4;
  double next(double h, double err) {
    const double beta = 0.04, expo1 = 0.2 - beta * 0.75, safe = 0.9;
    double fac = std::pow(err, expo1) / std::pow(facold, beta) / safe;
    fac = std::max(1.0 / 10.0, std::min(1.0 / 0.2, fac));
    facold = std::max(err, 1.0e-4);
    return h / fac;
  }
};

TEST(StepControl, AcceptedStepsFollowDopri5PiControllerBitForBit) {
  Stepper stepper(adaptive(), 2);
  Dopri5Accepted reference;
  double h = 1.0e-4;
  // A rejection in between must not disturb the accepted-step memory (facold).
  for (double err : {0.3, 0.9, 1.0e-7, 0.02, 0.55, 0.999, 0.0}) {
    const double expected = reference.next(h, err);
    EXPECT_EQ(stepper.propose(h, err, true), expected) << "err " << err;
    EXPECT_GT(stepper.propose(h, 2.0, false), 0.0);
    h = expected;
  }
}

TEST(StepControl, RejectionUsesExponentOneFifthAndSafetyPointEight) {
  Stepper stepper(adaptive(), 2);
  const double h = 2.0e-4;
  for (double err : {1.0001, 1.5, 3.0, 70.0, 1000.0}) {
    const double expected = h * 0.8 * std::pow(err, -0.2);
    EXPECT_NEAR(stepper.propose(h, err, false), expected, 1e-15 * h) << "err " << err;
  }
  // At most a fivefold cut: from err = (5 x 0.8)^5 = 1024 on, h / 5.
  EXPECT_EQ(stepper.propose(h, 1.0e4, false), h / 5.0);
  EXPECT_EQ(stepper.propose(h, 1.0e9, false), h / 5.0);
}

// With the local error err(h) = (h / h1)^5 of a smooth problem, the retry after a rejection lands
// at err = 0.8^5 = 0.33 whatever the rejected error (below the fivefold cut): it passes, where
// dopri5.f's retry, err = 0.9^5 err^0.15, fails again above err ~ 34 (0.9^5 err^0.15 > 1).
TEST(StepControl, RetryOfAnH5ErrorPassesWithMargin) {
  Stepper stepper(adaptive(), 2);
  const double h1 = 1.0e-4;  // the step at which err = 1
  for (double ratio : {1.01, 1.3, 2.0, 3.0}) {
    const double h = ratio * h1;
    const double err = std::pow(h / h1, 5.0);
    const double retry = stepper.propose(h, err, false);
    EXPECT_NEAR(std::pow(retry / h1, 5.0), std::pow(0.8, 5.0), 1e-12) << "h / h1 " << ratio;
  }
}

TEST(StepControl, FixedStepKeepsTheStep) {
  IntegratorSettings s = adaptive();
  s.fixed_step = true;
  Stepper stepper(s, 2);
  EXPECT_EQ(stepper.propose(1.0e-3, 50.0, false), 1.0e-3);
  EXPECT_EQ(stepper.propose(1.0e-3, 0.01, true), 1.0e-3);
}

}  // namespace step_control_test
}  // namespace seatsim::test
