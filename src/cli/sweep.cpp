// `seatsim sweep SWEEP.yaml [-j N] [-o DIR] [--resume] [--keep-runs] [--mpi] [--quiet]`
// Runs every variant of a sweep file (src/sweep, docs/sweep.md) and writes DIR/sweep.csv,
// DIR/sweep.json and DIR/sweep_report.html, rebuilt from the per-run rows DIR/rows/NNNNN.json.
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "cli/commands.hpp"
#include "cli/plugins.hpp"
#include "sweep/sweep_result.hpp"
#include "sweep/sweep_run.hpp"
#include "sweep/sweep_spec.hpp"

namespace seatsim::cli {
namespace {

std::atomic<int> g_sweep_signal{0};
extern "C" void on_sweep_signal(int sig) { g_sweep_signal.store(sig); }

struct SweepArgs {
  std::string file, out_dir;
  std::size_t jobs = 0;
  bool resume = false, keep_runs = false, mpi = false, quiet = false;
};

[[noreturn]] void bad_input(const std::string& msg) {
  fmt::print(stderr, "{}\n", msg);
  throw CLI::RuntimeError(kExitBadInput);
}

// A list or grid value that the case refuses is the sweep file's mistake: say so at the
// parameter, before any run starts. (Sampled values are checked run by run and recorded.)
void check_listed_values(const SweepSpec& spec, const std::vector<SweepVariant>& variants) {
  if (spec.design != SweepDesign::grid && spec.design != SweepDesign::list) return;
  for (const auto& v : variants) {
    try {
      parse_case(variant_case_yaml(spec, v), spec.file);
    } catch (const CaseError& e) {
      for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
        const auto& p = spec.parameters[k];
        const std::string field_path =
            p.target.component >= 0 ? p.target.path.substr(0, p.target.path.rfind('.')) : p.target.path;
        if (e.key_path().rfind(field_path, 0) == 0) {
          const std::string w = e.what();
          const auto at = w.find(e.key_path() + ": ");
          throw SweepError(spec.file, p.mark, fmt::format("parameters[{}]", k),
                           fmt::format("run {} with {} = {}: {}", v.index, p.target.path, v.values[k].text,
                                       at == std::string::npos ? w : w.substr(at + e.key_path().size() + 2)));
        }
      }
      throw SweepError(spec.file, {}, "", fmt::format("run {}: {}", v.index, e.what()));
    } catch (const std::invalid_argument& e) {
      throw SweepError(spec.file, {}, "", fmt::format("run {}: {}", v.index, e.what()));
    }
  }
}

// DIR/sweep.json of an earlier sweep, or nothing.
std::optional<std::string> earlier_fingerprint(const std::filesystem::path& dir) {
  std::ifstream in(dir / "sweep.json");
  if (!in) return std::nullopt;
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("fingerprint") || !j["fingerprint"].is_string()) return std::nullopt;
  return j["fingerprint"].get<std::string>();
}

