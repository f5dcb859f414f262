// Side by side (G, Simulation menu, --ghosts): the live episode's trial run at once by the
// other parameter sources, drawn as ghosts, with their metrics next to the live one's in the
// Compare tab; or a kept training episode's trial run by the tuned fixed set and the mid levels.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "app/studio/studio_app.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/policy_io.hpp"
#include "core/learn/metrics.hpp"

namespace sfgm::studio {
namespace {

// One source's column of the Compare table.
struct Column {
  std::string name;
  const Trajectory* t;
  Color colour;
};

void header_row(const std::vector<Column>& columns, std::vector<FrameReport::HeaderDrawn>& drawn) {
  drawn.clear();
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("metric");
  for (const Column& c : columns) {
    // Wrapped in its column: a source's whole name, never cut.
    ImGui::TableNextColumn();
    const float cell_w = ImGui::GetContentRegionAvail().x;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(c.colour.r, c.colour.g, c.colour.b, 1.0f));
    ImGui::TextWrapped("%s", c.name.c_str());
    ImGui::PopStyleColor();
    drawn.push_back({c.name, ImGui::CalcTextSize(c.name.c_str()).x, cell_w, ImGui::GetItemRectSize().y,
                     ImGui::GetTextLineHeight()});
  }
}

void outcome_row(const std::vector<EpisodeMetrics>& m) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("outcome");
  for (const EpisodeMetrics& e : m) {
    ImGui::TableNextColumn();
    if (e.status == "success")
      ImGui::TextColored(ImVec4(0.45f, 0.95f, 0.5f, 1.0f), "%s", e.status.c_str());
    else
      ImGui::TextUnformatted(e.status.c_str());
  }
}

constexpr std::size_t kWholeEpisode = static_cast<std::size_t>(-1);

// A kept training episode's name without its scenario and outcome: "training ep 12" (with
// "(run 2)" for a second training's), from its label "training ep 12 [(run 2) ]SCENARIO: STATUS".
std::string training_column_name(const SessionEpisode& e) {
  const std::size_t at = e.label.find(" " + e.recording->scenario.name);
  return at == std::string::npos ? e.label.substr(0, e.label.find(':')) : e.label.substr(0, at);
}

double reward_sum(const Trajectory& t) {
  double sum = 0.0;
  for (const Frame& f : t.frames) sum += f.reward.total();
  return sum;
}

// Each ghost shown or hidden by its source (also Shift+1..3 and the Simulation menu); a hidden
// one keeps running, so its column stays.
void draw_ghost_checkboxes(GhostRuns& ghosts) {
  const char* sources[] = {kGhostMidLevels, kGhostPolicy, kGhostTuned};
  for (const GhostRun& g : ghosts.runs()) {
    bool on = ghosts.shown(g.source.name);
    const Color& c = g.source.colour;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(c.r, c.g, c.b, 1.0f));
    if (ImGui::Checkbox(("show " + g.source.name + "##ghost").c_str(), &on)) ghosts.set_shown(g.source.name, on);
    ImGui::PopStyleColor();
    for (int k = 0; k < 3; ++k)
      if (ImGui::IsItemHovered() && g.source.name == sources[k])
        ImGui::SetTooltip("the ghost drawn in the viewport and named in the legend (Shift+%d)", k + 1);
  }
}

}  // namespace

std::shared_ptr<const Policy> Studio::ghost_policy() {
  // The policy: the one loaded, else the shipped one (it also keeps the tuned fixed levels).
  std::shared_ptr<const Policy> policy = policies_.loaded;
  if (!policy) {
    try {
      policy = std::make_shared<Policy>(load_policy(sfgm::data_dir() / "assets" / "ql-sfgm.policy"));
      policies_.loaded = policy;
    } catch (const std::exception& e) {
      notify(std::string("no policy for the ghosts: ") + e.what());
    }
  }
  return policy;
}

