// `seatsim compare SIM_DIR TEST [--cfc default|none|N] [--map SIM=TEST,...] [--t0 S]`: rates a
// run's channels against measured ones (ISO/TS 18571 plus peak errors), writes
// SIM_DIR/compare.json and prints a table. Thin wrapper: the logic is in src/compare/.
#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "compare/compare_channels.hpp"
#include "compare/read_signals.hpp"
#include "io/atomic_file.hpp"

namespace seatsim {

namespace {

[[noreturn]] void bad_input(const std::string& msg) {
  fmt::print(stderr, "seatsim compare: {}\n", msg);
  throw CLI::RuntimeError(cli::kExitBadInput);
}

CompareOptions parse_options(const std::string& cfc, const std::vector<std::string>& maps, double t0) {
  CompareOptions o;
  o.test_t0 = t0;
  if (cfc == "default") {
    o.cfc = CompareOptions::Cfc::by_channel;
  } else if (cfc == "none") {
    o.cfc = CompareOptions::Cfc::none;
  } else {
    double v = 0;
    const auto [p, ec] = std::from_chars(cfc.data(), cfc.data() + cfc.size(), v);
    if (ec != std::errc() || p != cfc.data() + cfc.size() || !(v > 0))
      bad_input(fmt::format("--cfc '{}': expected default, none or a channel frequency class in Hz (e.g. 60)", cfc));
    o.cfc = CompareOptions::Cfc::fixed;
    o.cfc_value = v;
  }
  for (const std::string& m : maps) {
    const auto eq = m.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == m.size())
      bad_input(fmt::format("--map '{}': expected SIM=TEST (run channel name without unit = test channel name)", m));
    o.map[m.substr(0, eq)] = m.substr(eq + 1);
  }
  return o;
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare", "Rate a run against test data (ISO/TS 18571, peak errors); writes compare.json");
  static std::string sim_dir, test_path, cfc = "default";
  static std::vector<std::string> maps;
  static double t0 = 0.0;
  cmd->add_option("SIM_DIR", sim_dir, "output folder of `seatsim run` (its channels.csv)")->required();
  cmd->add_option("TEST", test_path, "measured channels: CSV (time_s or time_ms, names ending in units) or an ISO-MME folder")
      ->required();
  cmd->add_option("--cfc", cfc, "SAE J211 filter of both curves: default (per channel), none, or a CFC in Hz");
  cmd->add_option("--map", maps, "SIM=TEST pairs for channels not of the same name")->delimiter(',');
  cmd->add_option("--t0", t0, "time in the test file that is the run's t = 0, s (default 0)");
  cmd->callback([] {
    const CompareOptions opt = parse_options(cfc, maps, t0);
    const std::filesystem::path channels = std::filesystem::path(sim_dir) / "channels.csv";
    if (!std::filesystem::is_regular_file(channels))
      bad_input(fmt::format("{}: no channels.csv (expected the output folder of `seatsim run`)", sim_dir));
    CompareResult r;
    try {
      const std::vector<Signal> sim = read_signals(channels), test = read_signals(test_path);
      r = compare_signals(sim, test, opt);
    } catch (const SignalReadError& e) {
      bad_input(e.what());
    } catch (const std::invalid_argument& e) {
      bad_input(e.what());
    }
    const nlohmann::json j = to_json(r, opt);
    const std::filesystem::path out = std::filesystem::path(sim_dir) / "compare.json";
    write_file_atomic(out, j.dump(2) + "\n");
    fmt::print("{:<22} {:<22} {:>6} {:>8} {:>6} {:>6} {:>6} {:>7} {:<9} {:>9} {:>10}\n", "run channel", "test channel",
               "CFC", "corridor", "phase", "magn.", "slope", "overall", "grade", "peak err", "t_peak err");
    for (const ChannelComparison& c : r.channels)
      fmt::print("{:<22} {:<22} {:>6} {:>8.3f} {:>6.3f} {:>6.3f} {:>6.3f} {:>7.3f} {:<9} {:>8.1f}% {:>8.1f}ms\n", c.sim,
                 c.test, c.cfc ? fmt::format("{:.0f}", *c.cfc) : std::string("none"), c.rating.corridor, c.rating.phase,
                 c.rating.magnitude, c.rating.slope, c.rating.overall, iso18571_grade(c.rating.overall),
                 100 * c.peak_error, 1e3 * c.peak_time_error);
    for (const std::string& n : r.notes) fmt::print("note: {}\n", n);
    fmt::print("written {}\n", out.string());
  });
}

}  // namespace seatsim
