// `sfgm generate FAMILY --tier T --count N --seed S --out DIR`: procedurally generated
// scenarios (core/gen/scenario_generator.hpp), written as DIR/<name>.json. Every file is
// loaded back with the full checks before the command reports it. Above the easy tier a draw
// is kept only when fixed mid levels solve it on one of three trials (docs/SCENARIO.md).
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/cli/generate_recorded.hpp"
#include "app/cli/option_range.hpp"
#include "core/base/tier_names.hpp"
#include "core/gen/scenario_generator.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/output_set.hpp"
#include "core/io/scenario_io.hpp"
#include "core/learn/evaluation.hpp"
#include "core/model/parameters.hpp"

namespace sfgm::cli {

namespace {

// "Some method can solve it": fixed mid levels reach the goal with the partner in one of the
// first `trials` trials (the trial seeds an evaluation with --seed 1 would use).
bool solved_by_mid_levels(const Scenario& s, int trials) {
  const Method mid = fixed_levels_method(mid_levels(), "fixed-mid");
  for (int k = 0; k < trials; ++k)
    if (run_trial(s, mid, k, trial_seed(1, s.name, k)).metrics.success) return true;
  return false;
}

}  // namespace

void add_generate_command(CLI::App& app) {
  struct Options {
    std::string family;
    int count = 10;
    std::uint64_t seed = 1;
    std::string out;
    bool overwrite = false;
    std::string tier = "easy";
    int solvable_trials = 3;
    RecordedOptions recorded;
  };
  auto o = std::make_shared<Options>();
  std::string families;
  for (ScenarioFamily f : kAllFamilies) families += (families.empty() ? "" : ", ") + std::string(family_name(f));
  auto* cmd = app.add_subcommand("generate", "Generate valid, reachable scenarios of one family (" + families +
                                                 ", or all) with start-goal distances of 6-25 m, or recorded "
                                                 "episodes from a track file (recorded --tracks FILE)");
  cmd->add_option("family", o->family, "Family: " + families + ", all, or recorded")->required();
  cmd->add_option("--tracks", o->recorded.tracks, "recorded: the track file (copied beside the scenarios)");
  cmd->add_option("--format", o->recorded.format, "recorded: eth-obsmat, trajnet or ucy-vsp");
  cmd->add_option("--frame-rate", o->recorded.frame_rate_hz, "recorded: video frames per second (time = frame / rate)")
      ->check(number_in(0.001, 1000.0));
  cmd->add_option("--homography", o->recorded.homography, "recorded, ucy-vsp: the pixel-to-metre H.txt (copied too)");
  cmd->add_option("--walls", o->recorded.walls, "recorded: obstacles, a JSON list of segments [[[x1, y1], [x2, y2]]]");
  cmd->add_option("--window", o->recorded.window_s, "recorded: seconds of each episode's window and time limit")
      ->check(number_in(5.0, 3600.0));
  cmd->add_option("--count", o->count, "Scenarios per family")->check(whole_in(1, 10000));
  cmd->add_option("--seed", o->seed, "Generator seed (the same seed gives the same files)")->check(seed_value());
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_flag("--overwrite", o->overwrite, "Replace files of the same name that hold other scenarios");
  cmd->add_option("--tier", o->tier,
                  "Difficulty: easy (the families as they always were), medium, hard or stress (docs/SCENARIO.md)")
      ->check(CLI::IsMember(std::vector<std::string>(kTierNames.begin(), kTierNames.end())));
  cmd->add_option("--solvable-trials", o->solvable_trials,
                  "Above easy: keep a draw only if fixed mid levels succeed in one of this many trials (0: no check)")
      ->check(whole_in(0, 100));
  cmd->callback([o] {
    std::vector<ScenarioFamily> chosen;
    if (o->family == "recorded") {
      prepare_output_directory(o->out);
      generate_recorded_files(o->recorded, o->count, o->seed, o->out, o->overwrite);
      return;
    }
    if (o->family == "all") {
      chosen.assign(std::begin(kAllFamilies), std::end(kAllFamilies));
    } else if (const auto f = family_from_name(o->family)) {
      chosen.push_back(*f);
    } else {
      std::cerr << "sfgm generate: unknown family \"" << o->family << "\"\n";
      throw CLI::RuntimeError(2);
    }
    prepare_output_directory(o->out);
    // Everything is made and compared before anything is written: a file of the same name
    // that holds something else (a scenario edited since, another seed's) is never replaced
    // without --overwrite.
    std::vector<std::pair<std::filesystem::path, std::string>> files;
    const Tier tier = *tier_from_name(o->tier);
    GeneratorLimits limits;
    if (tier != Tier::easy && o->solvable_trials > 0)
      limits.solvable = [trials = o->solvable_trials](const Scenario& s) { return solved_by_mid_levels(s, trials); };
    for (ScenarioFamily f : chosen)
      for (const Scenario& s : generate_family(f, o->count, o->seed, limits, tier))
        files.emplace_back(std::filesystem::path(o->out) / (s.name + ".json"), scenario_text(s));
    std::vector<std::string> differing;
    for (const auto& [file, text] : files)
      if (holds_other(file, text)) differing.push_back(file.string());
    if (!differing.empty() && !o->overwrite)
      throw FileError(differing.front(), "exists and holds another scenario than this command makes (" +
                                             std::to_string(differing.size()) +
                                             " such files in all); nothing was written: give --overwrite to "
                                             "replace them, or another --out");
    // One output set (core/io/output_set.hpp): a kill leaves the old files or all the new ones.
    std::vector<std::filesystem::path> targets;
    for (const auto& file_text : files) targets.push_back(file_text.first);
    if (!targets.empty()) {
      OutputFiles set(targets);
      for (const auto& [file, text] : files) set.write(file, text);
      set.commit();
    }
    for (const auto& file_text : files) {
      load_scenario(file_text.first);  // throws on anything the loader would refuse
      std::cout << file_text.first.string() << "\n";
    }
  });
}

}  // namespace sfgm::cli