std::vector<GhostSource> Studio::ghost_sources() {
  const std::shared_ptr<const Policy> policy = ghost_policy();
  // Every source but the one driving the live episode; each keeps its colour whatever the others.
  std::vector<GhostSource> sources;
  const bool live_is_mid = policies_.in_use.learner == nullptr;
  if (!live_is_mid) sources.push_back({kGhostMidLevels, fixed_mid_levels(), ghost_colour(kGhostMidLevels)});
  if (policy && (live_is_mid || policies_.in_use.learner.get() != &policy->learner))
    sources.push_back({kGhostPolicy,
                       std::make_shared<GreedyPolicySource>(std::shared_ptr<const QLearner>(policy, &policy->learner)),
                       ghost_colour(kGhostPolicy)});
  if (policy && policy->tuned_baseline)
    sources.push_back({kGhostTuned, std::make_shared<FixedSource>(Decision::of_levels(policy->tuned_baseline->levels)),
                       ghost_colour(kGhostTuned)});
  return sources;
}

void Studio::refresh_ghosts() {
  // The live episode changed hands (Drive with ...): the ghosts are the other sources again
  // (a kept training episode's ghosts do not depend on who drives the live one).
  if (!ghosts_.active() || ghost_episode_) return;
  std::vector<GhostSource> sources = ghost_sources();
  if (sources.empty()) {
    ghosts_.clear();
    return;
  }
  ghosts_.set_sources(std::move(sources));
  ghosts_.follow(*live_);
}

std::optional<std::size_t> Studio::shown_training_episode() const {
  if (view_.source != ViewSource::episode) return std::nullopt;
  for (const auto& entry : training_.listed)
    if (entry.second == view_.episode && entry.second < session_.episodes.size()) return entry.second;
  return std::nullopt;
}

std::vector<GhostSource> Studio::training_ghost_sources(std::string& note) {
  // A training in the studio tunes no baseline of its own: the tuned set is the policy file's.
  std::vector<GhostSource> sources{{kGhostMidLevels, fixed_mid_levels(), ghost_colour(kGhostMidLevels)}};
  const std::shared_ptr<const Policy> policy = ghost_policy();
  if (policy && policy->tuned_baseline)
    sources.push_back({kGhostTuned, std::make_shared<FixedSource>(Decision::of_levels(policy->tuned_baseline->levels)),
                       ghost_colour(kGhostTuned)});
  else
    note = policy ? "no tuned ghost: the policy has no tuned set" : "no tuned ghost: no policy could be read";
  return sources;
}

void Studio::start_training_ghosts(std::size_t episode) {
  std::string note;
  ghosts_.set_sources(training_ghost_sources(note));
  ghost_episode_ = episode;
  follow_ghost_trial();
  const SessionEpisode& e = session_.episodes[episode];
  std::string names;
  for (const GhostRun& g : ghosts_.runs()) names += (names.empty() ? "" : " and ") + g.source.name;
  const std::string of = training_column_name(e);
  // The reason first, without the seed (the Inspector shows it): the line fits the viewport.
  if (!note.empty())
    notify(note + " (side by side on " + of + ": " + names + ")");
  else
    notify("side by side on " + of + ": " + names + " on its trial (seed " +
           std::to_string(e.recording->trajectory.seed) + ")");
}

void Studio::follow_ghost_trial() {
  if (!ghost_episode_) return;
  const RecordedEpisode& r = *session_.episodes[*ghost_episode_].recording;
  ghosts_.follow_trial(r.scenario, r.trajectory.seed);
}

void Studio::follow_ghosts() {
  if (!ghosts_.active()) return;
  // The view went from the live episode to a kept training episode, from one kept episode to
  // another or back: the ghosts run the trial shown (the live one's when none is).
  const std::optional<std::size_t> kept = shown_training_episode();
  if (kept && kept != ghost_episode_) {
    start_training_ghosts(*kept);
  } else if (!kept && ghost_episode_ && view_.source == ViewSource::live) {
    ghost_episode_.reset();
    std::vector<GhostSource> sources = ghost_sources();
    if (sources.empty()) {
      ghosts_.clear();
      return;
    }
    ghosts_.set_sources(std::move(sources));
  }
  if (ghost_episode_)
    follow_ghost_trial();
  else
    ghosts_.follow(*live_);
}

