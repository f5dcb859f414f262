// Placeholder until the run command lands.
#include <iostream>

#include "app/cli/commands.hpp"

namespace sfgm::cli {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "(not implemented yet)");
  cmd->callback([] { std::cerr << "sfgm run: not implemented yet\n"; std::exit(2); });
}

}  // namespace sfgm::cli
