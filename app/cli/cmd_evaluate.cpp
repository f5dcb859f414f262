// `sfgm evaluate SCENARIO... --policy POLICY --trials 30 --seed S --out DIR`: the greedy
// policy and the baselines on the very same trials (docs/LEARNING.md, "Evaluation").
// Writes DIR/report.md, DIR/trials.csv, DIR/families.md and DIR/<scenario>.svg as one set
// (core/io/output_set.hpp: a kill leaves the old DIR or the new one, never a mix).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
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
  bool spl_test = false;                         // spl's paired t in the Holm family (docs/LEARNING.md)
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

// Everything an evaluation needs, loaded and checked before any tuning or trial.
struct EvaluationPlan {
  std::vector<Scenario> scenarios;
  std::vector<std::string> policy_files;    // --policy, then --policies
  std::vector<Policy> policies;             // their greedy rules overridden as asked
  std::optional<TunedLevels> shared_tuned;  // --tuned-baseline-from
  std::vector<Scenario> training;           // --tune-on
  std::unique_ptr<OutputDirectory> out;     // DIR checked usable, its staging directory made
};

// The policy files, each given once: the same policy twice would count one training twice in
// the mean across seeds.
std::vector<std::string> policy_files_of(const EvaluateOptions& o) {
  std::vector<std::string> files = o.policies;
  if (!o.policy.empty()) files.insert(files.begin(), o.policy);
  if (files.empty()) throw std::runtime_error("--policy POLICY or --policies POLICY... is required");
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (std::filesystem::equivalent(files[i], files[j], ec))
        throw FileError(files[i], "is also given as " + files[j] + "; give each policy once");
    }
  return files;
}

std::vector<Policy> load_policies(const EvaluateOptions& o, const std::vector<std::string>& files) {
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
  return policies;
}

EvaluationPlan plan_evaluation(const EvaluateOptions& o) {
  EvaluationPlan plan;
  for (const std::string& f : o.scenarios) plan.scenarios.push_back(load_scenario_or_exit(f));
  check_distinct_scenarios(o.scenarios, plan.scenarios);
  plan.policy_files = policy_files_of(o);
  plan.policies = load_policies(o, plan.policy_files);
  // One tuned set for every policy: each policy is then compared with the very same fixed set
  // (e.g. a policy that plays another tuned set against the global one, docs/LEARNING.md).
  if (!o.tuned_baseline_from.empty()) {
    plan.shared_tuned = load_policy(o.tuned_baseline_from).tuned_baseline;
    if (!plan.shared_tuned) throw FileError(o.tuned_baseline_from, "holds no tuned baseline");
  }
  for (const std::string& f : o.tune_on) plan.training.push_back(load_scenario_or_exit(f));
  // An input file given as --out is no directory and is refused; inputs inside DIR are
  // carried over into the new DIR; a place the set cannot be published to fails here.
  plan.out = std::make_unique<OutputDirectory>(o.out, "report.md");
  return plan;
}

// The work `work()` returns, or the command stopped with DIR left as it was on Ctrl-C.
template <class Work>
auto unless_interrupted(const InterruptScope& interrupt, const std::string& out, const Work& work) {
  try {
    return work();
  } catch (const Cancelled&) {
    interrupt.stop("interrupted: " + out + " was left as it was");
  }
}

// The methods that play the trials and what the significance tests compare.
struct Contenders {
  std::vector<Method> methods;                    // the policies, then fixed-mid, the tuned levels, random levels
  std::vector<std::optional<TunedLevels>> tuned;  // each policy's tuned baseline
  SignificanceConfig significance;
};