bool Studio::ghosts_in_view() const {
  if (!ghosts_.active()) return false;
  if (ghost_episode_) return view_.source == ViewSource::episode && view_.episode == *ghost_episode_;
  return view_.source == ViewSource::live;
}

void Studio::toggle_ghosts() {
  if (ghosts_.active()) {
    ghosts_.clear();
    ghost_episode_.reset();
    notify("side by side off");
    return;
  }
  if (const std::optional<std::size_t> kept = shown_training_episode()) {
    start_training_ghosts(*kept);
    return;
  }
  std::vector<GhostSource> sources = ghost_sources();
  if (sources.empty()) {
    notify("side by side needs another parameter source (a policy)");
    return;
  }
  ghosts_.set_sources(std::move(sources));
  ghosts_.follow(*live_);
  notify("side by side: " + std::to_string(ghosts_.runs().size()) + " ghost(s) on the same trial");
}

void Studio::draw_compare_first_column_note(const std::string& first, bool kept_episode) const {
  if (!kept_episode) {
    ImGui::TextDisabled("live: %s", live_->source_name().c_str());
    return;
  }
  ImGui::PushTextWrapPos(0.0f);  // the panel's width: the sentence is longer than a narrow panel
  ImGui::TextDisabled("%s: the training's exploring policy; the ghosts on its scenario and seed", first.c_str());
  ImGui::PopTextWrapPos();
}

