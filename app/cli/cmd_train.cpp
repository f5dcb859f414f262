// Placeholder until the train command lands.
#include <iostream>

#include "app/cli/commands.hpp"

namespace sfgm::cli {

void add_train_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "(not implemented yet)");
  cmd->callback([] { std::cerr << "sfgm train: not implemented yet\n"; std::exit(2); });
}

}  // namespace sfgm::cli
