#pragma once
// Runs a compiled Model from t = 0 to its duration and collects everything a run writes.
#include <atomic>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "io/channels.hpp"
#include "integrate/integrator_settings.hpp"
#include "sim/model.hpp"

namespace seatsim {

enum class RunStatus { completed, failed, interrupted };
const char* to_string(RunStatus s);

struct Progress {
  double t = 0.0, t_end = 0.0;  // simulated time, s
  long steps = 0;
  double wall_s = 0.0;
};

struct RunOptions {
  // Called now and then from the driver (not from inside the right-hand side).
  std::function<void(const Progress&)> on_progress;
  // Set (to the signal number) by a SIGINT/SIGTERM handler; the run then stops cleanly.
  const std::atomic<int>* interrupt = nullptr;
  // The 20 kHz injury record from an evaluation of the whole system at each sample's
  // interpolated state, instead of (Dormand-Prince's default) the per-stage values of its
  // channels interpolated by the method's continuous extension (run.cpp, CrashSystem). For
  // checking the one against the other; the other integrators always evaluate.
  bool evaluate_injury_samples = false;
};

struct RunOutput {
  RunStatus status = RunStatus::completed;
  std::string failure;            // when not completed
  int interrupt_signal = 0;
  ChannelTable channels;
  nlohmann::ordered_json summary;  // summary.json: no wall time, date, host or path
  nlohmann::ordered_json model;    // model.json: static geometry
  nlohmann::ordered_json timing;   // timing.json: wall times
};

RunOutput run_simulation(const Model& model, const RunOptions& options = {});

// The integrator settings of a run of m: the case's method, steps and tolerances, with the
// absorber's and the belts' slide states counted (and their absolute tolerance) only where they
// are states of this problem, and the velocity states' absolute tolerance atol / 10 ms (run.cpp
// says why). run_simulation uses them for the crash.
IntegratorSettings integrator_settings(const Model& m);

// The seated initial position alone, as `seatsim show` prints it: the same procedure as a run
// (settle under gravity, fit the belts), stopped one output interval after t = 0. Returns the
// summary's "settling" and "initial_position" objects (or "failure" when settling failed).
nlohmann::ordered_json find_initial_position(const Model& model);

// Writes channels.csv, summary.json, model.json and timing.json into dir (created if needed),
// each atomically; summary.json last, so its presence means the set is complete.
void write_outputs(const RunOutput& out, const std::filesystem::path& dir);

// The human-readable summary printed at the end of `seatsim run`.
std::string format_summary(const RunOutput& out, const std::string& unit_system);

}  // namespace seatsim
