// Each method shows its theoretical order at fixed step on problems with closed-form solutions,
// and with error control the achieved error falls with the tolerance.
// Expected orders: Hairer, Norsett & Wanner, Solving ODEs I: RK4 order 4 (Sec. II.1), DOPRI5
// order 5 (Sec. II.5), Adams-Bashforth-Moulton 4 PECE order 4 (Sec. III.1).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "integrate/integrate.hpp"
#include "math/types.hpp"
#include "test_systems.hpp"

namespace seatsim::test {
namespace convergence_order_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace convergence_order_test;
namespace convergence_order_test {

IntegratorSettings fixed_settings(IntegrationMethod method, double h) {
  IntegratorSettings s;
  s.method = method;
  s.fixed_step = true;
  s.h_initial = h;
  s.h_max = h;
  s.h_min = 1e-14;
  return s;
}

// Largest error over the step ends of a fixed-step run (max norm against the closed form).
template <class System>
double fixed_step_error(System system, IntegrationMethod method, double h, double t_end) {
  ErrorObserver<System> obs;
  obs.system = &system;
  obs.samples = 0;
  const IntegrationResult r = integrate(system, fixed_settings(method, h), 0.0, system.exact(0.0), t_end, obs);
  EXPECT_EQ(r.status, IntegrationStatus::completed);
  EXPECT_EQ(r.steps, std::lround(t_end / h));
  EXPECT_EQ(r.t_reached, t_end);
  return obs.max_end_error;
}

// Observed orders log2(e(h) / e(h/2)) for h, h/2, h/4.
template <class System>
std::vector<double> observed_orders(const System& system, IntegrationMethod method, double h, double t_end) {
  const double e1 = fixed_step_error(system, method, h, t_end);
  const double e2 = fixed_step_error(system, method, h / 2, t_end);
  const double e3 = fixed_step_error(system, method, h / 4, t_end);
  return {std::log2(e1 / e2), std::log2(e2 / e3)};
}

void expect_order(const std::vector<double>& orders, double expected) {
  for (double p : orders) EXPECT_NEAR(p, expected, 0.3) << "observed order " << p;
}

// Step sizes are chosen in the asymptotic range (errors between ~1e-4 and ~1e-12).
TEST(ConvergenceOrder, RungeKutta4IsFourthOrderOnHarmonicOscillator) {
  expect_order(observed_orders(HarmonicOscillator{}, IntegrationMethod::runge_kutta4, 0.1, 10.0), 4.0);
}

TEST(ConvergenceOrder, AdamsMoultonIsFourthOrderOnHarmonicOscillator) {
  expect_order(observed_orders(HarmonicOscillator{}, IntegrationMethod::adams_moulton, 0.05, 10.0), 4.0);
}

TEST(ConvergenceOrder, DormandPrinceIsFifthOrderOnHarmonicOscillator) {
  expect_order(observed_orders(HarmonicOscillator{}, IntegrationMethod::dormand_prince, 0.2, 10.0), 5.0);
}

TEST(ConvergenceOrder, AllMethodsKeepTheirOrderOnExponentialDecay) {
  expect_order(observed_orders(ExponentialDecay{}, IntegrationMethod::runge_kutta4, 0.1, 4.0), 4.0);
  expect_order(observed_orders(ExponentialDecay{}, IntegrationMethod::adams_moulton, 0.05, 4.0), 4.0);
  expect_order(observed_orders(ExponentialDecay{}, IntegrationMethod::dormand_prince, 0.2, 4.0), 5.0);
}

// Nonlinear: the Kepler orbit with e = 0.5 over one period.
TEST(ConvergenceOrder, AllMethodsKeepTheirOrderOnKeplerOrbit) {
  const double period = 2.0 * kPi;
  expect_order(observed_orders(KeplerOrbit{0.5}, IntegrationMethod::runge_kutta4, period / 200, period), 4.0);
  expect_order(observed_orders(KeplerOrbit{0.5}, IntegrationMethod::adams_moulton, period / 800, period), 4.0);
  expect_order(observed_orders(KeplerOrbit{0.5}, IntegrationMethod::dormand_prince, period / 200, period), 5.0);
}

// Nonlinear: y' = y^2 before its blow-up. (DOPRI5 is left out here: on this problem its
// principal error term nearly cancels, so the observed ratio wanders between 3 and 11 with h;
// its order is shown on the three problems above and by the tableau's order conditions.)
TEST(ConvergenceOrder, FourthOrderMethodsKeepTheirOrderOnRiccati) {
  expect_order(observed_orders(Riccati{}, IntegrationMethod::runge_kutta4, 0.025, 0.8), 4.0);
  expect_order(observed_orders(Riccati{}, IntegrationMethod::adams_moulton, 0.00625, 0.3), 4.0);
}

// With error control, each 100-fold tighter tolerance gives at least a 10-fold smaller error
// (global error ~ tol^(p/(p+1)) for a method of order p with error per step: Hairer I,
// Sec. II.4), measured as the largest error over all step ends against the closed form.
template <class System>
void expect_error_falls_with_tolerance(const System& system, IntegrationMethod method, double t_end) {
  double previous = 0.0;
  for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    IntegratorSettings s;
    s.method = method;
    s.rtol = tol;
    s.atol = tol;
    s.h_initial = 1e-3;
    s.h_max = 1.0;
    s.h_min = 1e-12;
    System copy = system;
    ErrorObserver<System> obs;
    obs.system = &system;
    obs.samples = 0;
    const IntegrationResult r = integrate(copy, s, 0.0, system.exact(0.0), t_end, obs);
    ASSERT_EQ(r.status, IntegrationStatus::completed);
    if (previous > 0.0) {
      EXPECT_LT(obs.max_end_error, previous / 10.0) << to_string(method) << " tol " << tol;
    }
    previous = obs.max_end_error;
  }
  EXPECT_LT(previous, 1e-5) << to_string(method) << " at tol 1e-10";
}

TEST(ErrorControl, AchievedErrorFallsWithToleranceOnKeplerOrbit) {
  for (auto m : {IntegrationMethod::adams_moulton, IntegrationMethod::dormand_prince,
                 IntegrationMethod::runge_kutta4}) {
    expect_error_falls_with_tolerance(KeplerOrbit{0.5}, m, 4.0 * kPi);
  }
}

TEST(ErrorControl, AchievedErrorFallsWithToleranceOnDampedOscillator) {
  for (auto m : {IntegrationMethod::adams_moulton, IntegrationMethod::dormand_prince,
                 IntegrationMethod::runge_kutta4}) {
    expect_error_falls_with_tolerance(DampedOscillator{2.0 * kPi * 10.0, 0.2}, m, 0.5);
  }
}

}  // namespace
}  // namespace seatsim::test
