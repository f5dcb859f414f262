// Placeholder until the bench command lands.
#include <iostream>

#include "app/cli/commands.hpp"

namespace sfgm::cli {

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "(not implemented yet)");
  cmd->callback([] { std::cerr << "sfgm bench: not implemented yet\n"; std::exit(2); });
}

}  // namespace sfgm::cli
