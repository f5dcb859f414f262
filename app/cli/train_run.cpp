// `sfgm train`'s run: loads the scenarios (or draws the curriculum), tunes the baseline on a
// fresh run, trains with checkpoints and Ctrl-C, and writes the policy with its curves.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/cli/commands.hpp"
#include "app/cli/interrupt.hpp"
#include "app/cli/option_range.hpp"
#include "app/cli/scenario_arg.hpp"
#include "app/cli/train_options.hpp"
#include "app/cli/train_seeds.hpp"
#include "core/base/seed.hpp"
#include "core/gen/curriculum.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/output_path.hpp"
#include "core/io/output_set.hpp"
#include "core/io/policy_io.hpp"
#include "core/learn/evaluation.hpp"
#include "core/learn/trainer.hpp"
#include "core/learn/tuning.hpp"
#include "core/report/report.hpp"

namespace sfgm::cli {
namespace {

double max_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

struct Window {  // success rate and mean return over the last 100 episodes
  double success = 0.0, mean_return = 0.0;
};
Window last_100(const std::vector<EpisodeSummary>& h) {
  Window w;
  const std::size_t from = h.size() > 100 ? h.size() - 100 : 0;
  for (std::size_t i = from; i < h.size(); ++i) {
    w.success += h[i].success ? 1 : 0;
    w.mean_return += h[i].return_value;
  }
  const double n = std::max<std::size_t>(1, h.size() - from);
  w.success /= n;
  w.mean_return /= n;
  return w;
}

std::string validation_csv(const std::vector<ValidationPoint>& points) {
  std::string csv = "episode,trials,success_rate,smoothness_mean\n";
  for (const ValidationPoint& p : points)
    csv += std::to_string(p.episode) + "," + std::to_string(p.trials) + "," + std::to_string(p.success_rate) + "," +
           std::to_string(p.smoothness_mean) + "\n";
  return csv;
}

std::vector<std::filesystem::path> output_files(const std::string& out) {
  return {out, out + ".curve.csv", out + ".curve.svg", out + ".validation.csv"};
}

// The policy and its curves as one set (core/io/output_set.hpp): a kill leaves the old
// policy with its old curves or the new with the new.
void write_outputs(const Trainer& trainer, const std::optional<TunedLevels>& tuned, const std::string& out) {
  OutputFiles set(output_files(out));
  set.write(out + ".curve.csv", learning_curve_csv(trainer.history()));
  set.write(out + ".curve.svg", learning_curve_svg(trainer.history()));
  if (!trainer.validation_history().empty())
    set.write(out + ".validation.csv", validation_csv(trainer.validation_history()));
  set.write(out, serialize_trainer_policy(trainer, tuned));  // the big file last: a full disk fails part-way
  set.commit();
}

// Files as given; a folder stands for its *.json files in name order.
std::vector<std::string> scenario_files(const std::vector<std::string>& args) {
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

}  // namespace

void run_training(const TrainOptions& o) {
  if (o.out.empty()) throw std::runtime_error("--out POLICY is required");
  if (!o.seeds.empty()) {
    if (o.seed_given) throw std::runtime_error("--seed and --seeds: give one of them");
    const std::vector<unsigned long long> seeds = parse_seed_list(o.seeds);
    const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
    if (const int status = run_seeds(seeds, o.out, jobs); status != 0) std::exit(status);
    return;
  }
  std::vector<std::string> inputs = o.scenarios;
  inputs.insert(inputs.end(), o.validate_on.begin(), o.validate_on.end());
  for (const std::filesystem::path& out : output_files(o.out)) check_output_path(out.string(), inputs);
  recover_output_files(o.out);  // a set a killed run had committed but not yet published
  const InterruptScope interrupt;
  std::vector<Scenario> scenarios;
  for (const std::string& f : scenario_files(o.scenarios)) scenarios.push_back(load_scenario_or_exit(f));
  std::string order = o.order;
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
    if (!o.order_given) order = "sample";  // a fresh draw from the curriculum every episode
  }
  if (scenarios.empty()) throw std::runtime_error("no training scenario: give files, a folder or --generate");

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
  if (o.fallback != "mid" && o.fallback != "tuned") throw std::runtime_error("--fallback must be mid or tuned");
  if (o.fallback == "tuned" && config.q.layout == ActionLayout::joint)
    throw std::runtime_error("--fallback tuned needs the per-parameter layout (a joint action sets all 12 alike)");
  if (order != "cycle" && order != "sample") throw std::runtime_error("--order must be cycle or sample");
  config.order = order == "sample" ? ScenarioOrder::sample : ScenarioOrder::cycle;
  config.hold_while_state_unchanged = !o.decide_every_step;
  if (o.reward != "guide" && o.reward != "paper") throw std::runtime_error("--reward must be guide or paper");
  config.guide_reward = o.reward == "guide";
  config.turn_weight = o.turn_weight;
  config.turn_credit.weight = o.turn_credit;
  config.turn_credit.horizon_s = o.turn_credit_horizon_s;
  config.heading_step_weight = o.heading_weight;
  config.parameter_blend_time_s = o.blend_time_s;

