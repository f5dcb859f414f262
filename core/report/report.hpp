#pragma once
// Text outputs of training and evaluation: learning curve (CSV + SVG), trials.csv,
// report.md with Table III's columns beside the paper's figures, and one SVG per scenario
// with the trajectories of every trial. Pure functions returning the file contents.
#include <optional>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/learn/evaluation.hpp"
#include "core/learn/paired_comparison.hpp"
#include "core/learn/trainer.hpp"
#include "core/learn/tuning.hpp"

namespace sfgm {

std::string learning_curve_csv(const std::vector<EpisodeSummary>& history);
// Return of eq. (21) (moving mean over 50 episodes), success rate over the last 100 and
// epsilon against the episode.
std::string learning_curve_svg(const std::vector<EpisodeSummary>& history);

// With `heading_smoothness`, two more columns: heading_change_mean_deg, heading_change_std_deg.
std::string trials_csv(const std::vector<TrialResult>& trials, bool heading_smoothness = false);

// The paper's Table III row for a test scenario, matched by name: "narrow" -> (c),
// "outdoor" -> (b), "indoor" -> (a).
struct PaperRow {
  std::string label;
  double smoothness_mean, smoothness_std, success_percent, time_s;
};
std::optional<PaperRow> paper_row_for(const std::string& scenario_name);

struct ReportContext {
  std::string policy_file;
  std::string policy_summary;  // layout, episodes, visited states ...
  std::optional<TunedLevels> tuned;
  EvaluationConfig evaluation;
  std::vector<std::string> scenario_files;
  std::vector<std::string> figure_files;  // relative to the report
  std::string command;
  std::vector<PairedComparison> paired;  // ql-sfgm against each baseline, trial by trial
};
std::string report_markdown(const std::vector<MethodSummary>& summaries, const ReportContext& context);

// Obstacles, goal, start, and every trial's robot path coloured by method (partner paths
// thin); a legend names the methods.
std::string scenario_svg(const Scenario& scenario, const std::vector<TrialResult>& trials);

}  // namespace sfgm
