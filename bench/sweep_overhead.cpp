// Per-run overhead of a sweep (issue 10: under 5 % of the run itself, without --keep-runs):
// everything a sweep does for one variant besides run_simulation — write the variant's case
// text, parse and check it, compile the Model, flatten summary.json, the pass/fail columns, the
// row file (atomic write) and its share of rebuilding sweep.csv — against one cami-sled run.
#include <benchmark/benchmark.h>

#include <fstream>

#include <filesystem>

#include "sim/process_memory.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"
#include "sweep/sweep_result.hpp"
#include "sweep/sweep_run.hpp"
#include "sweep/sweep_table.hpp"

namespace {
using namespace seatsim;

struct Fixture {
  SweepSpec spec = load_sweep_spec(std::filesystem::path(SEATSIM_SOURCE_DIR) / "cases/cami-sled-sweep.yaml");
  std::vector<SweepVariant> variants = expand_design(spec);
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "seatsim_bench_sweep";
  nlohmann::ordered_json summary;
  Fixture() {
    keep_freed_memory_for_reuse();  // as seatsim's main() does
    std::filesystem::remove_all(dir);
    summary = run_simulation(compile_model(parse_case(variant_case_yaml(spec, variants[0]), "bench"))).summary;
  }
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_SweepPerRunOverhead(benchmark::State& state) {
  Fixture& f = fixture();
  std::vector<std::string> columns;
  for (const auto& p : f.spec.parameters) columns.push_back(p.column);
  std::size_t i = 0;
  for (auto _ : state) {
    const SweepVariant& v = f.variants[i++ % f.variants.size()];
    const Model model = compile_model(parse_case(variant_case_yaml(f.spec, v), "bench"));
    benchmark::DoNotOptimize(model.name);
    SweepRow row;
    row.index = v.index;
    row.seed = v.seed;
    row.status = "completed";
    for (std::size_t k = 0; k < f.spec.parameters.size(); ++k) row.parameters[f.spec.parameters[k].column] = *v.values[k].si;
    flatten_json(f.summary, "", row.results);
    add_check_columns(f.summary, f.spec.rule, row.results);
    write_row(f.dir, row);
    // Its share of the final sweep.csv: reading its own row back (what read_rows does once per
    // row at the end; reading every row so far here would grow with the iteration count) and
    // formatting its line.
    std::ifstream in(row_path(f.dir, v.index), std::ios::binary);
    const SweepRow back = row_from_json(nlohmann::json::parse(in), "bench");
    benchmark::DoNotOptimize(sweep_csv(columns, {back}, 0));
  }
}
BENCHMARK(BM_SweepPerRunOverhead)->Unit(benchmark::kMillisecond);

void BM_CamiSledRun(benchmark::State& state) {
  Fixture& f = fixture();
  const Model model = compile_model(parse_case(variant_case_yaml(f.spec, f.variants[0]), "bench"));
  for (auto _ : state) benchmark::DoNotOptimize(run_simulation(model).summary);
}
BENCHMARK(BM_CamiSledRun)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
