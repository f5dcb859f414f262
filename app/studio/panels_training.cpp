// The Training panel: inputs, start / pause / stop, live plots of the learning curve.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/studio/panels.hpp"
#include "app/studio/plot_widget.hpp"

namespace sfgm::studio {
namespace {

// One learning-curve plot with axes and values; `average` > 1 adds a moving average.
void plot(const char* label, const std::vector<float>& values, float height, const char* fmt, int average,
          bool unit_interval, const Color& colour, PlotsDrawn& drawn) {
  PlotStyle style;
  style.title = label;
  style.x_unit = "episode";
  style.value_format = fmt;
  style.height_px = height * ImGui::GetFontSize() / 14.0f;
  style.moving_average = average;
  style.y_unit_interval = unit_interval;
  style.colour = colour;
  drawn[label] = draw_plot(label, values, style);
}

// Each tier's colour in the validation plot; the same tier keeps it whatever the others.
Color tier_colour(const std::string& tier) {
  if (tier == "easy") return {0.30f, 0.85f, 0.95f, 1.0f};    // cyan
  if (tier == "medium") return {1.00f, 0.80f, 0.30f, 1.0f};  // yellow
  if (tier == "hard") return {1.00f, 0.45f, 0.20f, 1.0f};    // orange
  if (tier == "stress") return {0.90f, 0.40f, 0.95f, 1.0f};  // magenta
  return {0.85f, 0.85f, 0.85f, 1.0f};
}

// What the greedy policy is validated on (set before a training starts).
void draw_validation_inputs(TrainingInputs& in) {
  const char* choices[] = {"none", "the training scenarios", "the tier folders", "a folder"};
  ImGui::SetNextItemWidth(200);
  ImGui::Combo("validate on", &in.validate_on, choices, 4);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the greedy policy every 25 episodes, one trial a scenario: the tier folders are\n"
        "scenarios/validation (easy) and scenarios/tiers/{medium,hard,stress}");
  if (in.validate_on == 3) {
    char folder[512];
    std::snprintf(folder, sizeof folder, "%s", in.validate_folder.c_str());
    ImGui::SetNextItemWidth(200);
    if (ImGui::InputText("folder##validate", folder, sizeof folder)) in.validate_folder = folder;
  }
  if (in.validate_on >= 2) {
    ImGui::SetNextItemWidth(120);
    ImGui::InputInt("scenarios a tier", &in.validate_per_tier);
    in.validate_per_tier = std::clamp(in.validate_per_tier, 1, 1000);
  }
}

// The greedy policy's validation success, a curve per tier on the same 0..1 axes.
void draw_validation_plot(const TrainingPlots& plots, PlotsDrawn& drawn) {
  if (plots.validation_success.empty()) return;
  PlotStyle style;
  style.title = "validation success";
  style.x_unit = "episode";
  style.height_px = 70.0f * ImGui::GetFontSize() / 14.0f;
  style.y_unit_interval = true;
  style.x_first = plots.validation_every;  // measured after every validation_every-th episode
  style.x_step = plots.validation_every;
  std::vector<PlotSeries> series;
  for (const ValidationCurve& c : plots.validation_tiers) series.push_back({c.tier, c.success, tier_colour(c.tier)});
  drawn["validation success"] = draw_plot("validation", series, style);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s every %d episodes", plots.validation_on.c_str(), plots.validation_every);
  ImGui::PopStyleColor();
}

}  // namespace

