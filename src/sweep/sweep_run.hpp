#pragma once
// Running the variants of a sweep: one variant is one run of the same engine as `seatsim run`
// (parse_case -> compile_model -> run_simulation), and a pool of std::jthread workers takes
// variants in index order. Each finished run's row goes to rows/NNNNN.json at once, so the
// result does not depend on which thread ran what, and an interrupted sweep can resume.
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "sweep/sweep_row.hpp"
#include "sweep/sweep_spec.hpp"

namespace seatsim {

struct VariantOptions {
  bool keep_run = false;                 // write the run's own folder runs/NNNNN/ (run outputs + case.yaml)
  std::filesystem::path sweep_dir;       // where runs/ goes
  const std::atomic<int>* interrupt = nullptr;  // set by SIGINT/SIGTERM
};

// One variant. A refused case (CaseError) gives status "error", a simulation that stops gives
// "failed", each with its message; no exception escapes for either. Returns nothing when the
// run was interrupted (it is then not finished and a resume runs it again).
std::optional<SweepRow> run_variant(const SweepSpec& spec, const SweepVariant& v, const VariantOptions& options);

// Pass/fail of one run's summary under `rule`, as result columns check.<criterion>.status,
// check.<criterion>.margin_1 and check.overall.
void add_check_columns(const nlohmann::ordered_json& summary, const std::string& rule,
                       std::map<std::string, nlohmann::json>& results);

struct PoolOptions {
  std::size_t jobs = 1;
  VariantOptions variant;
  // Called (serialised) after each finished row is on disk, e.g. for progress.
  std::function<void(const SweepRow&)> on_row;
};

// Runs variants[i] for every i in `todo` on `jobs` threads, writing each row to sweep_dir/rows.
// Stops taking new variants once *interrupt is set. Rethrows the first I/O error of a worker.
void run_variants_threaded(const SweepSpec& spec, const std::vector<SweepVariant>& variants,
                           const std::vector<std::size_t>& todo, const PoolOptions& options);

}  // namespace seatsim
