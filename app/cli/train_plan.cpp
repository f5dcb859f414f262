#include "app/cli/train_plan.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "app/cli/scenario_arg.hpp"
#include "app/cli/train_seeds.hpp"
#include "core/base/file_error.hpp"
#include "core/base/seed.hpp"
#include "core/gen/curriculum.hpp"
#include "core/io/output_path.hpp"
#include "core/io/output_set.hpp"
#include "core/io/policy_io.hpp"

namespace sfgm::cli {
namespace {

// Files as given; a folder stands for its *.json files in name order.
std::vector<std::string> scenario_files_of(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    if (!std::filesystem::is_directory(a)) {
      out.push_back(a);
      continue;
    }
    std::vector<std::string> inside;
    for (const auto& e : std::filesystem::directory_iterator(a))
      if (e.is_regular_file() && e.path().extension() == ".json") inside.push_back(e.path().string());
    std::sort(inside.begin(), inside.end());
    if (inside.empty()) throw std::runtime_error(a + ": no .json scenario in this folder");
    out.insert(out.end(), inside.begin(), inside.end());
  }
  return out;
}

std::vector<Scenario> load_scenarios(const std::vector<std::string>& args) {
  std::vector<Scenario> scenarios;
  for (const std::string& f : scenario_files_of(args)) scenarios.push_back(load_scenario_or_exit(f));
  return scenarios;
}

// The scenario order: --order, else sample with --generate (a fresh draw every episode).
std::string order_of(const TrainOptions& o) {
  const std::string order = o.order_given || o.generate.empty() ? o.order : "sample";
  if (order != "cycle" && order != "sample") throw std::runtime_error("--order must be cycle or sample");
  return order;
}

// The learner's settings from the options; every named choice checked.
TrainingConfig training_config(const TrainOptions& o) {
  TrainingConfig config;
  const auto layout = layout_from_name(o.layout);
  if (!layout) throw std::runtime_error("--layout must be per-parameter or joint, not '" + o.layout + "'");
  config.q.layout = *layout;
  config.q.epsilon_decay = o.epsilon_decay;
  config.q.epsilon_min = o.epsilon_min;
  config.q.learning_rate = o.learning_rate;
  config.q.discount = o.discount;
  config.q.sample_average_start = o.sample_average_start;
  config.q.trusted_updates = o.trusted_updates;
  config.q.correction_margin = o.correction_margin;
  std::string bad;
  const std::optional<StateExtras> extras = parse_state_extras(o.state_extras, &bad);
  if (!extras)
    throw std::runtime_error("--state-extras: unknown state feature '" + bad + "' (passage-width, turn-ahead)");
  config.q.state_extras = *extras;
  if (o.fallback != "mid" && o.fallback != "tuned") throw std::runtime_error("--fallback must be mid or tuned");
  if (o.fallback == "tuned" && config.q.layout == ActionLayout::joint)
    throw std::runtime_error("--fallback tuned needs the per-parameter layout (a joint action sets all 12 alike)");
  config.order = order_of(o) == "sample" ? ScenarioOrder::sample : ScenarioOrder::cycle;
  config.hold_while_state_unchanged = !o.decide_every_step;
  if (o.reward != "guide" && o.reward != "paper") throw std::runtime_error("--reward must be guide or paper");
  config.guide_reward = o.reward == "guide";
  config.turn_weight = o.turn_weight;
  config.turn_credit.weight = o.turn_credit;
  config.turn_credit.horizon_s = o.turn_credit_horizon_s;
  config.heading_step_weight = o.heading_weight;
  config.parameter_blend_time_s = o.blend_time_s;
  return config;
}

// The baseline search of a fresh run (checked even when it is not run: a typo is a typo).
TuningConfig tuning_config(const TrainOptions& o) {
  TuningConfig tc;
  const auto method = tuning_method_from_name(o.tune_method);
  if (!method)
    throw std::runtime_error("--tune-method must be cmaes, sga or random-local, not '" + o.tune_method + "'");
  tc.method = *method;
  tc.budget = o.tune_budget;
  tc.episodes_per_scenario = o.tune_episodes;
  tc.max_episodes_per_candidate = o.tune_max_episodes;
  tc.heading_weight = o.tune_heading_weight;
  tc.random_candidates = o.tune_candidates;
  tc.local_rounds = o.tune_rounds;
  tc.seed = mix_seed(o.seed, 0x62617365ULL);
  tc.threads = o.threads;
  return tc;
}

std::optional<ValidationConfig> validation_plan(const TrainOptions& o) {
  if (o.validate_on.empty()) return std::nullopt;
  ValidationConfig v;
  v.scenarios = load_scenarios(o.validate_on);
  v.every_episodes = o.validate_every;
  v.trials_per_scenario = o.validate_trials;
  return v;
}

std::optional<TunedLevels> tuned_baseline_from(const TrainOptions& o) {
  if (o.tuned_baseline_from.empty()) return std::nullopt;
  std::optional<TunedLevels> tuned = load_policy(o.tuned_baseline_from).tuned_baseline;
  if (!tuned) throw FileError(o.tuned_baseline_from, "holds no tuned baseline");
  return tuned;
}

[[noreturn]] void throw_no_tuned_baseline() {
  throw std::runtime_error("--fallback tuned needs the tuned baseline: drop --no-tune-baseline");
}

// Every file of the set at `out` can be written, and none of them is an input.
void check_outputs(const TrainOptions& o, const std::string& out) {
  std::vector<std::string> inputs = o.scenarios;
  inputs.insert(inputs.end(), o.validate_on.begin(), o.validate_on.end());
  for (const std::filesystem::path& file : training_output_files(out)) check_output_path(file.string(), inputs);
}

// The options that only make sense together, before anything is loaded.
void check_combinations(const TrainOptions& o) {
  if (o.out.empty()) throw std::runtime_error("--out POLICY is required");
  if (o.fallback == "tuned" && !o.resume && !o.tune_baseline && o.tuned_baseline_from.empty())
    throw_no_tuned_baseline();
  if (!o.generate.empty()) parse_families(o.generate);  // throws naming an unknown family
}

std::vector<Scenario> training_scenarios(const TrainOptions& o) {
  std::vector<Scenario> scenarios = load_scenarios(o.scenarios);
  if (!o.generate.empty()) {
    CurriculumSpec spec;
    spec.families = parse_families(o.generate);
    spec.per_family = o.per_family;
    spec.seed = o.generate_seed_given ? o.generate_seed : curriculum_seed(o.seed);
    if (!o.quiet)
      std::cerr << "generating " << spec.per_family << " scenarios per family (" << o.generate << ", generator seed "
                << spec.seed << ") ...\n";
    std::vector<Scenario> generated = curriculum_scenarios(spec);
    scenarios.insert(scenarios.end(), std::make_move_iterator(generated.begin()),
                     std::make_move_iterator(generated.end()));
  }
  if (scenarios.empty()) throw std::runtime_error("no training scenario: give files, a folder or --generate");
  return scenarios;
}

// --resume of an existing policy: the run it continues, refused when the options contradict it.
void plan_resume(const TrainOptions& o, std::vector<Scenario> scenarios, TrainingPlan& plan) {
  Policy policy = load_policy(o.out);
  if (o.seed_given && o.seed != policy.seed)
    throw FileError(o.out, "trained with seed " + std::to_string(policy.seed) + ", --seed " + std::to_string(o.seed) +
                               " given: resume continues the same run");
  if (o.layout_given && policy.config.q.layout != plan.config.q.layout)
    throw FileError(o.out, "trained with layout " + std::string(layout_name(policy.config.q.layout)) + ", --layout " +
                               o.layout + " given");
  if (!o.state_extras.empty() && policy.config.q.state_extras != plan.config.q.state_extras)
    throw FileError(o.out, "trained with state extras '" + state_extras_text(policy.config.q.state_extras) +
                               "', --state-extras " + o.state_extras + " given");
  plan.tuned = policy.tuned_baseline;
  plan.resumed.emplace(resume_trainer(std::move(policy), std::move(scenarios), o.out));
}

}  // namespace

