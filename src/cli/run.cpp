// `seatsim run CASE.yaml [-o DIR] [--quiet] [--plots png]`
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>

#include "cli/commands.hpp"
#include "io/case.hpp"
#include "cli/plugins.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim::cli {
namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

void print_progress(const Progress& p) {
  const int width = 30;
  const double f = p.t_end > 0 ? p.t / p.t_end : 1.0;
  const int filled = static_cast<int>(f * width + 0.5);
  fmt::print(stderr, "\r[{:<{}}] t = {:.4f} / {:.4f} s  {} steps  {:.2f} s wall", std::string(static_cast<std::size_t>(filled), '#'),
             width, p.t, p.t_end, p.steps, p.wall_s);
  std::fflush(stderr);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Simulate a case and write channels.csv, summary.json, model.json");
  static std::string case_file, out_dir;
  static bool quiet = false;
  static std::string plots;
  cmd->add_option("case", case_file, "Case file (YAML)")->required();
  cmd->add_option("-o,--output", out_dir, "Output folder (default out/<case name>/)");
  cmd->add_flag("-q,--quiet", quiet, "Print nothing but the final summary");
  cmd->add_option("--plots", plots, "Also write the main plots as image files into DIR/plots/ (png)")
      ->check(CLI::IsMember({"png"}));
  cmd->callback([] {
    Model model;
    try {
      model = compile_model(load_case(case_file));
    } catch (const CaseError& e) {
      fmt::print(stderr, "{}\n", e.what());
      throw CLI::RuntimeError(kExitBadInput);
    }
    const std::filesystem::path dir = out_dir.empty() ? std::filesystem::path("out") / model.name : std::filesystem::path(out_dir);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    // From here on SIGINT/SIGTERM stop the run cleanly (partial outputs marked interrupted).
    if (!quiet) fmt::print(stderr, "seatsim: running {} ({} s) into {}\n", model.name, model.sim.duration, dir.string());
    RunOptions opt;
    opt.interrupt = &g_signal;
    const bool show_progress = !quiet && ::isatty(STDERR_FILENO) && ::isatty(STDOUT_FILENO);
    if (show_progress) opt.on_progress = print_progress;
    const RunOutput out = run_simulation(model, opt);
    if (show_progress) fmt::print(stderr, "\n");
    try {
      write_outputs(out, dir);
      if (plots == "png") write_png_plots_plugin(dir);  // from the files just written, as `seatsim report`
    } catch (const std::exception& e) {
      fmt::print(stderr, "seatsim: cannot write outputs: {}\n", e.what());
      throw CLI::RuntimeError(kExitInternal);
    }
    fmt::print("{}", format_summary(out, model.sim.output_units));
    fmt::print("  outputs in {}{}\n", dir.string(), plots == "png" ? " (PNG plots in plots/)" : "");
    if (out.status == RunStatus::failed) throw CLI::RuntimeError(kExitFailed);
    if (out.status == RunStatus::interrupted) throw CLI::RuntimeError(128 + out.interrupt_signal);
  });
}

}  // namespace seatsim::cli
