// `sfgm validate FILE...`: loads each scenario with every check of core/scenario_io and
// prints "FILE: OK" or one line per problem ("file: location: message").
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/scenario_io.hpp"

namespace sfgm::cli {

namespace {

// Returns whether the file is a valid scenario; reports on stdout either way, so the report
// keeps the order of the files.
bool validate_file(const std::string& file) {
  try {
    load_scenario(file);
  } catch (const FileError& e) {
    for (const ScenarioIssue& issue : e.issues()) std::cout << issue.str() << "\n";
    return false;
  }
  std::cout << escape_control(file) << ": OK\n";  // a file name cannot forge a line
  return true;
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand(
      "validate",
      "Check scenario files (docs/SCENARIO.md): prints 'FILE: OK' for each valid file and one line "
      "'file: location: message' for every problem found; exit code 0 only when all files are valid");
  cmd->add_option("files", *files, "Scenario files (.json); none: every shipped scenario");
  cmd->callback([files] {
    std::vector<std::string> chosen = *files;
    if (chosen.empty()) {
      for (const auto& entry : std::filesystem::directory_iterator(data_dir() / "scenarios"))
        if (entry.path().extension() == ".json") chosen.push_back(entry.path().string());
      std::sort(chosen.begin(), chosen.end());
    }
    bool all_valid = true;
    for (const std::string& file : chosen) all_valid = validate_file(file) && all_valid;
    std::cout.flush();
    if (!all_valid) throw CLI::RuntimeError(1);
  });
}

}  // namespace sfgm::cli
