// `seatsim schema`: the case-format reference table (docs/case-format.md holds this text).
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "io/schema.hpp"

namespace seatsim::cli {

void add_schema_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("schema", "Print the case-file reference table (Markdown)");
  cmd->callback([] { fmt::print("{}", schema_markdown()); });
}

}  // namespace seatsim::cli
