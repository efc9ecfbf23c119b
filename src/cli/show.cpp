// `seatsim show CASE`: the fully expanded case, every default filled in, in SI.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "io/case.hpp"
#include "sim/compile_case.hpp"

namespace seatsim::cli {

void add_show_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("show", "Print the fully expanded case (all defaults, SI units)");
  static std::string case_file;
  cmd->add_option("case", case_file, "Case file (YAML)")->required();
  cmd->callback([] {
    try {
      const Case c = load_case(case_file);
      (void)compile_model(c);  // the checks across keys, so `show` rejects what `run` would
      fmt::print("{}", expanded_yaml(c));
    } catch (const CaseError& e) {
      fmt::print(stderr, "{}\n", e.what());
      throw CLI::RuntimeError(kExitBadInput);
    }
  });
}

}  // namespace seatsim::cli
