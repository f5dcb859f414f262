// `sfgm train SCENARIO... --episodes N --seed S --out POLICY [--resume] [--checkpoint-every K]`:
// Q-learning of the SFGM parameters (docs/LEARNING.md). Writes the policy, the learning
// curve (POLICY.curve.csv / .svg) and, on a fresh run, tunes the fixed-parameter baseline.
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/option_range.hpp"
#include "app/cli/train_options.hpp"

namespace sfgm::cli {

namespace {

// What to train on, for how long, where the policy goes, and the learner's settings.
void add_learning_options(CLI::App* cmd, const std::shared_ptr<TrainOptions>& o) {
  cmd->add_option("scenarios", o->scenarios, "Training scenario JSON files or folders of them")
      ->check(CLI::ExistingPath);
  cmd->add_option("--generate", o->generate,
                  "Also train on generated families, e.g. corridor,doorway,plaza,counterflow,paper (paper = indoor, "
                  "outdoor, narrow); one scenario drawn per episode");
  cmd->add_option("--per-family", o->per_family, "Generated scenarios per family (20)")->check(whole_in(1, 10000));
  cmd->add_option_function<std::uint64_t>(
         "--generate-seed", [o](std::uint64_t s) { o->generate_seed = s, o->generate_seed_given = true; },
         "Generator seed (default: derived from --seed, never the validation set's)")
      ->check(seed_value());
  cmd->add_option("--episodes", o->episodes, "Total training episodes (Table II: 2000)")->check(whole_in(1, 100000000));
  cmd->add_option_function<std::uint64_t>(
         "--seed", [o](std::uint64_t s) { o->seed = s, o->seed_given = true; }, "Training seed (default 1)")
      ->check(seed_value());
  cmd->add_option("--out", o->out, "Policy file to write (and to continue with --resume)")->required();
  cmd->add_option("--seeds", o->seeds,
                  "Independent trainings, e.g. 1-8 or 1,3,5: one process per seed on all cores, each writing "
                  "--out with .seedS before .policy (the same files as that seed's own run)")
      ->check(CLI::Validator(
          [](const std::string& list) { return list.empty() ? std::string("an empty list: give seeds like 1-8") : ""; },
          "SEEDS"));
  cmd->add_option("--jobs", o->jobs, "With --seeds: trainings at a time (default: one per core)")
      ->check(whole_in(1, 256));
  cmd->add_flag("--resume", o->resume, "Continue the checkpoint at --out up to --episodes in total");
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "Save the policy every K episodes (0: only at the end)")
      ->check(whole_in(0, 100000000));
  cmd->add_option_function<std::string>(
      "--layout", [o](const std::string& s) { o->layout = s, o->layout_given = true; },
      "per-parameter (12 tables, default) or joint (one table, 25 actions scale all 12)");
  cmd->add_option_function<std::string>(
      "--order", [o](const std::string& s) { o->order = s, o->order_given = true; },
      "Scenario order: cycle (default) or sample (default with --generate)");
  cmd->add_option("--epsilon-decay", o->epsilon_decay, "Per-episode epsilon factor (default 0.998)")
      ->check(number_in(1e-9, 1.0));
  cmd->add_option("--epsilon-min", o->epsilon_min, "Epsilon floor (default 0.01)")->check(number_in(0.0, 1.0));
  cmd->add_option("--learning-rate", o->learning_rate, "eta (Table II: 0.1)")->check(number_in(1e-9, 1.0));
  cmd->add_option("--discount", o->discount, "gamma (Table II: 0.7)")->check(number_in(0.0, 1.0));
  cmd->add_flag("!--constant-learning-rate", o->sample_average_start,
                "eta from an entry's first update (default: eta_n = max(eta, 1/n), its first updates average)");
  cmd->add_option("--trusted-updates", o->trusted_updates,
                  "The trained policy plays only actions updated at least N times in a state, else the mid level (8)")
      ->check(whole_in(1, 255));
  cmd->add_option("--fallback", o->fallback,
                  "What the policy plays where no action is trusted (and ties lean to): mid (default, level 13) or "
                  "tuned (the tuned fixed set: the policy is the tuned set plus learned corrections)");
  cmd->add_option("--correction-margin", o->correction_margin,
                  "Leave the fallback level only where it is trusted and another trusted action's Q beats it by more "
                  "than M (default: off, plain trusted argmax)")
      ->check(number_in(0.0, 1e6));
  cmd->add_option("--state-extras", o->state_extras,
                  "State features beyond Table I, comma-separated: passage-width (the narrowest free width within "
                  "3 m ahead on the path: < 1.7 m, < 3 m, wide) and turn-ahead (the path's turn within 3 m: "
                  "< 20 deg, < 60 deg, sharper); each multiplies the states by 3 (default: none, Table I)");
}

// The tuned baseline, progress, validation and the reward's deviations from the paper.
void add_baseline_validation_reward_options(CLI::App* cmd, const std::shared_ptr<TrainOptions>& o) {
  cmd->add_flag("!--no-tune-baseline", o->tune_baseline, "Skip tuning the fixed-parameter baseline");
  cmd->add_option("--tune-method", o->tune_method,
                  "Baseline search: cmaes (pagmo2 CMA-ES, default), sga (pagmo2 genetic algorithm) or random-local");
  cmd->add_option("--tune-budget", o->tune_budget, "Candidate evaluations of the cmaes/sga search (1000)")
      ->check(whole_in(1, 1000000));
  cmd->add_option("--tune-episodes", o->tune_episodes, "Episodes per training scenario per candidate (3)")
      ->check(whole_in(1, 1000));
  cmd->add_option("--tune-max-episodes", o->tune_max_episodes,
                  "Cap on the episodes per candidate, spread over the whole curriculum (30; 0: no cap)")
      ->check(whole_in(0, 1000000));
  cmd->add_option("--tune-candidates", o->tune_candidates, "random-local: random candidates (24)")
      ->check(whole_in(0, 100000));
  cmd->add_option("--tune-rounds", o->tune_rounds, "random-local: local mutation rounds (24)")
      ->check(whole_in(0, 100000));
  cmd->add_option("--threads", o->threads, "Threads for the baseline search (2)")->check(whole_in(1, 256));
  cmd->add_flag("--quiet", o->quiet, "No progress output");
  cmd->add_option("--blend-time", o->blend_time_s,
                  "Parameter blending time constant in s (1; 0: a choice acts at once), stored in the policy")
      ->check(number_in(0.0, 1000.0));
  cmd->add_option("--validate-on", o->validate_on,
                  "Held-out scenario files or folders: the greedy policy's success every --validate-every episodes, "
                  "written to POLICY.validation.csv")
      ->check(CLI::ExistingPath);
  cmd->add_option("--validate-every", o->validate_every, "Episodes between validations (100)")
      ->check(whole_in(1, 100000000));
  cmd->add_option("--validate-trials", o->validate_trials, "Trials per validation scenario (1)")
      ->check(whole_in(1, 1000));
  cmd->add_option("--reward", o->reward,
                  "guide (default: eq. 20 plus the turn and partner-lag terms) or paper (eq. 20 alone)");
  cmd->add_option("--turn-weight", o->turn_weight,
                  "Weight of the guide reward's sudden-turn term r_turn (1: as it is; 0 drops it)")
      ->check(number_in(0.0, 1000.0));
  cmd->add_option("--turn-credit", o->turn_credit,
                  "Charge each sudden turn W at the episode's end to the corrections (non-fallback actions) "
                  "that preceded it (0: off, the paper's method; docs/LEARNING.md)")
      ->check(number_in(0.0, 10000.0));
  cmd->add_option("--turn-credit-horizon", o->turn_credit_horizon_s,
                  "Seconds after a decision's last step that its turns still count (2)")
      ->check(number_in(0.0, 1000.0));
  cmd->add_option("--heading-weight", o->heading_weight,
                  "Step reward also minus W x the step's heading change in degrees (0: off; docs/LEARNING.md)")
      ->check(number_in(0.0, 1000.0));
  cmd->add_option("--tune-heading-weight", o->tune_heading_weight,
                  "Tuned baseline's score also minus W x the mean filtered heading change in degrees (0: off)")
      ->check(number_in(0.0, 1000.0));
  cmd->add_option("--tuned-baseline-from", o->tuned_baseline_from,
                  "Take the tuned baseline stored in this policy instead of searching one (a paired comparison "
                  "of two trainings against the same set)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--decide-every-step", o->decide_every_step,
                "A new action and one-step update every decision (default: hold it while the state is unchanged)");
}

}  // namespace

// The options in the order --help lists them.
void add_train_command(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  auto* cmd = app.add_subcommand("train", "Train the QL-SFGM policy on scenarios (docs/LEARNING.md)");
  add_learning_options(cmd, o);
  add_baseline_validation_reward_options(cmd, o);
  cmd->callback([o] { run_training(*o); });
}

}  // namespace sfgm::cli
