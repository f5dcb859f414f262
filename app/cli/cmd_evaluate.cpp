// `sfgm evaluate SCENARIO... --policy POLICY --trials 30 --seed S --out DIR`: the greedy
// policy and the baselines on the very same trials (docs/LEARNING.md, "Evaluation").
// Writes DIR/report.md, DIR/trials.csv, DIR/families.md and DIR/<scenario>.svg as one set
// (core/io/output_set.hpp: a kill leaves the old DIR or the new one, never a mix).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "app/cli/commands.hpp"
#include "app/cli/evaluation_runner.hpp"
#include "app/cli/interrupt.hpp"
#include "app/cli/option_range.hpp"
#include "app/cli/progress_line.hpp"
#include "app/cli/scenario_arg.hpp"
#include "core/base/seed.hpp"
#include "core/base/text_format.hpp"
#include "core/gen/scenario_generator.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/output_set.hpp"
#include "core/io/policy_io.hpp"
#include "core/learn/evaluation.hpp"
#include "core/learn/tuning.hpp"
#include "core/report/density_figure.hpp"
#include "core/report/family_summary.hpp"
#include "core/report/figure_names.hpp"
#include "core/report/report.hpp"
#include "core/report/significance_report.hpp"
#include "core/report/tier_report.hpp"

namespace sfgm::cli {
namespace {

struct EvaluateOptions {
  std::vector<std::string> scenarios;
  std::string policy;
  std::vector<std::string> policies;
  bool random_levels = true;
  int trials = 30;
  std::uint64_t seed = 1;
  std::string out;
  int threads = 2;
  std::vector<std::string> tune_on;
  std::string tuned_baseline_from;  // a policy whose tuned set is every policy's tuned-fixed baseline
  bool baselines = true;
  bool by_family = false;
  bool by_tier = false;
  bool progress = false;                         // the progress line also when stderr is not a terminal
  bool heading_smoothness = false;               // the secondary smoothness measure (docs/LEARNING.md)
  std::optional<std::uint32_t> trusted_updates;  // overrides of the policies' greedy rule
  std::optional<double> correction_margin;
  std::string command;
  EvaluationRunner runner;  // empty: evaluate()
};

// Method names of policy i: "ql-sfgm" / "tuned-fixed" with one policy; with several,
// suffixed by the training seed (or by the file's position when two share a seed).
std::string policy_suffix(const std::vector<Policy>& policies, std::size_t i) {
  if (policies.size() == 1) return "";
  int same_seed = 0;
  for (const Policy& p : policies) same_seed += p.seed == policies[i].seed ? 1 : 0;
  return same_seed == 1 ? "/s" + std::to_string(policies[i].seed) : "/p" + std::to_string(i + 1);
}

// Trials are keyed and seeded by the scenario's name, so a scenario given twice (or two
// files with one name) would be counted twice or mixed: refused, naming both files.
void check_distinct_scenarios(const std::vector<std::string>& files, const std::vector<Scenario>& scenarios) {
  std::map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const auto [at, fresh] = first.emplace(scenarios[i].name, i);
    if (!fresh)
      throw FileError(files[i], "scenario \"" + escape_control(scenarios[i].name) + "\" is also given as " +
                                    files[at->second] + "; give each scenario once (names must differ)");
  }
}

// --by-tier: tiers.md (per tier and family, each tier's headroom) and density.svg.
void write_by_tier(OutputDirectory& out, const std::vector<Scenario>& scenarios, const std::vector<TrialResult>& trials,
                   int trials_per_scenario, const SignificanceConfig& significance) {
  const std::map<std::string, ScenarioTag> tags = scenario_tags(scenarios);
  out.write("tiers.md", tiers_markdown(trials, tags, trials_per_scenario, significance));
  std::map<std::string, double> density;
  for (const auto& [name, tag] : tags) density[name] = tag.density_per_m2;
  out.write("density.svg", density_svg(density_points(trials, density)));
}

void evaluate_command(const EvaluateOptions& o) {
  std::vector<Scenario> scenarios;
  for (const std::string& f : o.scenarios) scenarios.push_back(load_scenario_or_exit(f));
  check_distinct_scenarios(o.scenarios, scenarios);
  std::vector<std::string> files = o.policies;
  if (!o.policy.empty()) files.insert(files.begin(), o.policy);
  if (files.empty()) throw std::runtime_error("--policy POLICY or --policies POLICY... is required");
  // The same policy twice would count one training twice in the mean across seeds.
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (std::filesystem::equivalent(files[i], files[j], ec))
        throw FileError(files[i], "is also given as " + files[j] + "; give each policy once");
    }
  std::vector<Policy> policies;
  for (const std::string& f : files) {
    recover_output_files(f);  // a training killed while publishing its set: finish it first
    policies.push_back(load_policy(f));
    Policy& p = policies.back();
    if (o.trusted_updates || o.correction_margin) {
      p.config.q.trusted_updates = o.trusted_updates.value_or(p.config.q.trusted_updates);
      p.config.q.correction_margin = o.correction_margin.value_or(p.config.q.correction_margin);
      p.learner.set_selection_rule(p.config.q.trusted_updates, p.config.q.correction_margin);
    }
  }
  // The mean across seeds pools the policies as runs of one method: a mix of layouts is a mix of methods.
  for (std::size_t i = 1; i < policies.size(); ++i)
    if (policies[i].config.q.layout != policies.front().config.q.layout) {
      std::cerr << "warning: --policies mixes layouts (" << files.front() << ": "
                << layout_name(policies.front().config.q.layout) << ", " << files[i] << ": "
                << layout_name(policies[i].config.q.layout) << "); the mean across seeds pools them as one method\n";
      break;
    }

