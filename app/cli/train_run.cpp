// `sfgm train`'s run: plans it (train_plan.hpp: every option, file and output checked), tunes
// the baseline on a fresh run, trains with checkpoints and Ctrl-C, writes the policy with its
// curves and prints the summary.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/cli/command_failed.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/interrupt.hpp"
#include "app/cli/option_range.hpp"
#include "app/cli/train_options.hpp"
#include "app/cli/train_plan.hpp"
#include "app/cli/train_seeds.hpp"
#include "core/io/atomic_file.hpp"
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

// A column per tier after the four overall ones (every point has the same tiers: the
// validation scenarios do not change during a run).
std::string validation_csv(const std::vector<ValidationPoint>& points) {
  std::string csv = "episode,trials,success_rate,smoothness_mean";
  if (!points.empty())
    for (const TierSuccess& t : points.front().tiers) csv += ",success_" + t.tier;
  csv += "\n";
  for (const ValidationPoint& p : points) {
    csv += std::to_string(p.episode) + "," + std::to_string(p.trials) + "," + std::to_string(p.success_rate) + "," +
           std::to_string(p.smoothness_mean);
    for (const TierSuccess& t : p.tiers) csv += "," + std::to_string(t.success_rate);
    csv += "\n";
  }
  return csv;
}

// The policy and its curves as one set (core/io/output_set.hpp): a kill leaves the old
// policy with its old curves or the new with the new.
void write_outputs(const Trainer& trainer, const std::optional<TunedLevels>& tuned, const std::string& out) {
  OutputFiles set(training_output_files(out));
  set.write(out + ".curve.csv", learning_curve_csv(trainer.history()));
  set.write(out + ".curve.svg", learning_curve_svg(trainer.history()));
  if (!trainer.validation_history().empty())
    set.write(out + ".validation.csv", validation_csv(trainer.validation_history()));
  set.write(out, serialize_trainer_policy(trainer, tuned));  // the big file last: a full disk fails part-way
  set.commit();
}

// A fresh run's tuned baseline: the one the plan took from a policy, or the plan's search run now.
std::optional<TunedLevels> tuned_baseline(const TrainOptions& o, const TrainingPlan& plan,
                                          const InterruptScope& interrupt) {
  if (plan.tuned) {
    if (!o.quiet)
      std::cerr << "tuned baseline taken from " << o.tuned_baseline_from << ": score " << plan.tuned->score << " ("
                << plan.tuned->method << ")\n";
    return plan.tuned;
  }
  if (!plan.tuning) return std::nullopt;
  TuningConfig tc = *plan.tuning;
  tc.cancel = interrupt.flag();
  if (!o.quiet)
    std::cerr << "tuning the fixed-parameter baseline (" << o.tune_method << ", "
              << (tc.method == TuningMethod::random_local ? 1 + tc.random_candidates + tc.local_rounds : tc.budget)
              << " candidates x " << tc.episodes_per_scenario << " episodes per scenario, at most "
              << tc.max_episodes_per_candidate << " per candidate) ...\n";
  const auto start = std::chrono::steady_clock::now();
  std::optional<TunedLevels> tuned;
  try {
    tuned = tune_fixed_levels(plan.scenarios, tc);
  } catch (const Cancelled&) {
    interrupt.stop("interrupted while tuning the baseline, before any training: " + o.out + " was left as it was");
  }
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.quiet)
    std::cerr << "tuned baseline: score " << tuned->score << ", success " << tuned->success_percent
              << " % on the training scenarios, " << t << " s\n";
  return tuned;
}

// The trainer the plan continues, or a fresh one after its tuned baseline (so that --fallback
// tuned starts from it); `tuned` is the baseline stored with the policy.
Trainer start_trainer(const TrainOptions& o, TrainingPlan& plan, std::optional<TunedLevels>& tuned,
                      const InterruptScope& interrupt) {
  std::optional<Trainer> trainer;
  if (plan.resumed) {
    tuned = plan.tuned;
    trainer.emplace(std::move(*plan.resumed));
    std::cerr << "resuming " << o.out << " at episode " << trainer->episodes_done() << "\n";
  } else {
    // Nothing to resume yet (a --seeds run killed before this seed's first checkpoint): start.
    if (o.resume) std::cerr << "resume: " << o.out << " does not exist yet: training from the first episode\n";
    tuned = tuned_baseline(o, plan, interrupt);
    if (o.fallback == "tuned") plan.config.q.fallback_levels = tuned->levels;  // the plan made sure there is one
    trainer.emplace(std::move(plan.scenarios), plan.config, o.seed);
  }
  if (plan.validation) trainer->set_validation(std::move(*plan.validation));
  return std::move(*trainer);
}

