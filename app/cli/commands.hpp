#pragma once
// Each `sfgm` subcommand registers itself on the CLI11 app from its own file.
#include <CLI/CLI.hpp>

namespace sfgm::cli {

void add_validate_command(CLI::App& app);  // cmd_validate.cpp
void add_run_command(CLI::App& app);       // cmd_run.cpp
void add_forces_command(CLI::App& app);    // cmd_forces.cpp
void add_bench_command(CLI::App& app);     // cmd_bench.cpp
void add_train_command(CLI::App& app);     // cmd_train.cpp
void add_evaluate_command(CLI::App& app);  // cmd_evaluate.cpp
void add_generate_command(CLI::App& app);  // cmd_generate.cpp
void add_tracks_command(CLI::App& app);    // cmd_tracks.cpp

}  // namespace sfgm::cli