void run_sweep_command(const SweepArgs& a) {
  std::optional<MpiPlugin> mpi;  // OpenMPI loaded only here (cli/plugins.hpp)
  if (a.mpi) mpi.emplace();
  const bool root = !mpi || mpi->rank() == 0;

  SweepSpec spec;
  std::vector<SweepVariant> variants;
  try {
    spec = load_sweep_spec(a.file);
    variants = expand_design(spec);
    check_listed_values(spec, variants);
  } catch (const CaseError& e) {
    if (root) fmt::print(stderr, "{}\n", e.what());
    throw CLI::RuntimeError(kExitBadInput);
  }
  const std::filesystem::path dir = a.out_dir.empty() ? std::filesystem::path("out") / spec.name : std::filesystem::path(a.out_dir);
  const std::string fingerprint = fmt::format("{:016x}", sweep_fingerprint(spec));

  // Rank 0 decides what is left to run; the other ranks are told by the hand-out.
  std::vector<std::size_t> todo;
  bool refuse = false;
  std::string refusal;
  if (root) {
    try {
      const auto earlier = earlier_fingerprint(dir);
      const bool has_rows = std::filesystem::is_directory(dir / "rows") && !std::filesystem::is_empty(dir / "rows");
      if (has_rows && !a.resume) {
        refuse = true;
        refusal = fmt::format("seatsim sweep: {} holds runs of an earlier sweep; continue it with --resume or choose another -o", dir.string());
      } else if (a.resume && earlier && *earlier != fingerprint) {
        refuse = true;
        refusal = fmt::format("seatsim sweep: --resume: {} holds a sweep of another sweep file or base case "
                              "(fingerprint {}, this one {}); choose another -o", dir.string(), *earlier, fingerprint);
      }
      if (!refuse) {
        std::filesystem::create_directories(dir / "rows");
        for (std::size_t i = 0; i < spec.runs; ++i)
          if (!std::filesystem::exists(row_path(dir, i))) todo.push_back(i);
        write_sweep_outputs(spec, dir, "running");
      }
    } catch (const std::exception& e) {  // e.g. the folder cannot be created: every rank must hear of it
      refuse = true;
      refusal = fmt::format("seatsim sweep: {}: {}", dir.string(), e.what());
    }
  }
  if (mpi && mpi->any(refuse)) refuse = true;
  if (refuse) {
    if (root) bad_input(refusal);
    throw CLI::RuntimeError(kExitBadInput);
  }

  std::signal(SIGINT, on_sweep_signal);
  std::signal(SIGTERM, on_sweep_signal);
  PoolOptions opt;
  opt.jobs = a.jobs ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  opt.variant.keep_run = a.keep_runs;
  opt.variant.sweep_dir = dir;
  opt.variant.interrupt = &g_sweep_signal;
  std::size_t done = spec.runs - todo.size();
  if (root && !a.quiet) {
    fmt::print(stderr, "sweep {}: {} runs, {} to do{}\n", spec.name, spec.runs, todo.size(),
               mpi && mpi->size() > 1 ? fmt::format(", {} MPI workers", mpi->size() - 1) : fmt::format(", {} threads", opt.jobs));
    opt.on_row = [&](const SweepRow& r) {
      ++done;
      fmt::print(stderr, "[{}/{}] run {} {}{}\n", done, spec.runs, r.index, r.status, r.message.empty() ? "" : ": " + r.message);
    };
  }
  try {
    if (mpi && mpi->size() > 1) mpi->run_variants(spec, variants, todo, opt);
    else if (root) run_variants_threaded(spec, variants, todo, opt);
  } catch (const std::exception& e) {
    fmt::print(stderr, "seatsim sweep: {}\n", e.what());
    // The other ranks wait for rank 0: end them all rather than leave the job hanging.
    if (mpi && mpi->size() > 1) mpi->abort(kExitInternal);
    throw CLI::RuntimeError(kExitInternal);
  }
  if (!root) return;

  const int sig = g_sweep_signal.load();
  try {
    write_sweep_outputs(spec, dir, sig ? "interrupted" : "completed");
  } catch (const std::exception& e) {
    fmt::print(stderr, "seatsim sweep: cannot write the sweep outputs: {}\n", e.what());
    throw CLI::RuntimeError(kExitInternal);
  }
  const auto rows = read_rows(dir, spec.runs);
  std::size_t completed = 0;
  for (const auto& r : rows) completed += r.status == "completed" ? 1 : 0;
  fmt::print("sweep {}: {} of {} runs finished ({} completed, {} failed or refused)\n", spec.name, rows.size(), spec.runs,
             completed, rows.size() - completed);
  fmt::print("  outputs in {} (sweep.csv, sweep.json, sweep_report.html)\n", dir.string());
  if (sig) {
    fmt::print(stderr, "seatsim sweep: interrupted; sweep.csv marks the runs not run; continue with --resume\n");
    throw CLI::RuntimeError(128 + sig);
  }
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Run a parameter sweep or Monte Carlo study (threads, or MPI with --mpi)");
  static SweepArgs args;
  cmd->add_option("sweep", args.file, "Sweep file (YAML): base case and parameters")->required();
  cmd->add_option("-j,--jobs", args.jobs, "Runs at once (default: all cores)")->check(CLI::PositiveNumber);
  cmd->add_option("-o,--output", args.out_dir, "Output folder (default out/<sweep name>/)");
  cmd->add_flag("--resume", args.resume, "Continue an interrupted sweep in the output folder, skipping finished runs");
  cmd->add_flag("--keep-runs", args.keep_runs, "Also write each run's own folder DIR/runs/NNNNN/");
  cmd->add_flag("--mpi", args.mpi, "Distribute the runs over MPI ranks (mpirun -np K seatsim sweep ... --mpi)");
  cmd->add_flag("-q,--quiet", args.quiet, "Print only the final line");
  cmd->callback([] { run_sweep_command(args); });
}

}  // namespace seatsim::cli
