// The step loop allocates nothing: the allocation count seen by the observer at the first
// accepted step equals the count at the last one, for fixed-size states and for a run-time
// size (Eigen::Dynamic, buffers sized once before the loop), with rejections, retries and
// dense-output sampling inside the loop.
#include <gtest/gtest.h>

#include "counting_allocator.hpp"
#include "integrate/integrate.hpp"
#include "math/types.hpp"
#include "test_systems.hpp"

namespace seatsim::test {
namespace allocation_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace allocation_test;
namespace allocation_test {

// Three independent harmonic oscillators in a run-time-sized state (x_i, v_i pairs).
struct DynamicOscillators {
  static constexpr int kSize = Eigen::Dynamic;
  using State = Eigen::VectorXd;
  Eigen::Index size() const { return 6; }
  void derivative(double, const State& y, State& dydt) {
    for (int i = 0; i < 3; ++i) {
      const double w = 1.0 + i;
      dydt[2 * i] = y[2 * i + 1];
      dydt[2 * i + 1] = -w * w * y[2 * i];
    }
  }
  void project(State&) {}
  void accept(double, const State&) {}
};

template <class State>
struct AllocationWatch {
  long at_first_step = -1;
  long at_last_step = -1;
  int steps = 0;
  State sample;  // sized before the run
  bool on_step(const StepView<State>& v) {
    v.interpolate(0.5 * (v.t_prev() + v.t()), sample);  // dense output is part of the loop
    if (at_first_step < 0) at_first_step = allocation_count();
    at_last_step = allocation_count();
    ++steps;
    return true;
  }
};

IntegratorSettings settings(IntegrationMethod m) {
  IntegratorSettings s;
  s.method = m;
  s.rtol = s.atol = 1e-9;
  s.h_initial = 0.5;  // too long: the first steps are rejected
  s.h_max = 1.0;
  return s;
}

TEST(NoAllocation, StepLoopAllocatesNothingWithFixedSizeState) {
  for (auto m : {IntegrationMethod::adams_moulton, IntegrationMethod::dormand_prince,
                 IntegrationMethod::runge_kutta4, IntegrationMethod::chebyshev_rkc}) {
    KeplerOrbit system{0.5};
    AllocationWatch<KeplerOrbit::State> watch;
    const IntegrationResult r = integrate(system, settings(m), 0.0, system.exact(0.0), 10.0, watch);
    ASSERT_EQ(r.status, IntegrationStatus::completed);
    ASSERT_GT(r.rejected_steps, 0);
    ASSERT_GT(watch.steps, 100);
    EXPECT_EQ(watch.at_last_step, watch.at_first_step) << to_string(m);
  }
}

TEST(NoAllocation, StepLoopAllocatesNothingWithRunTimeSizedState) {
  if (!malloc_is_counted()) GTEST_SKIP() << "malloc not replaceable here; operator new still counted";
  for (auto m : {IntegrationMethod::adams_moulton, IntegrationMethod::dormand_prince,
                 IntegrationMethod::runge_kutta4, IntegrationMethod::chebyshev_rkc}) {
    DynamicOscillators system;
    AllocationWatch<Eigen::VectorXd> watch;
    watch.sample = Eigen::VectorXd::Zero(6);
    Eigen::VectorXd y0(6);
    y0 << 1, 0, 1, 0, 1, 0;
    const long before = allocation_count();
    const IntegrationResult r = integrate(system, settings(m), 0.0, y0, 10.0, watch);
    ASSERT_EQ(r.status, IntegrationStatus::completed);
    ASSERT_GT(watch.steps, 100);
    EXPECT_GT(watch.at_first_step, before);  // the counter does see Eigen's buffers
    EXPECT_EQ(watch.at_last_step, watch.at_first_step) << to_string(m);
  }
}

}  // namespace
}  // namespace seatsim::test