// One progress line: a bar redrawn in place on a terminal, else every 5 % as lines of a log.
void print_progress(const TrainOptions& o, const Trainer& trainer, double eta_s, bool tty) {
  const std::int64_t done = trainer.episodes_done();
  const Window w = last_100(trainer.history());
  char line[256];
  std::snprintf(line, sizeof line, "episode %lld/%lld  eps %.3f  return(100) %8.2f  success(100) %5.1f%%  ETA %4.0fs",
                static_cast<long long>(done), static_cast<long long>(o.episodes), trainer.history().back().epsilon,
                w.mean_return, 100.0 * w.success, eta_s);
  std::string text = line;
  if (!trainer.validation_history().empty())
    text += "  validation " +
            std::to_string(static_cast<int>(100.0 * trainer.validation_history().back().success_rate + 0.5)) + "%";
  if (!tty) {
    std::cerr << text << "\n";
    return;
  }
  const int width = 24;
  const int filled = static_cast<int>(width * done / std::max<std::int64_t>(1, o.episodes));
  std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(width - filled), '-') << "] " << text << std::flush;
}

// Episodes up to --episodes, with progress, checkpoints and Ctrl-C; returns the wall time in s.
double train_episodes(const TrainOptions& o, Trainer& trainer, const std::optional<TunedLevels>& tuned,
                      const InterruptScope& interrupt) {
  const bool tty = isatty(fileno(stderr)) != 0;
  const std::int64_t first = trainer.episodes_done();
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t line_every = std::max<std::int64_t>(1, o.episodes / 20);
  while (trainer.episodes_done() < o.episodes) {
    trainer.run_episode();
    const std::int64_t done = trainer.episodes_done();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = elapsed / static_cast<double>(done - first) * static_cast<double>(o.episodes - done);
    if (!o.quiet && (tty || done % line_every == 0 || done == o.episodes)) print_progress(o, trainer, eta, tty);
    if (interrupt.requested() && done < o.episodes) {
      write_outputs(trainer, tuned, o.out);
      interrupt.stop("interrupted after " + std::to_string(done) + " of " + std::to_string(o.episodes) + " episodes; " +
                     o.out + " holds them: continue with the same command and --resume");
    }
    if (o.checkpoint_every > 0 && done % o.checkpoint_every == 0 && done < o.episodes)
      write_outputs(trainer, tuned, o.out);
  }
  if (tty && !o.quiet) std::cerr << "\n";
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void print_summary(const TrainOptions& o, const Trainer& trainer, std::int64_t first, double train_s) {
  const Window w = last_100(trainer.history());
  std::cout << "trained   " << trainer.episodes_done() << " episodes (" << trainer.episodes_done() - first
            << " this run) in " << train_s << " s wall\n"
            << "layout    " << layout_name(trainer.config().q.layout) << ", seed " << trainer.seed() << "\n"
            << "visited   " << trainer.learner().tables().visited_state_count() << " of "
            << trainer.learner().tables().state_count() << " states\n"
            << "last 100  success " << 100.0 * w.success << " %, mean return " << w.mean_return << "\n"
            << "memory    " << max_rss_mib() << " MiB max resident\n"
            << "wrote     " << o.out << ", " << o.out << ".curve.csv, " << o.out << ".curve.svg\n";
}

// --seeds: the whole plan checked once here, then one `sfgm train --seed S` process per seed.
void run_seed_trainings(const TrainOptions& o) {
  if (o.seed_given) throw std::runtime_error("--seed and --seeds: give one of them");
  const std::vector<unsigned long long> seeds = parse_seed_list(o.seeds);
  check_seed_plan(o, seeds);
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  if (const int status = run_seeds(seeds, o.out, jobs); status != 0)
    throw CommandFailed("--seeds: a training failed (the first failure's status: " + std::to_string(status) + ")",
                        status);
}

}  // namespace

void run_training(const TrainOptions& o) {
  if (!o.seeds.empty()) return run_seed_trainings(o);
  TrainingPlan plan = plan_training(o);  // every option, file and output checked before any work
  const InterruptScope interrupt;
  std::optional<TunedLevels> tuned;
  Trainer trainer = start_trainer(o, plan, tuned, interrupt);
  const std::int64_t first = trainer.episodes_done();
  const double train_s = train_episodes(o, trainer, tuned, interrupt);
  write_outputs(trainer, tuned, o.out);
  print_summary(o, trainer, first, train_s);
}

}  // namespace sfgm::cli
