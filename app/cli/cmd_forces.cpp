// Placeholder until the forces command lands.
#include <iostream>

#include "app/cli/commands.hpp"

namespace sfgm::cli {

void add_forces_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("forces", "(not implemented yet)");
  cmd->callback([] { std::cerr << "sfgm forces: not implemented yet\n"; std::exit(2); });
}

}  // namespace sfgm::cli
