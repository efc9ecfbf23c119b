// Cost of one quasi-static seat update on a paper-like seat (16-beam pan frame with membrane pan,
// two-member back with a rigid crossmember, legs and braces: 38 beams, 32 membranes, 39 nodes).
#include <benchmark/benchmark.h>

#include "../tests/seat/paper_like_seat.hpp"
#include "seat/energy_absorber.hpp"
#include "seat/seat_analysis.hpp"
#include "seat/seat_loads.hpp"
#include "seat/static_strength.hpp"

namespace seatsim {
namespace {

// Occupant loads of a forward crash at a moderate level: cushion, back, lap-belt fittings.
Eigen::VectorXd occupant_loads(const SeatModel& m, const test::PaperLikeSeat& seat, double scale) {
  Eigen::VectorXd p = make_seat_load_vector(m);
  distribute_pan_load(m, Vec3(0.17, 0.0, 0.4), scale * Vec3(400, 0, -3000), p);
  distribute_back_load(m, Vec3(-0.05, 0.0, 0.70), scale * Vec3(-300, 0, -50), p);
  add_nodal_load(m, p, seat.pan_node[0][0], scale * Vec3(1500, -300, 400));
  add_nodal_load(m, p, seat.pan_node[0][4], scale * Vec3(1500, 300, 400));
  return p;
}

// One elastic update (the common case during a run: assemble, factor, solve, event check).
void BM_SeatUpdateElastic(benchmark::State& st) {
  const auto seat = test::make_paper_like_seat();
  const SeatModel m = compile_seat_model(seat.description);
  SeatState s = make_seat_state(m);
  const Eigen::VectorXd a = occupant_loads(m, seat, 0.10), b = occupant_loads(m, seat, 0.11);
  advance_seat_state(m, s, a);  // warm up
  bool flip = false;
  for (auto _ : st) {
    const auto status = advance_seat_state(m, s, flip ? a : b);
    benchmark::DoNotOptimize(status);
    flip = !flip;
  }
  st.counters["free_dofs"] = m.free_count;
  st.counters["hinges"] = s.plastic_hinge_count;
}
BENCHMARK(BM_SeatUpdateElastic)->Unit(benchmark::kMicrosecond);

// A whole static-strength run (Part 25 forward) from zero load to collapse, event to event.
void BM_SeatStaticStrengthToCollapse(benchmark::State& st) {
  const auto seat = test::make_paper_like_seat();
  const SeatModel m = compile_seat_model(seat.description);
  std::vector<OccupantLoadPoint> pts{{seat.pan_node[0][0], 0.2}, {seat.pan_node[0][4], 0.2},
                                     {seat.back_top_left, 0.15}, {seat.back_top_right, 0.15},
                                     {seat.pan_node[4][1], 0.1},  {seat.pan_node[4][2], 0.1},
                                     {seat.pan_node[4][3], 0.1}};
  const StaticStrengthCase c = make_emergency_landing_case(CertificationPart::Part25, LoadDirection::Forward, 77.0, pts);
  StaticStrengthResult r;
  for (auto _ : st) {
    r = run_static_strength(m, c);
    benchmark::DoNotOptimize(r.collapse_load_factor);
  }
  int formed = 0;
  for (const auto& e : r.events) formed += e.kind == HingeEventKind::Formed;
  st.counters["events"] = static_cast<double>(r.events.size());
  st.counters["hinges_formed"] = formed;
  st.counters["collapse_g"] = r.collapse_load_factor;
  st.counters["first_hinge_g"] = r.has_first_hinge ? r.first_hinge.parameter : 0.0;
}
BENCHMARK(BM_SeatStaticStrengthToCollapse)->Unit(benchmark::kMillisecond);

void BM_EnergyAbsorberForce(benchmark::State& st) {
  EnergyAbsorberModel ea;
  ea.operating_load = 10.2e3;
  ea.stroke_limit = 0.3;
  EnergyAbsorberState s;
  s.plastic_stroke = 0.05;
  double x = 0.0;
  for (auto _ : st) {
    x += 1e-7;
    benchmark::DoNotOptimize(compute_energy_absorber_force(ea, s, 0.06 + x, 5.0));
  }
}
BENCHMARK(BM_EnergyAbsorberForce);

}  // namespace
}  // namespace seatsim
