// Integrator overhead per step on a state the size of the occupant's (36 positions incl.
// quaternions + 29 velocities = 65), with a deliberately cheap right-hand side (a chain of
// coupled damped oscillators) so the time measured is the integrator's own: stage
// combinations, error norm, controller, dense-output preparation, history handling.
// The real right-hand side (kinematics, contacts, belts, 29 x 29 solve) will dominate; the
// rhs-calls-per-step counter says how many of those each method needs.
#include <benchmark/benchmark.h>

#include "integrate/integrate.hpp"

namespace {

using seatsim::IntegrationMethod;

struct OscillatorChain {
  static constexpr int kSize = 65;
  using State = Eigen::Matrix<double, kSize, 1>;
  void derivative(double, const State& y, State& dydt) {
    // y[0..31]: positions, y[32..63]: velocities, y[64]: a slow decaying extra state.
    for (int i = 0; i < 32; ++i) {
      const double left = i > 0 ? y[i - 1] : 0.0;
      const double right = i < 31 ? y[i + 1] : 0.0;
      dydt[i] = y[32 + i];
      dydt[32 + i] = -(2.0 * y[i] - left - right) * 1.0e4 - 5.0 * y[32 + i];
    }
    dydt[64] = -y[64];
  }
  void project(State&) {}
  void accept(double, const State&) {}
};

void run(benchmark::State& state, IntegrationMethod method) {
  OscillatorChain system;
  OscillatorChain::State y0 = OscillatorChain::State::Zero();
  for (int i = 0; i < 32; ++i) y0[32 + i] = 1.0 + 0.01 * i;  // 1 m/s initial velocities
  y0[64] = 1.0;
  seatsim::IntegratorSettings s;
  s.method = method;
  s.rtol = 1e-6;
  s.atol = 1e-8;
  s.h_initial = 1e-5;
  s.h_max = 1e-3;
  seatsim::NullObserver obs;
  long steps = 0, rhs = 0;
  for (auto _ : state) {
    const seatsim::IntegrationResult r = seatsim::integrate(system, s, 0.0, y0, 0.1, obs);
    steps += r.steps;
    rhs += r.rhs_evaluations;
    benchmark::DoNotOptimize(r.t_reached);
  }
  state.counters["steps_per_run"] = static_cast<double>(steps) / state.iterations();
  state.counters["rhs_per_step"] = static_cast<double>(rhs) / steps;
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_AdamsMoulton(benchmark::State& state) { run(state, IntegrationMethod::adams_moulton); }
void BM_DormandPrince(benchmark::State& state) { run(state, IntegrationMethod::dormand_prince); }
void BM_RungeKutta4(benchmark::State& state) { run(state, IntegrationMethod::runge_kutta4); }

BENCHMARK(BM_AdamsMoulton)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DormandPrince)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RungeKutta4)->Unit(benchmark::kMillisecond);

}  // namespace