// Policy i's tuned baseline: the shared set, its own, or one tuned now on --tune-on.
std::optional<TunedLevels> tuned_baseline_of(const EvaluateOptions& o, const EvaluationPlan& plan, std::size_t i,
                                             const InterruptScope& interrupt) {
  const std::optional<TunedLevels> known = plan.shared_tuned ? plan.shared_tuned : plan.policies[i].tuned_baseline;
  if (known || plan.training.empty()) return known;
  TuningConfig tc;
  tc.threads = o.threads;
  tc.seed = mix_seed(plan.policies[i].seed, 0x62617365ULL);
  std::cerr << "tuning the fixed-parameter baseline of " << plan.policy_files[i] << " on " << plan.training.size()
            << " scenarios ...\n";
  tc.cancel = interrupt.flag();
  return unless_interrupted(interrupt, o.out, [&] { return tune_fixed_levels(plan.training, tc); });
}

// Each policy's method and tuned baseline, then the shared baselines.
Contenders contenders(const EvaluateOptions& o, const EvaluationPlan& plan, const InterruptScope& interrupt) {
  Contenders c;
  std::vector<Method> tuned_methods;
  c.tuned.resize(plan.policies.size());
  c.significance.heading_smoothness = o.heading_smoothness;
  c.significance.spl = o.spl_test;
  for (std::size_t i = 0; i < plan.policies.size(); ++i) {
    const std::string suffix = policy_suffix(plan.policies, i);
    c.methods.push_back(greedy_policy_method(plan.policies[i].learner, "ql-sfgm" + suffix));
    PolicyUnderTest put{"ql-sfgm" + suffix, "", plan.policies[i].seed};
    if (o.baselines) c.tuned[i] = tuned_baseline_of(o, plan, i, interrupt);
    if (c.tuned[i]) {
      // A shared set is one method, played once, whatever the number of policies.
      if (!plan.shared_tuned || tuned_methods.empty())
        tuned_methods.push_back(
            fixed_levels_method(c.tuned[i]->levels, plan.shared_tuned ? "tuned-fixed" : "tuned-fixed" + suffix));
      put.tuned_method = tuned_methods.back().name;
      if (plan.shared_tuned)
        put.tuned_label =
            "tuned-fixed (shared, from " + std::filesystem::path(o.tuned_baseline_from).filename().string() + ")";
    } else if (o.baselines) {
      std::cerr << "note: " << plan.policy_files[i]
                << " holds no tuned baseline and no --tune-on was given: tuned-fixed" << suffix << " skipped\n";
    }
    c.significance.policies.push_back(put);
  }
  if (o.baselines) {
    c.methods.push_back(fixed_levels_method(mid_levels(), "fixed-mid"));
    c.significance.shared_baselines.push_back("fixed-mid");
    c.methods.insert(c.methods.end(), tuned_methods.begin(), tuned_methods.end());
    if (o.random_levels) {
      c.methods.push_back(random_levels_method());
      c.significance.shared_baselines.push_back("random-levels");
    }
  }
  return c;
}

// The policy file(s) and the first policy's training, for the report's header.
ReportContext report_context(const EvaluateOptions& o, const EvaluationPlan& plan, const Contenders& c) {
  const Policy& policy = plan.policies.front();
  ReportContext context;
  for (const std::string& f : plan.policy_files) context.policy_file += (context.policy_file.empty() ? "" : ", ") + f;
  context.policy_summary = std::string(layout_name(policy.config.q.layout)) + " layout, " +
                           std::to_string(policy.history.size()) + " training episodes on";
  if (policy.scenarios.size() <= 6)
    for (const ScenarioRef& s : policy.scenarios) context.policy_summary += " " + s.name;
  else
    context.policy_summary += " " + std::to_string(policy.scenarios.size()) + " scenarios (" +
                              policy.scenarios.front().name + " ... " + policy.scenarios.back().name + ")";
  context.policy_summary += ", seed " + std::to_string(policy.seed) + ", " +
                            std::to_string(policy.learner.tables().visited_state_count()) + " visited states";
  context.tuned = c.tuned.front();
  context.scenario_files = o.scenarios;
  context.command = o.command;
  context.figure_files = figure_file_names(o.scenarios);
  return context;
}