std::vector<std::filesystem::path> training_output_files(const std::string& out) {
  return {out, out + ".curve.csv", out + ".curve.svg", out + ".validation.csv"};
}

TrainingPlan plan_training(const TrainOptions& o) {
  check_combinations(o);
  TrainingPlan plan;
  plan.config = training_config(o);
  const TuningConfig tuning = tuning_config(o);
  check_outputs(o, o.out);
  recover_output_files(o.out);  // a set a killed run had committed but not yet published
  plan.validation = validation_plan(o);
  std::vector<Scenario> scenarios = training_scenarios(o);
  if (o.resume && std::filesystem::exists(o.out)) {
    plan_resume(o, std::move(scenarios), plan);
    return plan;
  }
  plan.scenarios = std::move(scenarios);
  plan.tuned = tuned_baseline_from(o);
  if (!plan.tuned && o.tune_baseline) plan.tuning = tuning;
  if (o.fallback == "tuned" && !plan.tuned && !plan.tuning) throw_no_tuned_baseline();
  return plan;
}

void check_seed_plan(const TrainOptions& o, const std::vector<unsigned long long>& seeds) {
  check_combinations(o);
  training_config(o);
  tuning_config(o);
  for (unsigned long long seed : seeds) check_outputs(o, seed_output(o.out, seed));
  validation_plan(o);
  load_scenarios(o.scenarios);
  if (o.scenarios.empty() && o.generate.empty())
    throw std::runtime_error("no training scenario: give files, a folder or --generate");
  tuned_baseline_from(o);
}

}  // namespace sfgm::cli
