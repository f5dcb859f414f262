// Placeholder until the evaluate command lands.
#include <iostream>

#include "app/cli/commands.hpp"

namespace sfgm::cli {

void add_evaluate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate", "(not implemented yet)");
  cmd->callback([] { std::cerr << "sfgm evaluate: not implemented yet\n"; std::exit(2); });
}

}  // namespace sfgm::cli