// The set DIR holds, published at once; returns the per-family table (also printed).
std::string write_report(const EvaluateOptions& o, EvaluationPlan& plan, const Contenders& c, ReportContext context,
                         const std::vector<TrialResult>& trials) {
  OutputDirectory& out = *plan.out;
  context.paired = policy_comparisons(trials, c.significance);
  // Small files first: a failure part-way (a full disk) is then a set half written, and
  // the old set must stay (tests/core/test_output_sets.cpp).
  out.write("trials.csv", trials_csv(trials, o.heading_smoothness));
  out.write("report.md", report_markdown(summarise(trials), context) + significance_markdown(trials, c.significance));
  const std::string families = families_markdown(summarise_families(trials));
  out.write("families.md", "# Per family\n\n" + families);
  if (o.by_family)
    out.write("family-significance.md",
              "# Significance per family\n\nThe trials of each family pooled (a hand-made scenario is its own family): "
              "in the tables below a 'scenario' is a family, and each family's trials are paired across methods "
              "trial by trial as in report.md.\n" +
                  significance_markdown(pool_by_family(trials, o.trials), c.significance));
  if (o.by_tier) write_by_tier(out, plan.scenarios, trials, o.trials, c.significance);
  for (std::size_t i = 0; i < plan.scenarios.size(); ++i)
    out.write(context.figure_files[i], scenario_svg(plan.scenarios[i], trials));
  out.commit();
  return families;
}

void print_results(const EvaluateOptions& o, const std::vector<TrialResult>& trials, const std::string& families,
                   double wall_s, int threads) {
  std::printf("%-28s %-16s %18s %10s %9s\n", "scenario", "method", "smoothness", "success %", "time s");
  for (const MethodSummary& m : summarise(trials))
    std::printf("%-28s %-16s %8.2f +- %6.2f %10.2f %9.2f\n", m.scenario.c_str(), m.method.c_str(), m.smoothness_mean,
                m.smoothness_std, m.success_percent, m.time_mean_s);
  // Per family, with the failure causes (success = robot at the goal with the partner arrived).
  std::printf("\n%s\n", families.c_str());
  std::printf("%zu trials in %.2f s wall on %d threads; wrote %s\n", trials.size(), wall_s, threads,
              (std::filesystem::path(o.out) / "report.md").string().c_str());
}

// Plan (every file loaded, every option and DIR checked), run (tuning, trials), write, print.
void evaluate_command(const EvaluateOptions& o) {
  EvaluationPlan plan = plan_evaluation(o);
  const InterruptScope interrupt;
  const Contenders c = contenders(o, plan, interrupt);
  EvaluationConfig config;
  config.trials = o.trials;
  config.seed = o.seed;
  config.threads = o.threads;
  config.parameter_blend_time_s = plan.policies.front().config.parameter_blend_time_s;  // every method plays one model
  config.cancel = interrupt.flag();
  ProgressLine progress("evaluate", o.progress);
  if (progress.shown())
    config.progress = [&progress](std::size_t done, std::size_t all) { progress.update(done, all); };
  const auto start = std::chrono::steady_clock::now();
  const std::vector<TrialResult> trials = unless_interrupted(interrupt, o.out, [&] {
    return o.runner ? o.runner(plan.scenarios, c.methods, config) : evaluate(plan.scenarios, c.methods, config);
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ReportContext context = report_context(o, plan, c);
  context.evaluation = config;
  const std::string families = write_report(o, plan, c, std::move(context), trials);
  print_results(o, trials, families, wall_s, config.threads);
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
  cmd->add_flag("--spl-test", o->spl_test,
                "Also test spl per trial (success-weighted path length; paired t, higher is better, in the Holm "
                "family)");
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
    if (o->spl_test) o->command += " --spl-test";
    if (o->trusted_updates) o->command += " --trusted-updates " + std::to_string(*o->trusted_updates);
    if (o->correction_margin) o->command += " --correction-margin " + fixed_decimals(*o->correction_margin);
    if (!o->tuned_baseline_from.empty()) o->command += " --tuned-baseline-from " + o->tuned_baseline_from;
    (void)cmd;
    evaluate_command(*o);
  });
}

}  // namespace sfgm::cli
