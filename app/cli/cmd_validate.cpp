// Placeholder until the validate command lands.
#include <iostream>

#include "app/cli/commands.hpp"

namespace sfgm::cli {

void add_validate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "(not implemented yet)");
  cmd->callback([] { std::cerr << "sfgm validate: not implemented yet\n"; std::exit(2); });
}

}  // namespace sfgm::cli