  // One tuned set for every policy: each policy is then compared with the very same fixed set
  // (e.g. a policy that plays another tuned set against the global one, docs/LEARNING.md).
  std::optional<TunedLevels> shared_tuned;
  if (!o.tuned_baseline_from.empty()) {
    shared_tuned = load_policy(o.tuned_baseline_from).tuned_baseline;
    if (!shared_tuned) throw FileError(o.tuned_baseline_from, "holds no tuned baseline");
  }
  std::vector<Scenario> training;
  for (const std::string& f : o.tune_on) training.push_back(load_scenario_or_exit(f));
  // Checked before any simulation. An input file given as --out is no directory and is
  // refused; inputs inside DIR are carried over into the new DIR.
  OutputDirectory out(o.out, "report.md");
  const InterruptScope interrupt;
  const auto stop_if_cancelled = [&](const auto& work) {
    try {
      return work();
    } catch (const Cancelled&) {
      interrupt.stop("interrupted: " + o.out + " was left as it was");
    }
  };
  std::vector<Method> methods, tuned_methods;  // the policies, then fixed-mid, the tuned levels, random levels
  std::vector<std::optional<TunedLevels>> tuned(policies.size());
  SignificanceConfig significance;
  significance.heading_smoothness = o.heading_smoothness;
  for (std::size_t i = 0; i < policies.size(); ++i) {
    const std::string suffix = policy_suffix(policies, i);
    methods.push_back(greedy_policy_method(policies[i].learner, "ql-sfgm" + suffix));
    PolicyUnderTest put{"ql-sfgm" + suffix, "", policies[i].seed};
    if (o.baselines) {
      tuned[i] = shared_tuned ? shared_tuned : policies[i].tuned_baseline;
      if (!tuned[i] && !training.empty()) {
        TuningConfig tc;
        tc.threads = o.threads;
        tc.seed = mix_seed(policies[i].seed, 0x62617365ULL);
        std::cerr << "tuning the fixed-parameter baseline of " << files[i] << " on " << training.size()
                  << " scenarios ...\n";
        tc.cancel = interrupt.flag();
        tuned[i] = stop_if_cancelled([&] { return tune_fixed_levels(training, tc); });
      }
      if (tuned[i]) {
        // A shared set is one method, played once, whatever the number of policies.
        if (!shared_tuned || tuned_methods.empty())
          tuned_methods.push_back(
              fixed_levels_method(tuned[i]->levels, shared_tuned ? "tuned-fixed" : "tuned-fixed" + suffix));
        put.tuned_method = tuned_methods.back().name;
        if (shared_tuned)
          put.tuned_label =
              "tuned-fixed (shared, from " + std::filesystem::path(o.tuned_baseline_from).filename().string() + ")";
      } else {
        std::cerr << "note: " << files[i] << " holds no tuned baseline and no --tune-on was given: tuned-fixed"
                  << suffix << " skipped\n";
      }
    }
    significance.policies.push_back(put);
  }
  if (o.baselines) {
    methods.push_back(fixed_levels_method(mid_levels(), "fixed-mid"));
    significance.shared_baselines.push_back("fixed-mid");
    methods.insert(methods.end(), tuned_methods.begin(), tuned_methods.end());
    if (o.random_levels) {
      methods.push_back(random_levels_method());
      significance.shared_baselines.push_back("random-levels");
    }
  }
  const Policy& policy = policies.front();

