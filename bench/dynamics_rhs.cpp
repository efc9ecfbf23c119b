// One full right-hand side of the bare occupant: kinematics, joint resistance, RNEA bias, CRBA
// mass matrix, Cholesky factorisation and solve (target: median <= 5 us on one core).
#include <benchmark/benchmark.h>

#include <memory>

#include "dynamics/forward_dynamics.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "occupant/builtin_occupants.hpp"

namespace {
using namespace seatsim;

struct Fixture {
  OccupantModel model = make_occupant(OccupantKind::kHybrid2Dummy50, JointKind::kDummy);
  std::unique_ptr<OccupantData> data = std::make_unique<OccupantData>();
  Fixture() {
    SeatedPosture p;
    p.chest_pitch = 0.1;
    p.head_pitch = 0.2;
    p.thigh_pitch = -0.1;
    place_seated(model, p, *data);
    for (int k = 0; k < kNv; ++k) data->v[k] = 0.1 * ((k * 7) % 11 - 5);
  }
};

void BM_OccupantRightHandSide(benchmark::State& state) {
  Fixture f;
  const Vec3 g(0, 0, -kStandardGravity);
  for (auto _ : state) {
    compute_kinematics(f.model, *f.data);
    clear_external_wrenches(*f.data);
    compute_forward_dynamics(f.model, *f.data, g);
    benchmark::DoNotOptimize(f.data->vdot.data());
  }
}
BENCHMARK(BM_OccupantRightHandSide);

void BM_Kinematics(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) {
    compute_kinematics(f.model, *f.data);
    benchmark::DoNotOptimize(f.data->position.data());
  }
}
BENCHMARK(BM_Kinematics);

void BM_MassMatrix(benchmark::State& state) {
  Fixture f;
  compute_kinematics(f.model, *f.data);
  for (auto _ : state) {
    compute_mass_matrix(f.model, *f.data);
    benchmark::DoNotOptimize(f.data->mass_matrix.data());
  }
}
BENCHMARK(BM_MassMatrix);

// What the right-hand side runs: the upper triangle only, straight into the factor's storage.
void BM_MassMatrixUpper(benchmark::State& state) {
  Fixture f;
  compute_kinematics(f.model, *f.data);
  for (auto _ : state) {
    compute_mass_matrix_upper(f.model, *f.data, f.data->factor);
    benchmark::DoNotOptimize(f.data->factor.data());
  }
}
BENCHMARK(BM_MassMatrixUpper);

void BM_TreeCholesky(benchmark::State& state) {
  Fixture f;
  compute_kinematics(f.model, *f.data);
  compute_mass_matrix(f.model, *f.data);
  for (auto _ : state) {
    f.data->factor = f.data->mass_matrix;
    factor_tree_cholesky(f.data->factor);
    f.data->vdot = f.data->bias;
    solve_tree_cholesky(f.data->factor, f.data->vdot);
    benchmark::DoNotOptimize(f.data->vdot.data());
  }
}
BENCHMARK(BM_TreeCholesky);

void BM_AccelerationsAndReactions(benchmark::State& state) {
  Fixture f;
  const Vec3 g(0, 0, -kStandardGravity);
  compute_kinematics(f.model, *f.data);
  compute_forward_dynamics(f.model, *f.data, g);
  for (auto _ : state) {
    compute_accelerations_and_reactions(f.model, *f.data, g);
    benchmark::DoNotOptimize(f.data->reaction.data());
  }
}
BENCHMARK(BM_AccelerationsAndReactions);

}  // namespace
