// `sfgm evaluate SCENARIO... --policy POLICY --trials 30 --seed S --out DIR`: the greedy
// policy and the baselines on the very same trials (docs/LEARNING.md, "Evaluation").
// Writes DIR/report.md, DIR/trials.csv and DIR/<scenario>.svg.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/cli/scenario_arg.hpp"
#include "core/io/atomic_file.hpp"
#include "core/learn/evaluation.hpp"
#include "core/io/policy_io.hpp"
#include "core/report/report.hpp"

namespace sfgm::cli {
namespace {

struct EvaluateOptions {
  std::vector<std::string> scenarios;
  std::string policy;
  int trials = 30;
  std::uint64_t seed = 1;
  std::string out;
  int threads = 2;
  std::vector<std::string> tune_on;
  bool baselines = true;
  std::string command;
};

void evaluate_command(const EvaluateOptions& o) {
  std::vector<Scenario> scenarios;
  for (const std::string& f : o.scenarios) scenarios.push_back(load_scenario_or_exit(f));
  const Policy policy = load_policy(o.policy);

  std::vector<Method> methods{greedy_policy_method(policy.learner)};
  std::optional<TunedLevels> tuned = policy.tuned_baseline;
  if (o.baselines) {
    methods.push_back(fixed_levels_method(mid_levels(), "fixed-mid"));
    if (!tuned && !o.tune_on.empty()) {
      std::vector<Scenario> training;
      for (const std::string& f : o.tune_on) training.push_back(load_scenario_or_exit(f));
      TuningConfig tc;
      tc.threads = o.threads;
      tc.seed = mix_seed(policy.seed, 0x62617365ULL);
      std::cerr << "tuning the fixed-parameter baseline on " << training.size() << " scenarios ...\n";
      tuned = tune_fixed_levels(training, tc);
    }
    if (tuned)
      methods.push_back(fixed_levels_method(tuned->levels, "tuned-fixed"));
    else
      std::cerr << "note: " << o.policy << " holds no tuned baseline and no --tune-on was given: tuned-fixed skipped\n";
  }

  EvaluationConfig config;
  config.trials = o.trials;
  config.seed = o.seed;
  config.threads = o.threads;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<TrialResult> trials = evaluate(scenarios, methods, config);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<MethodSummary> summaries = summarise(trials);

  std::filesystem::create_directories(o.out);
  const std::filesystem::path dir(o.out);
  ReportContext context;
  context.policy_file = o.policy;
  context.policy_summary = std::string(layout_name(policy.config.q.layout)) + " layout, " +
                           std::to_string(policy.history.size()) + " training episodes on";
  for (const ScenarioRef& s : policy.scenarios) context.policy_summary += " " + s.name;
  context.policy_summary += ", seed " + std::to_string(policy.seed) + ", " +
                            std::to_string(policy.learner.tables().visited_state_count()) + " visited states";
  context.tuned = tuned;
  context.evaluation = config;
  context.scenario_files = o.scenarios;
  context.command = o.command;
  for (const Method& m : methods)
    if (m.name != methods.front().name) {
      const std::vector<PairedComparison> p = compare_paired(trials, methods.front().name, m.name);
      context.paired.insert(context.paired.end(), p.begin(), p.end());
    }
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string name = std::filesystem::path(o.scenarios[i]).stem().string() + ".svg";
    write_file_atomically(dir / name, scenario_svg(scenarios[i], trials));
    context.figure_files.push_back(name);
  }
  write_file_atomically(dir / "trials.csv", trials_csv(trials));
  write_file_atomically(dir / "report.md", report_markdown(summaries, context));

  std::printf("%-28s %-12s %18s %10s %9s\n", "scenario", "method", "smoothness", "success %", "time s");
  for (const MethodSummary& m : summaries)
    std::printf("%-28s %-12s %8.2f +- %6.2f %10.2f %9.2f\n", m.scenario.c_str(), m.method.c_str(), m.smoothness_mean,
                m.smoothness_std, m.success_percent, m.time_mean_s);
  std::printf("%zu trials in %.2f s wall on %d threads; wrote %s\n", trials.size(), wall_s, config.threads,
              (dir / "report.md").string().c_str());
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto o = std::make_shared<EvaluateOptions>();
  auto* cmd = app.add_subcommand("evaluate", "Evaluate a policy and the baselines on the same trials");
  cmd->add_option("scenarios", o->scenarios, "Test scenario JSON files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--policy", o->policy, "Policy file from `sfgm train`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--trials", o->trials, "Trials per scenario and method (the paper: 30)")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "Evaluation seed (default 1)");
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_option("--threads", o->threads, "Worker threads (results do not depend on it)")->check(CLI::PositiveNumber);
  cmd->add_option("--tune-on", o->tune_on, "Training scenarios to tune the fixed baseline on, if the policy has none")
      ->check(CLI::ExistingFile);
  cmd->add_flag("!--no-baselines", o->baselines, "Evaluate the policy only");
  cmd->callback([o, cmd] {
    o->command = "sfgm evaluate";
    for (const std::string& s : o->scenarios) o->command += " " + s;
    o->command += " --policy " + o->policy + " --trials " + std::to_string(o->trials) + " --seed " +
                  std::to_string(o->seed) + " --out " + o->out;
    (void)cmd;
    evaluate_command(*o);
  });
}

}  // namespace sfgm::cli