void draw_training_panel(TrainingInputs& in, const TrainingPlots& plots, TrainingPhase phase,
                         std::int64_t target_episodes, bool has_trained, Actions& actions, PlotsDrawn& drawn,
                         const std::function<void()>& kept_episodes) {
  const bool active = phase == TrainingPhase::running || phase == TrainingPhase::paused;
  ImGui::BeginDisabled(active);
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("episodes", &in.episodes, 10, 100);
  in.episodes = std::clamp(in.episodes, 1, 100000);
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("seed##training", &in.seed);
  ImGui::SetNextItemWidth(120);
  ImGui::InputDouble("epsilon start", &in.epsilon_start, 0.05, 0.1, "%.3f");
  ImGui::SetNextItemWidth(120);
  ImGui::InputDouble("epsilon decay", &in.epsilon_decay, 0.001, 0.01, "%.4f");
  ImGui::SetNextItemWidth(120);
  ImGui::InputDouble("epsilon min", &in.epsilon_min, 0.01, 0.05, "%.3f");
  in.epsilon_start = std::clamp(in.epsilon_start, 0.0, 1.0);
  in.epsilon_decay = std::clamp(in.epsilon_decay, 0.5, 1.0);
  in.epsilon_min = std::clamp(in.epsilon_min, 0.0, 1.0);
  const char* layouts[] = {"per parameter (12 tables)", "joint (1 table)"};
  ImGui::SetNextItemWidth(200);
  ImGui::Combo("layout", &in.layout, layouts, 2);
  ImGui::Checkbox("the three training scenarios", &in.training_set);
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("show every n-th", &in.show_every);
  in.show_every = std::clamp(in.show_every, 0, 10000);
  ImGui::Checkbox("show the training live in the viewport", &in.view_live);
  ImGui::BeginDisabled(active || !in.view_live);
  int watch = in.play_whole ? 1 : 0;
  ImGui::RadioButton("latest frame", &watch, 0);
  ImGui::SameLine();
  ImGui::RadioButton("play each shown episode (training waits)", &watch, 1);
  in.play_whole = watch == 1;
  ImGui::EndDisabled();

  if (!active) {
    if (ImGui::Button("Start")) actions.request(Command::start_training);
  } else {
    if (phase == TrainingPhase::running ? ImGui::Button("Pause") : ImGui::Button("Resume"))
      actions.request(phase == TrainingPhase::running ? Command::pause_training : Command::resume_training);
    ImGui::SameLine();
    if (ImGui::Button("Stop")) actions.request(Command::stop_training);
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(!has_trained);
  if (ImGui::Button("Drive with it")) actions.request(Command::use_trained_policy);
  ImGui::SameLine();
  if (ImGui::Button("Save policy")) actions.save_policy = std::string("studio.policy");
  ImGui::EndDisabled();

  const char* phase_name = phase == TrainingPhase::running    ? "running"
                           : phase == TrainingPhase::paused   ? "paused"
                           : phase == TrainingPhase::finished ? "finished"
                                                              : "idle";
  const double done = static_cast<double>(plots.summaries.size());
  const double total = std::max<double>(1.0, static_cast<double>(target_episodes));
  char progress[64];
  std::snprintf(progress, sizeof progress, "%s: %zu / %lld episodes", phase_name, plots.summaries.size(),
                static_cast<long long>(target_episodes));
  ImGui::ProgressBar(static_cast<float>(done / total), ImVec2(-1, 0), progress);
  if (!plots.summaries.empty()) {
    double wall = 0.0;
    for (const EpisodeSummary& s : plots.summaries) wall += s.wall_time_s;
    ImGui::TextDisabled("%.1f episodes/s of core time", done / std::max(wall, 1e-9));
  }
  if (kept_episodes) kept_episodes();
  // What the validation plays, beside its plot (set before a training starts).
  ImGui::BeginDisabled(active);
  draw_validation_inputs(in);
  ImGui::EndDisabled();
  draw_validation_plot(plots, drawn);  // first: what the policy would do, not the exploring episodes
  // Return per episode with its mean over the last 50; the training success rate over the
  // same window; epsilon; steps.
  plot("return", plots.returns, 90, "%.1f", 50, false, {0.55f, 0.75f, 1.0f, 1.0f}, drawn);
  plot("success (last 50)", plots.success_rate, 70, "%.2f", 0, true, {0.40f, 0.90f, 0.50f, 1.0f}, drawn);
  plot("epsilon", plots.epsilon, 60, "%.3f", 0, false, {0.85f, 0.85f, 0.85f, 1.0f}, drawn);
  plot("steps", plots.steps, 70, "%.0f", 50, false, {0.95f, 0.65f, 0.35f, 1.0f}, drawn);
}

int draw_kept_training_episodes(const std::vector<std::shared_ptr<const TrainingRecording>>& kept,
                                std::size_t kept_bytes, bool training_active) {
  if (kept.empty()) return -1;
  char title[96];
  std::snprintf(title, sizeof title, "Kept episodes: %zu (%.1f MB)###kept", kept.size(),
                static_cast<double>(kept_bytes) / 1e6);
  if (!ImGui::CollapsingHeader(title)) return -1;
  ImGui::TextDisabled(training_active ? "the last 200 and every 100th; a click pauses the training and plays it at 1x"
                                      : "the last 200 and every 100th, also in the Episodes list");
  int picked = -1;
  if (ImGui::BeginChild("##kept_list", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 8.0f), true)) {
    for (std::size_t i = kept.size(); i-- > 0;) {
      const EpisodeSummary& s = kept[i]->summary;
      char label[128];
      std::snprintf(label, sizeof label, "ep %lld  %s  %s  %.1f s##%zu", static_cast<long long>(s.episode + 1),
                    s.scenario.c_str(), status_name(s.status), kept[i]->trajectory.end_time_s, i);
      if (ImGui::Selectable(label)) picked = static_cast<int>(i);
    }
  }
  ImGui::EndChild();
  return picked;
}

}  // namespace sfgm::studio
