#include <unistd.h>

#include <exception>
#include <iostream>

#include "app/cli/command_failed.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/interrupt.hpp"
#include "app/cli/scenario_arg.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "sfgm: headless QL-SFGM guide-robot simulator (validate, run, forces, bench, train, evaluate, generate, tracks)"};
  app.require_subcommand(1);
  sfgm::cli::add_validate_command(app);
  sfgm::cli::add_run_command(app);
  sfgm::cli::add_forces_command(app);
  sfgm::cli::add_bench_command(app);
  sfgm::cli::add_train_command(app);
  sfgm::cli::add_evaluate_command(app);
  sfgm::cli::add_generate_command(app);
  sfgm::cli::add_tracks_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const sfgm::cli::ScenarioRejected&) {
    return 1;  // its problems are printed
  } catch (const sfgm::cli::Interrupted& e) {
    std::cerr << (isatty(STDERR_FILENO) ? "\n" : "") << "sfgm: " << e.what() << "\n";  // after a progress bar
    return e.exit_code;
  } catch (const sfgm::cli::CommandFailed& e) {
    std::cerr << "sfgm: " << e.what() << "\n";
    return e.exit_code;
  } catch (const std::exception& e) {
    std::cerr << "sfgm: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
