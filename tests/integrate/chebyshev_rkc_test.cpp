// Runge-Kutta-Chebyshev (chebyshev_rkc.hpp) against independent answers:
//  - its stability: one step of y' = lambda y with h lambda anywhere in [-beta(s), 0], beta(s) =
//    0.653 (s^2 - 1) the interval the stage rule is built on, never grows |y| (the damped
//    Chebyshev polynomial is bounded by 1 there: Sommeijer, Shampine & Verwer 1997, Sec. 2);
//  - its order: fixed steps on y' = -y + sin-type smooth problems give errors falling 4x per halving
//    (second order, ibid.);
//  - its spectral-radius estimate: a linear diagonal system's largest |eigenvalue|, known exactly;
//  - what it is for: the Prothero-Robinson problem y' = -L (y - cos t) - sin t (exact y = cos t)
//    with L = 1e4 is solved to its tolerance with far fewer derivative calls than the stability
//    limit of Dormand-Prince allows (|h L| <= 3.3).
#include <gtest/gtest.h>

#include <cmath>

#include "integrate/integrate.hpp"
#include "test_systems.hpp"

namespace seatsim::test {
namespace chebyshev_rkc_test {

struct LinearScalar {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  double lambda = -1.0;
  void derivative(double, const State& y, State& dydt) { dydt[0] = lambda * y[0]; }
  void project(State&) {}
  void accept(double, const State&) {}
};

struct ProtheroRobinson {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  double stiffness = 1.0e4;
  void derivative(double t, const State& y, State& dydt) {
    dydt[0] = -stiffness * (y[0] - std::cos(t)) - std::sin(t);
  }
  State exact(double t) const { return State(std::cos(t)); }
  void project(State&) {}
  void accept(double, const State&) {}
};

// Three decoupled decays with rates 1, 30 and 5000 1/s.
struct DiagonalDecay {
  static constexpr int kSize = 3;
  using State = Eigen::Vector3d;
  void derivative(double, const State& y, State& dydt) { dydt = Eigen::Vector3d(-1.0, -30.0, -5000.0).cwiseProduct(y); }
  void project(State&) {}
  void accept(double, const State&) {}
};

struct Count {
  int steps = 0;
  template <class View>
  bool on_step(const View&) {
    ++steps;
    return true;
  }
};

IntegratorSettings fixed(double h) {
  IntegratorSettings s;
  s.method = IntegrationMethod::chebyshev_rkc;
  s.fixed_step = true;
  s.h_initial = h;
  s.h_min = std::min(1e-9, 0.25 * h);
  s.h_max = std::max(1.0, h);
  return s;
}

TEST(ChebyshevRkc, StagesCoverTheStabilityInterval) {
  // rkc_stages picks s with 0.653 (s^2 - 1) >= h rho (rkc.f's rule) and never fewer than 2.
  for (double hr : {0.1, 1.0, 10.0, 100.0, 1000.0}) {
    const int s = rkc_stages(hr, 1.0, 64);
    EXPECT_GE(0.653 * (s * s - 1.0), hr) << hr;
    EXPECT_GE(s, 2);
    if (s > 2) {  // s - 1 stages would not cover h rho (0.653 * 1.54 = 1.0056)
      EXPECT_LT(0.653 * ((s - 1) * (s - 1) - 1.0), 1.0057 * hr) << "not the smallest s";
    }
  }
  EXPECT_EQ(rkc_stages(1e9, 1.0, 64), 64);
  EXPECT_LE(rkc_stages(rkc_max_step(5000.0, 64), 5000.0, 64), 64);
}

TEST(ChebyshevRkc, OneStepNeverGrowsADecayInsideItsStabilityInterval) {
  // h lambda over [-0.95 beta(s), 0) for the stage count the method picks: |y1 / y0| <= 1.
  for (double h_lambda : {-0.5, -2.0, -10.0, -50.0, -200.0, -800.0, -2000.0}) {
    for (double f = 0.05; f <= 1.0; f += 0.05) {
      LinearScalar sys{h_lambda * f};
      Count obs;
      LinearScalar::State y0(1.0), y1;
      const IntegrationResult r = integrate(sys, fixed(1.0), 0.0, y0, 1.0, obs, y1);
      ASSERT_EQ(r.status, IntegrationStatus::completed);
      ASSERT_EQ(r.steps, 1);
      EXPECT_LE(std::abs(y1[0]), 1.0) << "h lambda = " << h_lambda * f;
      EXPECT_GE(y1[0], -1.0);
    }
  }
}

TEST(ChebyshevRkc, SecondOrderOnASmoothProblem) {
  // The damped oscillator of test_systems.hpp, fixed steps h and h/2: error ratio ~ 2^2.
  DampedOscillator sys{};
  const double t_end = 2.0;
  double err_prev = 0.0;
  for (double h : {0.02, 0.01, 0.005}) {
    Count obs;
    DampedOscillator::State y1;
    integrate(sys, fixed(h), 0.0, sys.exact(0.0), t_end, obs, y1);
    const double err = (y1 - sys.exact(t_end)).norm();
    if (err_prev > 0.0) {
      const double order = std::log2(err_prev / err);
      EXPECT_NEAR(order, 2.0, 0.3) << "h = " << h;
    }
    err_prev = err;
  }
}

TEST(ChebyshevRkc, SpectralRadiusOfADiagonalSystem) {
  // The estimate is 1.2 x the power-method value (rkc.f's safety factor) of max |lambda| = 5000.
  DiagonalDecay sys;
  IntegratorSettings s = fixed(1e-3);
  ChebyshevRkcStepper<DiagonalDecay> stepper(s, 3);
  CountedDerivative<DiagonalDecay> rhs{sys};
  const Eigen::Vector3d y(1.0, 1.0, 1.0);
  Eigen::Vector3d f;
  rhs(0.0, y, f);
  stepper.attempt(rhs, 0.0, y, f, 1e-3);
  EXPECT_NEAR(stepper.spectral_radius(), 1.2 * 5000.0, 0.02 * 6000.0);
  // h rho = 6 needs s = 1 + sqrt(1 + 1.54 * 6) = 4 stages.
  EXPECT_EQ(stepper.last_stages(), 4);
}

TEST(ChebyshevRkc, StiffProblemWithinToleranceAndBeyondTheExplicitStabilityLimit) {
  ProtheroRobinson sys;
  IntegratorSettings s;
  s.method = IntegrationMethod::chebyshev_rkc;
  s.rtol = s.atol = 1e-6;
  s.h_initial = 1e-5;
  s.h_max = 0.1;
  ErrorObserver<ProtheroRobinson> obs{&sys, 4, 0.0, 0.0, ProtheroRobinson::State::Zero()};
  ProtheroRobinson::State y0(1.0), y1;
  const double t_end = 2.0;
  const IntegrationResult r = integrate(sys, s, 0.0, y0, t_end, obs, y1);
  ASSERT_EQ(r.status, IntegrationStatus::completed);
  EXPECT_NEAR(y1[0], std::cos(t_end), 1e-4);
  // Dormand-Prince's real-axis stability limit |h L| ~ 3.3 would need >= 2 * 1e4 / 3.3 ~ 6000
  // steps (7 calls each less FSAL: ~36 000 calls); RKC needs a small fraction of that.
  EXPECT_LT(r.rhs_evaluations, 6000);
  Count dp_obs;
  IntegratorSettings d = s;
  d.method = IntegrationMethod::dormand_prince;
  ProtheroRobinson::State y2;
  const IntegrationResult rd = integrate(sys, d, 0.0, y0, t_end, dp_obs, y2);
  ASSERT_EQ(rd.status, IntegrationStatus::completed);
  EXPECT_LT(3 * r.rhs_evaluations, rd.rhs_evaluations);
}

}  // namespace chebyshev_rkc_test
}  // namespace seatsim::test
