// Dense output between the steps against the closed form: DOPRI5's continuous extension is of
// order 4 (local error O(h^5): Hairer, Norsett & Wanner I, Sec. II.6), so in a fixed-step run
// its error at interior points falls like h^5, the same as the step-end error; the cubic
// Hermite interpolant of the ABM4 and RK4 steps has error O(h^4) (Hairer I, Eq. (6.7)), the
// order of those methods.
#include <cmath>

#include <gtest/gtest.h>

#include "integrate/integrate.hpp"
#include "math/types.hpp"
#include "test_systems.hpp"

namespace seatsim::test {
namespace dense_output_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace dense_output_test;
namespace dense_output_test {

template <class System>
double max_dense_error(System system, IntegrationMethod method, double h, double t_end) {
  IntegratorSettings s;
  s.method = method;
  s.fixed_step = true;
  s.h_initial = h;
  s.h_max = h;
  s.h_min = 1e-14;
  ErrorObserver<System> obs;
  obs.system = &system;
  obs.samples = 7;
  obs.buffer = system.exact(0.0);
  const IntegrationResult r = integrate(system, s, 0.0, system.exact(0.0), t_end, obs);
  EXPECT_EQ(r.status, IntegrationStatus::completed);
  return obs.max_dense_error;
}

template <class System>
void expect_dense_order(const System& system, IntegrationMethod method, double h, double t_end,
                        double expected) {
  const double e1 = max_dense_error(system, method, h, t_end);
  const double e2 = max_dense_error(system, method, h / 2, t_end);
  const double e3 = max_dense_error(system, method, h / 4, t_end);
  EXPECT_NEAR(std::log2(e1 / e2), expected, 0.3) << to_string(method);
  EXPECT_NEAR(std::log2(e2 / e3), expected, 0.3) << to_string(method);
}

TEST(DenseOutput, InterpolantConvergesAtMethodOrderOnHarmonicOscillator) {
  expect_dense_order(HarmonicOscillator{}, IntegrationMethod::dormand_prince, 0.2, 10.0, 5.0);
  expect_dense_order(HarmonicOscillator{}, IntegrationMethod::adams_moulton, 0.05, 10.0, 4.0);
  expect_dense_order(HarmonicOscillator{}, IntegrationMethod::runge_kutta4, 0.1, 10.0, 4.0);
}

TEST(DenseOutput, InterpolantConvergesAtMethodOrderOnKeplerOrbit) {
  const double period = 2.0 * kPi;
  expect_dense_order(KeplerOrbit{0.5}, IntegrationMethod::dormand_prince, period / 200, period, 5.0);
  expect_dense_order(KeplerOrbit{0.5}, IntegrationMethod::adams_moulton, period / 800, period, 4.0);
}

// With error control the steps are long; sampling at 20 kHz inside them must stay as accurate
// as the step ends (within a factor 3 here), which is what the injury record relies on.
TEST(DenseOutput, SamplesInsideAdaptiveStepsAreAsAccurateAsStepEnds) {
  for (auto m : {IntegrationMethod::dormand_prince, IntegrationMethod::adams_moulton}) {
    DampedOscillator system{2.0 * kPi * 10.0, 0.2};
    IntegratorSettings s;
    s.method = m;
    s.rtol = s.atol = 1e-8;
    s.h_max = 0.05;
    ErrorObserver<DampedOscillator> obs;
    obs.system = &system;
    obs.samples = 9;
    obs.buffer = system.exact(0.0);
    const IntegrationResult r = integrate(system, s, 0.0, system.exact(0.0), 0.3, obs);
    ASSERT_EQ(r.status, IntegrationStatus::completed);
    EXPECT_GT(obs.max_end_error, 0.0);
    EXPECT_LT(obs.max_dense_error, 3.0 * obs.max_end_error) << to_string(m);
  }
}

TEST(DenseOutput, InterpolantMatchesStepEndsExactly) {
  // At t_prev the interpolant returns the previous accepted state; at t the projected state.
  KeplerOrbit system{0.5};
  IntegratorSettings s;
  s.method = IntegrationMethod::dormand_prince;
  struct Check {
    KeplerOrbit::State previous, buffer;
    bool first = true;
    double worst = 0.0;
    bool on_step(const StepView<KeplerOrbit::State>& v) {
      if (!first) {
        v.interpolate(v.t_prev(), buffer);
        worst = std::max(worst, (buffer - previous).lpNorm<Eigen::Infinity>());
      }
      v.interpolate(v.t(), buffer);
      worst = std::max(worst, (buffer - v.y()).lpNorm<Eigen::Infinity>());
      previous = v.y();
      first = false;
      return true;
    }
  } check;
  integrate(system, s, 0.0, system.exact(0.0), 1.0, check);
  EXPECT_LT(check.worst, 1e-15);
}

}  // namespace
}  // namespace seatsim::test