void Studio::draw_compare_panel() {
  if (!ghosts_.active()) {
    draw_compare_intro();
    return;
  }
  // The first column: the live episode, or the kept training episode whose trial the ghosts run.
  const SessionEpisode* kept = ghost_episode_ ? &session_.episodes[*ghost_episode_] : nullptr;
  const std::string first = kept != nullptr ? training_column_name(*kept) : std::string("live");
  draw_compare_first_column_note(first, kept != nullptr);
  draw_ghost_checkboxes(ghosts_);
  // Stepped back, every column is cut at the frame shown: the table describes that frame, not
  // the live head (nor the ghosts' ends).
  const std::size_t end = compare_end();
  std::vector<Trajectory> prefixes;
  prefixes.reserve(ghosts_.runs().size() + 1);
  auto cut = [&](const Trajectory& t) -> const Trajectory* {
    if (end >= t.frames.size()) return &t;
    prefixes.push_back(trajectory_prefix(t, end));
    return &prefixes.back();
  };
  if (end != kWholeEpisode) ImGui::TextDisabled("up to frame %zu (the frame shown)", end - 1);
  std::vector<Column> columns{
      {first, cut(kept != nullptr ? kept->recording->trajectory : live_->trajectory()), scene_.palette.robot}};
  for (const GhostRun& g : ghosts_.runs())
    columns.push_back({g.source.name, cut(g.sim->trajectory()), g.source.colour});
  std::vector<EpisodeMetrics> m;
  for (const Column& c : columns) m.push_back(compute_metrics(*c.t));
  const int n = static_cast<int>(columns.size());
  if (!ImGui::BeginTable("compare", n + 1, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
  ImGui::TableSetupColumn("metric", ImGuiTableColumnFlags_WidthStretch, 1.3f);
  for (const Column& c : columns) ImGui::TableSetupColumn(c.name.c_str(), ImGuiTableColumnFlags_WidthStretch, 1.0f);
  header_row(columns, report_.compare_headers);
  // One row: each column's value; the best one (by `better`: +1 more is better, -1 less is,
  // 0 no order) is drawn green with a star (each of them on a tie) when the columns differ.
  auto row = [&](const char* label, const char* format, int better, auto&& value, const char* tip = nullptr) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(value(static_cast<std::size_t>(i)));
    std::size_t best = v.size();
    if (better != 0) {
      bool differ = false;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i])) continue;
        if (best == v.size() || better * (v[i] - v[best]) > 0) best = i;
        differ = differ || (i > 0 && v[i] != v[0]);
      }
      if (!differ) best = v.size();
    }
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(label);
    if (tip != nullptr && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    for (std::size_t i = 0; i < v.size(); ++i) {
      ImGui::TableNextColumn();
      char text[32] = "-";
      if (std::isfinite(v[i])) std::snprintf(text, sizeof text, format, v[i]);
      if (best < v.size() && v[i] == v[best]) {  // ties: each best one
        ImGui::TextColored(ImVec4(0.45f, 0.95f, 0.5f, 1.0f), "%s *", text);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("the best of the sources");
      } else if (std::isfinite(v[i])) {
        ImGui::TextUnformatted(text);
      } else {
        ImGui::TextDisabled("-");
      }
    }
    report_.compare_best.emplace_back(label, best < columns.size() ? columns[best].name : std::string());
  };
  report_.compare_best.clear();
  outcome_row(m);
  row("time (s)", "%.1f", -1, [&](std::size_t i) { return m[i].time_s; });
  row("path (m)", "%.2f", -1, [&](std::size_t i) { return m[i].path_length_m; });
  row(
      "smoothness", "%.0f", -1, [&](std::size_t i) { return static_cast<double>(m[i].smoothness); },
      "sudden turns (Sec. IV-D): fewer is smoother");
  row("nearest (m)", "%.2f", +1, [&](std::size_t i) { return m[i].min_person_distance_m; });
  row("intimate (s)", "%.1f", -1, [&](std::size_t i) { return m[i].intimate_time_s; });
  row("personal (s)", "%.1f", -1, [&](std::size_t i) { return m[i].personal_time_s; });
  row("partner dist (m)", "%.2f", 0, [&](std::size_t i) { return m[i].partner_distance_mean_m; });
  row("partner comfort", "%.0f %%", +1, [&](std::size_t i) { return 100.0 * m[i].partner_comfort_share; });
  row("collisions", "%.0f", -1, [&](std::size_t i) {
    int total = 0;
    for (const auto& kv : m[i].collisions_by_kind) total += kv.second;
    return static_cast<double>(total);
  });
  row(
      "reward sum", "%.1f", +1, [&](std::size_t i) { return reward_sum(*columns[i].t); },
      "the plain sum of the step rewards of eq. (19)-(20), r_success included; the Training tab's\n"
      "\"return\" is eq. (21)'s discounted return of a training episode, another quantity");
  row("frames", "%.0f", 0, [&](std::size_t i) { return static_cast<double>(columns[i].t->frames.size()); });
  ImGui::EndTable();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(
      "Same scenario and seed; * marks the best source of a row; nearest: the closest person, centre "
      "to centre; a drag on the live episode holds the ghosts' person too.");
  ImGui::PopStyleColor();
  if (ImGui::Button("Stop side by side (G)")) toggle_ghosts();
}

void Studio::draw_compare_intro() {
  ImGui::TextWrapped(
      "Side by side (G) runs the live episode's very trial (scenario and seed) with the other "
      "parameter sources at once and draws them as ghosts; on a kept training episode, the tuned "
      "fixed set and the mid levels on that episode's trial.");
  if (ImGui::Button("Start side by side (G)")) toggle_ghosts();
}

std::size_t Studio::live_cursor() const {
  const std::size_t head = live_->frame_count() - 1;
  return view_.source == ViewSource::live ? std::min(view_.cursor, head) : head;
}

std::size_t Studio::compare_end() const {
  if (ghost_episode_) {  // a kept training episode: cut at its frame shown
    const std::size_t frames = session_.episodes[*ghost_episode_].recording->trajectory.frames.size();
    return ghosts_in_view() && view_.cursor + 1 < frames ? view_.cursor + 1 : kWholeEpisode;
  }
  return live_cursor() + 1 < live_->frame_count() ? live_cursor() + 1 : kWholeEpisode;
}

}  // namespace sfgm::studio