  EvaluationConfig config;
  config.trials = o.trials;
  config.seed = o.seed;
  config.threads = o.threads;
  config.parameter_blend_time_s = policy.config.parameter_blend_time_s;  // every method plays the same model
  const auto start = std::chrono::steady_clock::now();
  config.cancel = interrupt.flag();
  ProgressLine progress("evaluate", o.progress);
  if (progress.shown())
    config.progress = [&progress](std::size_t done, std::size_t all) { progress.update(done, all); };
  const std::vector<TrialResult> trials = stop_if_cancelled(
      [&] { return o.runner ? o.runner(scenarios, methods, config) : evaluate(scenarios, methods, config); });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<MethodSummary> summaries = summarise(trials);

  ReportContext context;
  for (const std::string& f : files) context.policy_file += (context.policy_file.empty() ? "" : ", ") + f;
  context.policy_summary = std::string(layout_name(policy.config.q.layout)) + " layout, " +
                           std::to_string(policy.history.size()) + " training episodes on";
  if (policy.scenarios.size() <= 6)
    for (const ScenarioRef& s : policy.scenarios) context.policy_summary += " " + s.name;
  else
    context.policy_summary += " " + std::to_string(policy.scenarios.size()) + " scenarios (" +
                              policy.scenarios.front().name + " ... " + policy.scenarios.back().name + ")";
  context.policy_summary += ", seed " + std::to_string(policy.seed) + ", " +
                            std::to_string(policy.learner.tables().visited_state_count()) + " visited states";
  context.tuned = tuned.front();
  context.evaluation = config;
  context.scenario_files = o.scenarios;
  context.command = o.command;
  context.paired = policy_comparisons(trials, significance);
  context.figure_files = figure_file_names(o.scenarios);
  // Small files first: a failure part-way (a full disk) is then a set half written, and
  // the old set must stay (tests/core/test_output_sets.cpp).
  out.write("trials.csv", trials_csv(trials, o.heading_smoothness));
  out.write("report.md", report_markdown(summaries, context) + significance_markdown(trials, significance));
  const std::string families = families_markdown(summarise_families(trials));
  out.write("families.md", "# Per family\n\n" + families);
  if (o.by_family)
    out.write("family-significance.md",
              "# Significance per family\n\nThe trials of each family pooled (a hand-made scenario is its own family): "
              "in the tables below a 'scenario' is a family, and each family's trials are paired across methods "
              "trial by trial as in report.md.\n" +
                  significance_markdown(pool_by_family(trials, o.trials), significance));
  if (o.by_tier) write_by_tier(out, scenarios, trials, o.trials, significance);
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    out.write(context.figure_files[i], scenario_svg(scenarios[i], trials));
  out.commit();

  std::printf("%-28s %-16s %18s %10s %9s\n", "scenario", "method", "smoothness", "success %", "time s");
  for (const MethodSummary& m : summaries)
    std::printf("%-28s %-16s %8.2f +- %6.2f %10.2f %9.2f\n", m.scenario.c_str(), m.method.c_str(), m.smoothness_mean,
                m.smoothness_std, m.success_percent, m.time_mean_s);
  // Per family, with the failure causes (success = robot at the goal with the partner arrived).
  std::printf("\n%s\n", families.c_str());
  std::printf("%zu trials in %.2f s wall on %d threads; wrote %s\n", trials.size(), wall_s, config.threads,
              (std::filesystem::path(o.out) / "report.md").string().c_str());
}

}  // namespace

