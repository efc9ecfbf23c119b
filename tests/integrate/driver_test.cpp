// The driver's contract: statuses, landing on t_end, accept once per accepted step (projected),
// observer stop, determinism, and agreement of the two methods with each other.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "integrate/integrate.hpp"
#include "math/types.hpp"
#include "test_systems.hpp"

namespace seatsim::test {
namespace driver_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace driver_test;
namespace driver_test {

constexpr IntegrationMethod kMethods[] = {IntegrationMethod::adams_moulton, IntegrationMethod::dormand_prince,
                                          IntegrationMethod::runge_kutta4};

IntegratorSettings adaptive(IntegrationMethod m, double tol) {
  IntegratorSettings s;
  s.method = m;
  s.rtol = s.atol = tol;
  s.h_initial = 1e-3;
  s.h_min = 1e-10;
  s.h_max = 0.1;
  return s;
}

// y' = y^2 from y(0) = 1 blows up at t = 1 (y = 1 / (1 - t)); the steps shrink towards it
// until the error test needs a step below h_min. (RK4 with step doubling is left out: with the
// error scale max(|y0|, |y1|) it can accept a step that jumps over the pole, both of its
// solutions being equally wrong there; see docs/integrators.md.)
TEST(Driver, StepUnderflowReportedBeforeRiccatiBlowUp) {
  for (auto m : {IntegrationMethod::adams_moulton, IntegrationMethod::dormand_prince}) {
    Riccati system;
    NullObserver obs;
    const IntegrationResult r = integrate(system, adaptive(m, 1e-8), 0.0, Riccati::exact(0.0), 2.0, obs);
    EXPECT_EQ(r.status, IntegrationStatus::step_underflow) << to_string(m);
    EXPECT_LT(r.t_reached, 1.0) << to_string(m) << " " << r.message;
    EXPECT_GT(r.t_reached, 0.999);
    EXPECT_GT(r.rejected_steps, 0);
    EXPECT_NE(r.message.find("underflow"), std::string::npos);
  }
}

// A derivative that turns NaN past t = 0.5: smaller steps cannot help, so the run ends with
// nonfinite, having accepted states only up to 0.5.
struct NanAfterHalf {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  void derivative(double t, const State&, State& dydt) {
    dydt[0] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  }
  void project(State&) {}
  void accept(double, const State&) {}
};

TEST(Driver, NonfiniteDerivativeEndsRunAfterRetries) {
  for (auto m : kMethods) {
    NanAfterHalf system;
    NullObserver obs;
    const IntegrationResult r = integrate(system, adaptive(m, 1e-6), 0.0, NanAfterHalf::State::Zero(), 1.0, obs);
    EXPECT_EQ(r.status, IntegrationStatus::nonfinite) << to_string(m);
    EXPECT_LE(r.t_reached, 0.5);
    EXPECT_GT(r.t_reached, 0.4);
    EXPECT_GE(r.rejected_steps, 3);  // the failed step and its two retries
  }
}

// A NaN that a smaller step avoids: f is NaN when evaluated more than 0.05 s after the start
// of the current step (committed in accept), as a contact model might fail on a grossly
// overshooting stage. The first try of 0.1 s fails; the retry with h / 4 succeeds.
struct NanForLongSteps {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  double last_t = 0.0;  // start of the current step (committed in accept)
  void derivative(double t, const State&, State& dydt) {
    dydt[0] = (t - last_t > 0.05) ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  }
  void project(State&) {}
  void accept(double t, const State&) { last_t = t; }
};

TEST(Driver, NonfiniteStepRetriedWithSmallerStepRecovers) {
  for (auto m : {IntegrationMethod::dormand_prince, IntegrationMethod::runge_kutta4}) {
    NanForLongSteps system;
    IntegratorSettings s = adaptive(m, 1e-6);
    s.h_initial = 0.1;
    NullObserver obs;
    NanForLongSteps::State y_end;
    const IntegrationResult r = integrate(system, s, 0.0, NanForLongSteps::State::Zero(), 0.3, obs, y_end);
    EXPECT_EQ(r.status, IntegrationStatus::completed) << to_string(m);
    EXPECT_GE(r.rejected_steps, 1);
    EXPECT_NEAR(y_end[0], 0.3, 1e-12);  // y = t
  }
}

TEST(Driver, FinalStepLandsExactlyOnTEnd) {
  for (auto m : kMethods) {
    HarmonicOscillator system;
    NullObserver obs;
    const double t_end = 1.0 / 3.0;
    const IntegrationResult r = integrate(system, adaptive(m, 1e-7), 0.0, system.exact(0.0), t_end, obs);
    EXPECT_EQ(r.status, IntegrationStatus::completed);
    EXPECT_EQ(r.t_reached, t_end) << to_string(m);  // exact, not approximately
  }
}

TEST(Driver, ObserverFalseStopsRun) {
  struct StopAfterFive {
    int calls = 0;
    bool on_step(const StepView<HarmonicOscillator::State>&) { return ++calls < 5; }
  };
  for (auto m : kMethods) {
    HarmonicOscillator system;
    StopAfterFive obs;
    const IntegrationResult r = integrate(system, adaptive(m, 1e-7), 0.0, system.exact(0.0), 10.0, obs);
    EXPECT_EQ(r.status, IntegrationStatus::stopped);
    EXPECT_EQ(r.steps, 5);
    EXPECT_LT(r.t_reached, 10.0);
  }
}

// accept() exactly once per accepted step, never for a rejected one, after project(): the
// accept times must be the observer's step ends, one to one, in order, and the run must have had
// rejections for this to mean anything. RK4 projects once per accepted step (a passing trial's
// end state, before its last evaluation); Dormand-Prince every trial's end state before its FSAL
// evaluation (dormand_prince.hpp), so once per trial, accepted or rejected; Adams-Moulton its
// passing Adams trials and every starting (Dormand-Prince) trial.
struct RecordingOrbit : KeplerOrbit {
  int project_calls = 0;
  int pending_projects = 0;
  int most_pending = 0;  // project() calls between two accept()s, at most
  bool project_before_each_accept = true;
  std::vector<double> accept_times;
  void project(State&) {
    ++project_calls;
    ++pending_projects;
  }
  void accept(double t, const State&) {
    project_before_each_accept = project_before_each_accept && pending_projects >= 1;
    most_pending = std::max(most_pending, pending_projects);
    pending_projects = 0;
    accept_times.push_back(t);
  }
};

TEST(Driver, ProjectAndAcceptCalledOncePerAcceptedStepOnly) {
  struct Times {
    std::vector<double> t;
    bool on_step(const StepView<KeplerOrbit::State>& v) {
      t.push_back(v.t());
      return true;
    }
  };
  for (auto m : kMethods) {
    RecordingOrbit system;
    system.accept_times.reserve(4096);
    IntegratorSettings s = adaptive(m, 1e-9);
    s.h_initial = 0.5;  // far too long: forces rejections at the start
    s.h_max = 1.0;
    Times obs;
    const IntegrationResult r = integrate(system, s, 0.0, system.exact(0.0), 4.0 * kPi, obs);
    ASSERT_EQ(r.status, IntegrationStatus::completed);
    EXPECT_GT(r.rejected_steps, 0) << to_string(m);
    if (m == IntegrationMethod::dormand_prince) {
      EXPECT_EQ(system.project_calls, r.steps + r.rejected_steps) << to_string(m);
    } else if (m == IntegrationMethod::adams_moulton) {
      EXPECT_GE(system.project_calls, r.steps) << to_string(m);
      EXPECT_LE(system.project_calls, r.steps + r.rejected_steps) << to_string(m);
    } else {
      EXPECT_EQ(system.project_calls, r.steps) << to_string(m);
      EXPECT_EQ(system.most_pending, 1) << to_string(m);
    }
    EXPECT_EQ(static_cast<long>(system.accept_times.size()), r.steps);
    EXPECT_TRUE(system.project_before_each_accept);
    EXPECT_EQ(system.accept_times, obs.t);
  }
}

// A hysteresis-like switch committed in accept(): y' = -k y with k = 1 until the first
// accepted time >= 0.5, then k = 3. The exact solution with that switch time t_s is
// y = exp(-t_s) exp(-3 (t - t_s)). accept() returns true there, so each method re-evaluates f
// (and the Adams method restarts) instead of reusing the stale derivative.
struct SwitchingDecay {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  double k = 1.0;
  double t_switch = -1.0;
  void derivative(double, const State& y, State& dydt) { dydt = -k * y; }
  void project(State&) {}
  bool accept(double t, const State&) {
    if (t_switch < 0.0 && t >= 0.5) {
      t_switch = t;
      k = 3.0;
      return true;
    }
    return false;
  }
};

TEST(Driver, DiscontinuityReportedByAcceptKeepsAccuracy) {
  for (auto m : kMethods) {
    SwitchingDecay system;
    NullObserver obs;
    SwitchingDecay::State y_end;
    const IntegrationResult r = integrate(system, adaptive(m, 1e-9), 0.0, SwitchingDecay::State::Ones(), 1.0, obs, y_end);
    ASSERT_EQ(r.status, IntegrationStatus::completed);
    ASSERT_GE(system.t_switch, 0.5);
    const double exact = std::exp(-system.t_switch) * std::exp(-3.0 * (1.0 - system.t_switch));
    EXPECT_NEAR(y_end[0], exact, 1e-8) << to_string(m);
  }
}

// History committed in accept() and outputs sampled inside a step: y = 1 - cos t (y' = sin t)
// drives a play operator of half-width w (backlash: the output p follows y only once |y - p|
// reaches w), whose state is committed at accepted steps, as webbing and cushion hysteresis are in
// a run. Evaluated at a time inside the step, the output is clamp(p_committed, y - w, y + w). With
// the history of the step's start (before_accept) that is the exact play output; with the history
// already committed at the step's end (on_step) it is stale by up to the change of y over the
// step. Independent answer: the play operator's closed form for a rising input from p(0) = 0,
// max(0, y - w). (The input rises monotonically on [0, pi]: at a turning point inside a step the
// step-end commit would miss the extreme, a separate, second-order effect of committing at steps.)
struct PlayOnRamp {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  static constexpr double kW = 0.25;
  double p = 0.0;  // committed play output
  void derivative(double t, const State&, State& dydt) { dydt[0] = std::sin(t); }
  void project(State&) {}
  void accept(double, const State& y) { p = output(y[0]); }
  double output(double y) const { return std::clamp(p, y - kW, y + kW); }
  static double exact(double t) { return std::max(0.0, 1.0 - std::cos(t) - kW); }
};

struct PlaySampler {
  PlayOnRamp& system;
  bool sample_before_accept = true;
  double dt = 0.01;
  int next = 1;
  double max_error = 0.0;
  int samples = 0;
  template <class View>
  void sample(const View& v) {
    PlayOnRamp::State y;
    for (; next * dt <= v.t(); ++next) {
      v.interpolate(next * dt, y);
      max_error = std::max(max_error, std::abs(system.output(y[0]) - PlayOnRamp::exact(next * dt)));
      ++samples;
    }
  }
  template <class View>
  void before_accept(const View& v) {
    if (sample_before_accept) sample(v);
  }
  template <class View>
  bool on_step(const View& v) {
    if (!sample_before_accept) sample(v);
    return true;
  }
};

TEST(Driver, ObserverSamplesInsideAStepWithTheHistoryItWasIntegratedWith) {
  for (auto m : kMethods) {
    IntegratorSettings s = adaptive(m, 1e-10);
    s.h_max = 0.2;  // steps 20 samples long: a stale history shows
    double error[2] = {0.0, 0.0};
    for (int before = 0; before < 2; ++before) {
      PlayOnRamp system;
      PlaySampler obs{system, before == 1};
      const IntegrationResult r = integrate(system, s, 0.0, PlayOnRamp::State::Zero(), kPi, obs);
      ASSERT_EQ(r.status, IntegrationStatus::completed);
      EXPECT_EQ(obs.samples, 314);
      error[before] = obs.max_error;
    }
    EXPECT_LT(error[1], 1e-5) << to_string(m);  // before_accept: the exact play output (dense-output error)
    EXPECT_GT(error[0], 1e-2) << to_string(m);  // after the commit: stale by ~ sin(t) h
  }
}

TEST(Driver, SameInputsGiveBitIdenticalResults) {
  for (auto m : kMethods) {
    KeplerOrbit a, b;
    NullObserver obs;
    KeplerOrbit::State ya, yb;
    const IntegrationResult ra = integrate(a, adaptive(m, 1e-8), 0.0, a.exact(0.0), 5.0, obs, ya);
    const IntegrationResult rb = integrate(b, adaptive(m, 1e-8), 0.0, b.exact(0.0), 5.0, obs, yb);
    EXPECT_EQ(ra.steps, rb.steps);
    EXPECT_EQ(ra.rhs_evaluations, rb.rhs_evaluations);
    EXPECT_EQ(ra.rejected_steps, rb.rejected_steps);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(ya[i], yb[i]);  // bitwise, no tolerance
  }
}

// Agreement of the two methods, each against the closed form and against the other, at the
// same tolerance: a moderately stiff overdamped oscillator (eigenvalues -10 and -990 1/s,
// stiffness ratio ~100) and the Kepler orbit.
template <class System>
void expect_methods_agree(const System& system, double t_end, double tol, double bound) {
  typename System::State y_am, y_dp;
  NullObserver obs;
  System a = system, b = system;
  const IntegrationResult ram = integrate(a, adaptive(IntegrationMethod::adams_moulton, tol), 0.0, system.exact(0.0), t_end, obs, y_am);
  const IntegrationResult rdp = integrate(b, adaptive(IntegrationMethod::dormand_prince, tol), 0.0, system.exact(0.0), t_end, obs, y_dp);
  ASSERT_EQ(ram.status, IntegrationStatus::completed);
  ASSERT_EQ(rdp.status, IntegrationStatus::completed);
  const typename System::State exact = system.exact(t_end);
  EXPECT_LT((y_am - exact).template lpNorm<Eigen::Infinity>(), bound);
  EXPECT_LT((y_dp - exact).template lpNorm<Eigen::Infinity>(), bound);
  EXPECT_LT((y_am - y_dp).template lpNorm<Eigen::Infinity>(), 2.0 * bound);
}

TEST(Driver, MethodsAgreeOnModeratelyStiffDampedOscillator) {
  // Solution scale: |x| <= 1 m, |v| <= ~10 m/s; 100 x tol of slack for error accumulation.
  expect_methods_agree(DampedOscillator{100.0, 5.0}, 0.3, 1e-8, 1e-6);
}

TEST(Driver, MethodsAgreeOnKeplerOrbit) {
  expect_methods_agree(KeplerOrbit{0.5}, 2.0 * kPi, 1e-10, 1e-6);
}

TEST(Driver, InvalidSettingsRejectedBeforeAnyStep) {
  HarmonicOscillator system;
  NullObserver obs;
  IntegratorSettings s;
  s.h_min = 0.0;
  EXPECT_THROW(integrate(system, s, 0.0, system.exact(0.0), 1.0, obs), std::invalid_argument);
  s = IntegratorSettings{};
  s.atol_components = {1e-6};  // wrong size: the state has 2 components
  EXPECT_THROW(integrate(system, s, 0.0, system.exact(0.0), 1.0, obs), std::invalid_argument);
  s = IntegratorSettings{};
  s.h_initial = 1.0;  // above h_max
  EXPECT_THROW(integrate(system, s, 0.0, system.exact(0.0), 1.0, obs), std::invalid_argument);
}

// Per-component absolute tolerances: a loose atol on a component that stays near zero lets
// the run take fewer steps than the tight scalar one.
TEST(Driver, PerComponentToleranceChangesTheStepCount) {
  HarmonicOscillator system;
  NullObserver obs;
  IntegratorSettings s = adaptive(IntegrationMethod::dormand_prince, 1e-10);
  const long tight = integrate(system, s, 0.0, system.exact(0.0), 10.0, obs).steps;
  s.atol_components = {1e-10, 1e-4};
  s.rtol_components = {1e-10, 1e-4};
  const long loose = integrate(system, s, 0.0, system.exact(0.0), 10.0, obs).steps;
  EXPECT_LT(loose, tight);
}

}  // namespace
}  // namespace seatsim::test
