// Restraint evaluation cost: lap belt + diagonal shoulder belt over the torso ellipsoids, buckle
// equilibrium, tensions and wrenches (compute_restraint_forces), from a warmed-up state.
#include <benchmark/benchmark.h>

#include "restraint/restraint_system.hpp"

namespace seatsim {
namespace {

struct Setup {
  RestraintModel m;
  RestraintInput in;
  RestraintState s;
  Setup(double friction, double buckle_friction) {
    m.configuration = RestraintConfiguration::lap_diagonal_left;
    m.pelvis_surface.semi_axes = Vec3(0.12, 0.185, 0.11);       // data.md §4 [D]
    m.upper_torso_surface.semi_axes = Vec3(0.125, 0.17, 0.23);  // data.md §4 [D]
    m.asis_point = default_asis_point(m.pelvis_surface);
    m.buckle_friction = buckle_friction;
    // Polyester webbing, data.md §5.1 [D]: 8 % at 11.1 kN.
    const ForceDeflectionCurve web = webbing_curve_from_strain({0.02, 0.04, 0.08}, {2780.0, 5560.0, 11120.0}, 1.0, 0.0);
    // RestraintInput starts with every anchor (A4 unused here) at rest at the origin (zero_vec3s).
    in.anchor_position[0] = Vec3(-0.10, 0.22, -0.12);
    in.anchor_position[1] = Vec3(-0.10, -0.22, -0.12);
    in.anchor_position[2] = Vec3(-0.15, 0.20, 0.62);
    in.upper_torso.position = Vec3(0.0, 0.0, 0.35);
    for (int i = 0; i < 3; ++i) {
      m.sections[i].anchor = i;
      m.sections[i].body = i < 2 ? RestraintBody::pelvis : RestraintBody::upper_torso;
      m.sections[i].webbing.curve = web;
      m.sections[i].webbing.free_length = 1.0;
      m.sections[i].webbing.friction = friction;
      m.sections[i].initial_contact = Vec3(0.12, i == 1 ? -0.08 : 0.08, i == 2 ? 0.05 : -0.02);
    }
    const Vec3 b(0.13, -0.02, -0.02);
    s = make_restraint_state(m, in, b);
    for (int i = 0; i < 3; ++i) m.sections[i].webbing.free_length = section_path_length(m, s, in, i) - 0.01;
    s = make_restraint_state(m, in, b);
    // Warm up: the occupant moves 2 cm forward over 20 accepted steps.
    RestraintForces f;
    for (int k = 0; k <= 20; ++k) {
      in.pelvis.position.x() = 0.001 * k;
      in.upper_torso.position.x() = 0.001 * k;
      in.pelvis.velocity.x() = 1.0;
      in.upper_torso.velocity.x() = 1.0;
      compute_restraint_forces(m, s, in, f);
      commit_restraint_state(m, s, in, f, 1e-3 * k, 1e-3);
    }
  }
};

// stage = true: evaluated at the next step's input (the occupant 1 mm further on, as an
// integrator stage sees it) from the last accepted state, so a free buckle has to iterate; false:
// at the accepted input itself (a free buckle is then already in equilibrium: one pass).
void run(benchmark::State& state, double friction, double buckle_friction, bool stage = false) {
  Setup w(friction, buckle_friction);
  if (stage) {
    w.in.pelvis.position.x() += 0.001;
    w.in.upper_torso.position.x() += 0.001;
  }
  RestraintForces f;
  for (auto _ : state) {
    compute_restraint_forces(w.m, w.s, w.in, f);
    benchmark::DoNotOptimize(f);
  }
  state.counters["buckle_iterations"] = f.buckle_iterations;
  state.counters["lap_left_N"] = f.sections[0].tension_anchor;
}

void BM_LapDiagonalFrictionless(benchmark::State& state) { run(state, 0.0, 0.0); }
void BM_LapDiagonalWithFriction(benchmark::State& state) { run(state, 0.3, 0.3); }
void BM_LapDiagonalFrictionlessStage(benchmark::State& state) { run(state, 0.0, 0.0, true); }
void BM_LapDiagonalWithFrictionStage(benchmark::State& state) { run(state, 0.3, 0.3, true); }
BENCHMARK(BM_LapDiagonalFrictionless);
BENCHMARK(BM_LapDiagonalWithFriction);
BENCHMARK(BM_LapDiagonalFrictionlessStage);
BENCHMARK(BM_LapDiagonalWithFrictionStage);

}  // namespace
}  // namespace seatsim