void add_evaluate_command(CLI::App& app) { add_evaluate_command(app, {}); }

void add_evaluate_command(CLI::App& app, EvaluationRunner runner) {
  auto o = std::make_shared<EvaluateOptions>();
  o->runner = std::move(runner);
  auto* cmd = app.add_subcommand("evaluate", "Evaluate a policy and the baselines on the same trials");
  cmd->add_option("scenarios", o->scenarios, "Test scenario JSON files")->required()->check(CLI::ExistingFile);
  auto* one = cmd->add_option("--policy", o->policy, "Policy file from `sfgm train`")->check(CLI::ExistingFile);
  cmd->add_option("--policies", o->policies,
                  "Several policies (e.g. one per training seed): per-seed rows and the mean across seeds")
      ->check(CLI::ExistingFile)
      ->excludes(one);
  cmd->add_flag("!--no-random-levels", o->random_levels, "Skip the random-levels baseline");
  cmd->add_option("--trials", o->trials, "Trials per scenario and method (the paper: 30)")->check(whole_in(1, 1000));
  cmd->add_option("--seed", o->seed, "Evaluation seed (default 1)")->check(seed_value());
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_option("--threads", o->threads, "Worker threads (results do not depend on it)")->check(whole_in(1, 256));
  cmd->add_option("--tune-on", o->tune_on, "Training scenarios to tune the fixed baseline on, if the policy has none")
      ->check(CLI::ExistingFile);
  cmd->add_option("--tuned-baseline-from", o->tuned_baseline_from,
                  "Compare every policy with the tuned set stored in this policy instead of its own")
      ->check(CLI::ExistingFile);
  cmd->add_flag("!--no-baselines", o->baselines, "Evaluate the policy only");
  cmd->add_option_function<std::uint32_t>(
         "--trusted-updates", [o](std::uint32_t n) { o->trusted_updates = n; },
         "Play the policies' tables with this trust threshold instead of the trained one")
      ->check(whole_in(1, 255));
  cmd->add_option_function<double>(
         "--correction-margin", [o](double m) { o->correction_margin = m; },
         "Play the policies' tables with this correction margin (docs/LEARNING.md) instead of the trained rule")
      ->check(number_in(0.0, 1e6));
  cmd->add_flag("--by-family", o->by_family,
                "Also write DIR/family-significance.md: the paired tests with each family's trials pooled");
  cmd->add_flag("--by-tier", o->by_tier,
                "Also write DIR/tiers.md (results per tier and family, each tier's headroom) and DIR/density.svg "
                "(success and spl against crowd density)");
  cmd->add_flag("--progress", o->progress,
                "Show the progress line (trials done, elapsed, ETA) on stderr also when it is not a terminal");
  cmd->add_flag("--heading-smoothness", o->heading_smoothness,
                "Also test the mean filtered heading change per trial (deg; paired t, in the Holm family) and "
                "write it to trials.csv");
  cmd->callback([o, cmd] {
    o->command = "sfgm evaluate";
    for (const std::string& s : o->scenarios) o->command += " " + s;
    if (!o->policy.empty()) o->command += " --policy " + o->policy;
    if (!o->policies.empty()) o->command += " --policies";
    for (const std::string& p : o->policies) o->command += " " + p;
    o->command += " --trials " + std::to_string(o->trials) + " --seed " + std::to_string(o->seed) + " --out " + o->out;
    if (o->by_family) o->command += " --by-family";
    if (o->by_tier) o->command += " --by-tier";
    if (o->heading_smoothness) o->command += " --heading-smoothness";
    if (o->trusted_updates) o->command += " --trusted-updates " + std::to_string(*o->trusted_updates);
    if (o->correction_margin) o->command += " --correction-margin " + fixed_decimals(*o->correction_margin);
    if (!o->tuned_baseline_from.empty()) o->command += " --tuned-baseline-from " + o->tuned_baseline_from;
    (void)cmd;
    evaluate_command(*o);
  });
}

}  // namespace sfgm::cli
