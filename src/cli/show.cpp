// `seatsim show CASE`: the fully expanded case, every default filled in, in SI, followed (as YAML
// comments, so the output still parses back to the same case) by the seated initial position the
// run's settling procedure finds and the occupant's segment properties after scaling and overrides.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim::cli {
namespace {

// The position found (summary.json initial_position), one comment line per segment.
void print_initial_position(const nlohmann::ordered_json& j) {
  fmt::print("# Seated initial position found by settling (aircraft axes, summary.json initial_position):\n");
  if (j.contains("failure")) fmt::print("#   settling failed: {}\n", j["failure"].get<std::string>());
  if (!j.contains("initial_position")) return;
  for (const auto& [seg, v] : j["initial_position"].items()) {
    const auto& p = v["position_m"];
    fmt::print("#   {:<12} x {:8.4f} m  y {:8.4f} m  z {:8.4f} m  pitch {:7.2f} deg\n", seg, p[0].get<double>(),
               p[1].get<double>(), p[2].get<double>(), v["pitch_deg"].get<double>());
  }
  if (j.contains("settling") && j["settling"].contains("residual_speed_m_s"))
    fmt::print("#   residual pelvis speed after settling {:.3g} m/s\n", j["settling"]["residual_speed_m_s"].get<double>());
}

// The occupant the run uses, after scaling and the case's overrides (model.json segments / joints).
void print_occupant(const Model& m) {
  fmt::print("# Occupant after scaling and overrides ({}, total mass {:.3f} kg; model.json segments, joints):\n",
             m.occupant.name, total_mass(m.occupant));
  for (int s = 0; s < kNumSegments; ++s) {
    const SegmentProperties& p = m.occupant.segments[static_cast<std::size_t>(s)];
    fmt::print("#   {:<12} mass {:8.4f} kg  inertia [{:.5f}, {:.5f}, {:.5f}] kg m^2\n",
               kSegmentLayout[static_cast<std::size_t>(s)].name, p.mass, p.inertia.x(), p.inertia.y(), p.inertia.z());
  }
  bool header = false;
  for (const Assumption& a : m.assumptions) {
    if (a.key.rfind("occupant.segments.", 0) != 0 && a.key.rfind("occupant.joints_override.", 0) != 0 &&
        a.key.rfind("occupant.surfaces.", 0) != 0)
      continue;
    if (!header) fmt::print("# Overridden built-in properties:\n");
    header = true;
    fmt::print("#   {} = {}\n", a.key, a.value);
  }
}

}  // namespace

void add_show_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("show", "Print the fully expanded case (all defaults, SI units)");
  static std::string case_file;
  static bool no_settle = false;
  cmd->add_option("case", case_file, "Case file (YAML)")->required();
  cmd->add_flag("--no-settle", no_settle, "Do not settle the occupant to print its initial position");
  cmd->callback([] {
    try {
      Case c = load_case(case_file);
      const Model m = compile_model(c);  // the checks across keys, so `show` rejects what `run` would
      omit_standard_test_keys(c);        // so that the expanded case parses back
      fmt::print("{}", expanded_yaml(c));
      if (!no_settle) print_initial_position(find_initial_position(m));
      print_occupant(m);
    } catch (const CaseError& e) {
      fmt::print(stderr, "{}\n", e.what());
      throw CLI::RuntimeError(kExitBadInput);
    }
  });
}

}  // namespace seatsim::cli