  std::optional<Trainer> trainer;
  std::optional<TunedLevels> tuned;
  if (o.resume && std::filesystem::exists(o.out)) {
    Policy policy = load_policy(o.out);
    if (o.seed_given && o.seed != policy.seed)
      throw FileError(o.out, "trained with seed " + std::to_string(policy.seed) + ", --seed " + std::to_string(o.seed) +
                                 " given: resume continues the same run");
    if (o.layout_given && policy.config.q.layout != config.q.layout)
      throw FileError(o.out, "trained with layout " + std::string(layout_name(policy.config.q.layout)) + ", --layout " +
                                 o.layout + " given");
    tuned = policy.tuned_baseline;
    trainer.emplace(resume_trainer(std::move(policy), std::move(scenarios), o.out));
    std::cerr << "resuming " << o.out << " at episode " << trainer->episodes_done() << "\n";
  } else {
    // Nothing to resume yet (a --seeds run killed before this seed's first checkpoint): start.
    if (o.resume) std::cerr << "resume: " << o.out << " does not exist yet: training from the first episode\n";
    // A fresh run: the tuned baseline first, so that --fallback tuned can start from it.
    const auto start = std::chrono::steady_clock::now();
    if (!o.tuned_baseline_from.empty()) {
      tuned = load_policy(o.tuned_baseline_from).tuned_baseline;
      if (!tuned) throw FileError(o.tuned_baseline_from, "holds no tuned baseline");
      if (!o.quiet)
        std::cerr << "tuned baseline taken from " << o.tuned_baseline_from << ": score " << tuned->score << " ("
                  << tuned->method << ")\n";
    } else if (o.tune_baseline) {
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
      tc.cancel = interrupt.flag();
      if (!o.quiet)
        std::cerr << "tuning the fixed-parameter baseline (" << o.tune_method << ", "
                  << (tc.method == TuningMethod::random_local ? 1 + tc.random_candidates + tc.local_rounds : tc.budget)
                  << " candidates x " << tc.episodes_per_scenario << " episodes per scenario, at most "
                  << tc.max_episodes_per_candidate << " per candidate) ...\n";
      try {
        tuned = tune_fixed_levels(scenarios, tc);
      } catch (const Cancelled&) {
        interrupt.stop("interrupted while tuning the baseline, before any training: " + o.out + " was left as it was");
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!o.quiet)
        std::cerr << "tuned baseline: score " << tuned->score << ", success " << tuned->success_percent
                  << " % on the training scenarios, " << t << " s\n";
    }
    if (o.fallback == "tuned") {
      if (!tuned) throw std::runtime_error("--fallback tuned needs the tuned baseline: drop --no-tune-baseline");
      config.q.fallback_levels = tuned->levels;
    }
    trainer.emplace(std::move(scenarios), config, o.seed);
  }

  if (!o.validate_on.empty()) {
    ValidationConfig v;
    for (const std::string& f : scenario_files(o.validate_on)) v.scenarios.push_back(load_scenario_or_exit(f));
    v.every_episodes = o.validate_every;
    v.trials_per_scenario = o.validate_trials;
    trainer->set_validation(std::move(v));
  }

  const bool tty = isatty(fileno(stderr)) != 0;
  const std::int64_t first = trainer->episodes_done();
  const auto train_start = std::chrono::steady_clock::now();
  const std::int64_t line_every = std::max<std::int64_t>(1, o.episodes / 20);
  while (trainer->episodes_done() < o.episodes) {
    trainer->run_episode();
    const std::int64_t done = trainer->episodes_done();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - train_start).count();
    const double eta = elapsed / static_cast<double>(done - first) * static_cast<double>(o.episodes - done);
    const Window w = last_100(trainer->history());
    if (!o.quiet && (tty || done % line_every == 0 || done == o.episodes)) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "episode %lld/%lld  eps %.3f  return(100) %8.2f  success(100) %5.1f%%  ETA %4.0fs",
                    static_cast<long long>(done), static_cast<long long>(o.episodes), trainer->history().back().epsilon,
                    w.mean_return, 100.0 * w.success, eta);
      std::string text = line;
      if (!trainer->validation_history().empty())
        text += "  validation " +
                std::to_string(static_cast<int>(100.0 * trainer->validation_history().back().success_rate + 0.5)) + "%";
      if (tty) {
        const int width = 24;
        const int filled = static_cast<int>(width * done / std::max<std::int64_t>(1, o.episodes));
        std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
                  << std::string(static_cast<std::size_t>(width - filled), '-') << "] " << text << std::flush;
      } else {
        std::cerr << text << "\n";
      }
    }
    if (interrupt.requested() && done < o.episodes) {
      write_outputs(*trainer, tuned, o.out);
      interrupt.stop("interrupted after " + std::to_string(done) + " of " + std::to_string(o.episodes) + " episodes; " +
                     o.out + " holds them: continue with the same command and --resume");
    }
    if (o.checkpoint_every > 0 && done % o.checkpoint_every == 0 && done < o.episodes)
      write_outputs(*trainer, tuned, o.out);
  }
  if (tty && !o.quiet) std::cerr << "\n";
  const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - train_start).count();
  write_outputs(*trainer, tuned, o.out);
  const Window w = last_100(trainer->history());
  std::cout << "trained   " << trainer->episodes_done() << " episodes (" << trainer->episodes_done() - first
            << " this run) in " << train_s << " s wall\n"
            << "layout    " << layout_name(trainer->config().q.layout) << ", seed " << trainer->seed() << "\n"
            << "visited   " << trainer->learner().tables().visited_state_count() << " of " << kStateCount << " states\n"
            << "last 100  success " << 100.0 * w.success << " %, mean return " << w.mean_return << "\n"
            << "memory    " << max_rss_mib() << " MiB max resident\n"
            << "wrote     " << o.out << ", " << o.out << ".curve.csv, " << o.out << ".curve.svg\n";
}

}  // namespace sfgm::cli
