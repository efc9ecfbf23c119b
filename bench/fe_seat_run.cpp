// Whole-run cost of the finite-element seat: cases/fe-seat-example.yaml against the same case
// with a rigid seat (the compiled Model with its seat structure removed: same occupant, pulse,
// cushion planes and belts, anchors on the airframe). Issue 7's target: the FE seat at most 3 x
// the rigid seat's wall time (the paper's FE seat cost 5 to 10 x). Counters: both CPU times per
// run and their ratio; the seat analyses per run.
#include <benchmark/benchmark.h>

#include <chrono>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace {

using namespace seatsim;

Model fe_model() { return compile_model(load_case(std::string(SEATSIM_SOURCE_DIR) + "/cases/fe-seat-example.yaml")); }

Model rigid_model() {
  Model m = fe_model();
  m.seat_structure = SeatStructureModel{};  // rigid seat: planes and anchors fixed to the aircraft
  return m;
}

double seconds(const Model& m, long& analyses) {
  const auto t0 = std::chrono::steady_clock::now();
  const RunOutput out = run_simulation(m);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out.summary.contains("seat")) analyses = out.summary["seat"].value("analyses", 0L);
  benchmark::DoNotOptimize(out.summary.size());
  return s;
}

void FeSeatAgainstRigidSeat(benchmark::State& state) {
  const Model fe = fe_model(), rigid = rigid_model();
  double t_fe = 0.0, t_rigid = 0.0;
  long analyses = 0, none = 0;
  for (auto _ : state) {
    t_rigid += seconds(rigid, none);
    t_fe += seconds(fe, analyses);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rigid_s"] = t_rigid / n;
  state.counters["fe_s"] = t_fe / n;
  state.counters["ratio"] = t_fe / t_rigid;
  state.counters["seat_analyses"] = static_cast<double>(analyses);
}
BENCHMARK(FeSeatAgainstRigidSeat)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();

}  // namespace
