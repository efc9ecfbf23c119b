// Stage outputs (integrate/ode_system.hpp): Dormand-Prince's interpolation of quantities
// g(t, y) read from each derivative evaluation, as the time derivative of its continuous
// extension applied to the quadrature z' = g, and Adams-Moulton's, the cubic through g at the
// step's end and the last three accepted points (its starting steps: Dormand-Prince's).
// Independent answers: the closed-form Kepler orbit (g evaluated on the exact solution), the
// derivative of the state's own dense output (for g = f the two are one formula), and the order
// of each: Hairer's DOPRI5 extension has local error O(h^5) (Hairer, Norsett & Wanner I, Sec.
// II.6), so its time derivative is O(h^4); a cubic through four points is O(h^4) in the spacing,
// the order of ABM4's global error.
#include <cmath>

#include <gtest/gtest.h>

#include "integrate/integrate.hpp"
#include "math/types.hpp"
#include "test_systems.hpp"

namespace seatsim::test {
namespace stage_outputs_test {

// The Kepler orbit with three outputs of the evaluation: |a| = 1 / r^2, r . v, and t x (an
// explicitly time-dependent one), from the last (t, y) derivative() saw.
struct KeplerWithOutputs : KeplerOrbit {
  using Outputs = Eigen::Vector3d;
  double t_last = 0.0;
  State y_last = State::Zero();
  void derivative(double t, const State& y, State& dydt) {
    t_last = t;
    y_last = y;
    KeplerOrbit::derivative(t, y, dydt);
  }
  void outputs(Outputs& g) const { g = output_of(t_last, y_last); }
  static Outputs output_of(double t, const State& y) {
    const double r2 = y[0] * y[0] + y[1] * y[1];
    return {1.0 / r2, y[0] * y[2] + y[1] * y[3], t * y[0]};
  }
};
static_assert(HasStageOutputs<KeplerWithOutputs>);

// Largest error of the interpolated outputs against g on the closed-form orbit at 7 interior
// points of every step of a fixed-step run; also the largest mismatch at the step ends against g
// of the accepted state itself (exactly the end stage's evaluation).
struct OutputErrors {
  double interior = 0.0, at_ends = 0.0;
};

OutputErrors output_errors(IntegrationMethod method, double h, double t_end) {
  KeplerWithOutputs system;
  IntegratorSettings s;
  s.method = method;
  s.fixed_step = true;
  s.h_initial = s.h_max = h;
  s.h_min = 1e-14;
  struct Observer {
    const KeplerWithOutputs* system;
    OutputErrors e;
    bool on_step(const StepView<KeplerWithOutputs::State, KeplerWithOutputs::Outputs>& v) {
      EXPECT_TRUE(v.interpolates_outputs());
      Eigen::Vector3d g;
      for (int i = 1; i <= 7; ++i) {
        const double t = v.t_prev() + v.h() * i / 8.0;
        v.interpolate_outputs(t, g);
        e.interior = std::max(e.interior, (g - KeplerWithOutputs::output_of(t, system->exact(t))).lpNorm<Eigen::Infinity>());
      }
      v.interpolate_outputs(v.t(), g);
      e.at_ends = std::max(e.at_ends, (g - KeplerWithOutputs::output_of(v.t(), v.y())).lpNorm<Eigen::Infinity>());
      return true;
    }
  } obs{&system, {}};
  const IntegrationResult r = integrate(system, s, 0.0, system.exact(0.0), t_end, obs);
  EXPECT_EQ(r.status, IntegrationStatus::completed);
  return obs.e;
}

TEST(StageOutputs, InterpolatedOutputsConvergeAtFourthOrderOnKeplerOrbit) {
  const double period = 2.0 * kPi;
  // The error against the exact orbit includes the state's global error, which for ABM4 (error
  // constant 19/270 of the predictor-corrector gap, against DOPRI5's extrapolated fifth order) is
  // asymptotic only from ~400 steps a period (ratios 2.8, 3.6, 3.8, 3.9 from 100 to 1600 steps).
  for (const auto method : {IntegrationMethod::dormand_prince, IntegrationMethod::adams_moulton}) {
    const double n = method == IntegrationMethod::dormand_prince ? 100 : 400;
    const OutputErrors e1 = output_errors(method, period / n, period);
    const OutputErrors e2 = output_errors(method, period / (2 * n), period);
    const OutputErrors e3 = output_errors(method, period / (4 * n), period);
    EXPECT_NEAR(std::log2(e1.interior / e2.interior), 4.0, 0.4) << to_string(method);
    EXPECT_NEAR(std::log2(e2.interior / e3.interior), 4.0, 0.4) << to_string(method);
    EXPECT_LT(e3.interior, method == IntegrationMethod::dormand_prince ? 1e-6 : 2e-6) << to_string(method);
    // At a step's end the value is the end evaluation's own g(t, y) (evaluated at the state the
    // step commits), bit for bit.
    EXPECT_EQ(e1.at_ends, 0.0) << to_string(method);
  }
}

// Outputs equal to the derivative itself: then the interpolated outputs are d/dt of the state's
// dense output, here against its central difference inside each step.
struct KeplerDerivativeOutputs : KeplerOrbit {
  using Outputs = State;
  State f_last = State::Zero();
  void derivative(double t, const State& y, State& dydt) {
    KeplerOrbit::derivative(t, y, dydt);
    f_last = dydt;
  }
  void outputs(Outputs& g) const { g = f_last; }
};

TEST(StageOutputs, OutputsEqualToTheDerivativeAreTheDenseOutputsTimeDerivative) {
  KeplerDerivativeOutputs system;
  IntegratorSettings s;
  s.method = IntegrationMethod::dormand_prince;
  s.rtol = s.atol = 1e-9;
  struct Observer {
    double worst = 0.0, scale = 0.0;
    bool on_step(const StepView<KeplerOrbit::State, KeplerOrbit::State>& v) {
      KeplerOrbit::State g, a, b;
      for (int i = 1; i <= 3; ++i) {
        const double t = v.t_prev() + v.h() * i / 4.0, dt = 1e-4 * v.h();
        v.interpolate_outputs(t, g);
        v.interpolate(t + dt, a);
        v.interpolate(t - dt, b);
        worst = std::max(worst, (g - (a - b) / (2.0 * dt)).lpNorm<Eigen::Infinity>());
        scale = std::max(scale, g.lpNorm<Eigen::Infinity>());
      }
      return true;
    }
  } obs;
  integrate(system, s, 0.0, system.exact(0.0), 2.0 * kPi, obs);
  EXPECT_GT(obs.scale, 0.5);
  EXPECT_LT(obs.worst, 1e-7 * obs.scale);  // the central difference's round-off and h^2 error
}

// A commit that changes the outputs at the accepted point (accept() returning
// derivative_changed) is seen from the next step's start: its first stage outputs are taken
// again after the re-evaluation, not carried from the previous step's last stage.
struct JumpingOutput {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  using Outputs = Eigen::Matrix<double, 1, 1>;
  double offset = 0.0, offset_evaluated = 0.0;
  int accepted = 0;
  void derivative(double, const State& y, State& dydt) {
    dydt[0] = -y[0];
    offset_evaluated = offset;
  }
  void project(State&) {}
  AcceptEffect accept(double, const State&) {
    if (++accepted != 3) return AcceptEffect::none;
    offset = 10.0;
    return AcceptEffect::derivative_changed;
  }
  void outputs(Outputs& g) const { g[0] = offset_evaluated; }
};

// For Adams-Moulton the fourth step is its first Adams step (three starting steps before it).
class StartOutputs : public ::testing::TestWithParam<IntegrationMethod> {};

TEST_P(StartOutputs, AreTakenAgainAfterACommitThatChangesThem) {
  JumpingOutput system;
  IntegratorSettings s;
  s.method = GetParam();
  s.fixed_step = true;
  s.h_initial = s.h_max = 0.1;
  struct Observer {
    int step = 0;
    double start_of_fourth = -1.0, end_of_third = -1.0;
    bool on_step(const StepView<JumpingOutput::State, JumpingOutput::Outputs>& v) {
      JumpingOutput::Outputs g;
      ++step;
      if (step == 3) {
        v.interpolate_outputs(v.t(), g);  // before the commit: the old offset
        end_of_third = g[0];
      }
      if (step == 4) {
        v.interpolate_outputs(v.t_prev() + 1e-9 * v.h(), g);
        start_of_fourth = g[0];
      }
      return true;
    }
  } obs;
  integrate(system, s, 0.0, JumpingOutput::State::Constant(1.0), 1.0, obs);
  EXPECT_EQ(obs.end_of_third, 0.0);
  EXPECT_NEAR(obs.start_of_fourth, 10.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(StageOutputs, StartOutputs,
                         ::testing::Values(IntegrationMethod::dormand_prince, IntegrationMethod::adams_moulton));

// RK4 does not interpolate stage outputs: an observer falls back to evaluating.
TEST(StageOutputs, DormandPrinceAndAdamsMoultonInterpolateThem) {
  for (auto m : {IntegrationMethod::adams_moulton, IntegrationMethod::runge_kutta4, IntegrationMethod::dormand_prince}) {
    KeplerWithOutputs system;
    IntegratorSettings s;
    s.method = m;
    s.fixed_step = true;
    s.h_initial = s.h_max = 0.01;
    struct Observer {
      bool interpolates = false;
      bool on_step(const StepView<KeplerWithOutputs::State, KeplerWithOutputs::Outputs>& v) {
        interpolates = v.interpolates_outputs();
        return true;
      }
    } obs;
    integrate(system, s, 0.0, system.exact(0.0), 0.1, obs);
    EXPECT_EQ(obs.interpolates, m != IntegrationMethod::runge_kutta4) << to_string(m);
  }
}

}  // namespace stage_outputs_test
}  // namespace seatsim::test
