// Side by side (G, Simulation menu, --ghosts): the live episode's trial run at once by the
// other parameter sources, drawn as ghosts, with their metrics next to the live one's in the
// Compare tab.
#include <imgui.h>

#include <cmath>

#include "app/studio/studio_app.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/policy_io.hpp"
#include "core/learn/metrics.hpp"

namespace sfgm::studio {
namespace {

const Color kGhostColours[] = {{0.40f, 0.75f, 1.00f, 1.0f}, {1.00f, 0.45f, 0.85f, 1.0f}, {0.75f, 1.00f, 0.35f, 1.0f}};

double episode_return(const Trajectory& t) {
  double sum = 0.0;
  for (const Frame& f : t.frames) sum += f.reward.total();
  return sum;
}

}  // namespace

void Studio::toggle_ghosts() {
  if (ghosts_.active()) {
    ghosts_.clear();
    notify("side by side off");
    return;
  }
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
  std::vector<GhostSource> sources;
  const bool live_is_mid = policies_.in_use.learner == nullptr;
  if (!live_is_mid) sources.push_back({"fixed (mid levels)", fixed_mid_levels(), {}});
  if (policy && (live_is_mid || policies_.in_use.learner.get() != &policy->learner))
    sources.push_back({"policy",
                       std::make_shared<GreedyPolicySource>(std::shared_ptr<const QLearner>(policy, &policy->learner)),
                       {}});
  if (policy && policy->tuned_baseline)
    sources.push_back(
        {"tuned fixed", std::make_shared<FixedSource>(Decision::of_levels(policy->tuned_baseline->levels)), {}});
  for (std::size_t i = 0; i < sources.size(); ++i) sources[i].colour = kGhostColours[i % 3];
  if (sources.empty()) {
    notify("side by side needs another parameter source (a policy)");
    return;
  }
  ghosts_.set_sources(std::move(sources));
  ghosts_.follow(*live_);
  notify("side by side: " + std::to_string(ghosts_.runs().size()) + " ghost(s) on the same trial");
}

void Studio::draw_compare_panel() {
  if (!ghosts_.active()) {
    ImGui::TextWrapped(
        "Side by side (G) runs the live episode's very trial (scenario and seed) with the other "
        "parameter sources at once and draws them as ghosts.");
    if (ImGui::Button("Start side by side (G)")) toggle_ghosts();
    return;
  }
  struct Column {
    std::string name;
    const Trajectory* t;
    Color colour;
  };
  ImGui::TextDisabled("live: %s", live_->source_name().c_str());
  std::vector<Column> columns{{"live", &live_->trajectory(), palette_.robot}};
  for (const GhostRun& g : ghosts_.runs()) columns.push_back({g.source.name, &g.sim->trajectory(), g.source.colour});
  std::vector<EpisodeMetrics> m;
  for (const Column& c : columns) m.push_back(compute_metrics(*c.t));
  const int n = static_cast<int>(columns.size());
  if (!ImGui::BeginTable("compare", n + 1, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
  ImGui::TableSetupColumn("metric", ImGuiTableColumnFlags_WidthStretch, 1.3f);
  for (const Column& c : columns) ImGui::TableSetupColumn(c.name.c_str(), ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("metric");
  for (const Column& c : columns) {
    ImGui::TableNextColumn();
    ImGui::TextColored(ImVec4(c.colour.r, c.colour.g, c.colour.b, 1.0f), "%s", c.name.c_str());
  }
  auto row = [&](const char* label, auto&& cell) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(label);
    for (int i = 0; i < n; ++i) {
      ImGui::TableNextColumn();
      cell(static_cast<std::size_t>(i));
    }
  };
  row("outcome", [&](std::size_t i) { ImGui::TextUnformatted(m[i].status.c_str()); });
  row("time (s)", [&](std::size_t i) { ImGui::Text("%.1f", m[i].time_s); });
  row("path (m)", [&](std::size_t i) { ImGui::Text("%.2f", m[i].path_length_m); });
  row("smoothness", [&](std::size_t i) { ImGui::Text("%d", m[i].smoothness); });
  row("nearest (m)", [&](std::size_t i) {
    if (std::isfinite(m[i].min_person_distance_m))
      ImGui::Text("%.2f", m[i].min_person_distance_m);
    else
      ImGui::TextDisabled("-");
  });
  row("intimate (s)", [&](std::size_t i) { ImGui::Text("%.1f", m[i].intimate_time_s); });
  row("personal (s)", [&](std::size_t i) { ImGui::Text("%.1f", m[i].personal_time_s); });
  row("partner dist (m)", [&](std::size_t i) { ImGui::Text("%.2f", m[i].partner_distance_mean_m); });
  row("partner comfort", [&](std::size_t i) { ImGui::Text("%.0f %%", 100.0 * m[i].partner_comfort_share); });
  row("collisions", [&](std::size_t i) {
    int total = 0;
    for (const auto& kv : m[i].collisions_by_kind) total += kv.second;
    ImGui::Text("%d", total);
  });
  row("return", [&](std::size_t i) { ImGui::Text("%.1f", episode_return(*columns[i].t)); });
  row("frames", [&](std::size_t i) { ImGui::Text("%zu", columns[i].t->frames.size()); });
  ImGui::EndTable();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(
      "Same scenario and seed; nearest: the closest person, centre to centre; a drag on the live "
      "episode holds the ghosts' person too.");
  ImGui::PopStyleColor();
  if (ImGui::Button("Stop side by side (G)")) toggle_ghosts();
}

nlohmann::json Studio::ghosts_info() const {
  nlohmann::json out = nlohmann::json::array();
  for (const GhostRun& g : ghosts_.runs()) {
    const std::size_t n = g.sim->frame_count();
    const Frame& f = g.sim->frame(std::min(view_.cursor, n - 1));
    out.push_back({{"source", g.source.name},
                   {"frames", g.sim->trajectory().frames.size()},
                   {"status", status_name(g.sim->status())},
                   {"frame_index", f.index},
                   {"robot", {f.robot.position.x(), f.robot.position.y(), f.robot.heading_rad}}});
  }
  return out;
}

}  // namespace sfgm::studio
