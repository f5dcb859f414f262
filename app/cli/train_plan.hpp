#pragma once
// What one `sfgm train` run will do, complete before any tuning or episode: every option
// checked, every file loaded (the scenarios, the --validate-on scenarios, the policy to
// resume, --tuned-baseline-from) and every output checked usable. A mistake anywhere is a
// thrown error naming the option or the file, found in a second, not after the tuning.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/train_options.hpp"
#include "core/learn/policy.hpp"
#include "core/learn/trainer.hpp"
#include "core/learn/tuning.hpp"

namespace sfgm::cli {

struct TrainingPlan {
  std::vector<Scenario> scenarios;     // the files, then the generated curriculum (fresh runs)
  TrainingConfig config;               // a fresh run's settings (--fallback tuned: levels set after tuning)
  std::optional<Trainer> resumed;      // --resume of an existing --out: the run continued
  std::optional<TunedLevels> tuned;    // from --tuned-baseline-from, or the resumed policy's
  std::optional<TuningConfig> tuning;  // a fresh run's baseline search (its cancel flag unset)
  std::optional<ValidationConfig> validation;
};

// The files of the set `sfgm train --out P` writes: P, P.curve.csv, P.curve.svg, P.validation.csv.
std::vector<std::filesystem::path> training_output_files(const std::string& out);

// The plan of the single-seed run `o` (o.seeds empty). Throws std::runtime_error naming a
// bad option, FileError naming a bad file or output, ScenarioRejected for a refused scenario.
TrainingPlan plan_training(const TrainOptions& o);

// For --seeds: the same checks as plan_training, for every seed's --out, without loading a
// policy or generating a curriculum (each seed's own run plans that again).
void check_seed_plan(const TrainOptions& o, const std::vector<unsigned long long>& seeds);

}  // namespace sfgm::cli
