// The inspector (state, parameters, forces, reward, metrics of the frame shown) and the
// Q-values of its state with eq. (18)'s probabilities and the state coverage.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/panels.hpp"

namespace sfgm::studio {
namespace {

const char* segment_name(const char* prefix, int segment, char* buffer, std::size_t size) {
  if (segment < 0) return "none";
  std::snprintf(buffer, size, "%s%d", prefix, segment);
  return buffer;
}

std::string zones_name(const char* prefix, const std::vector<int>& zones) {
  if (zones.empty()) return "none";
  std::string s;
  for (int z : zones) {
    if (!s.empty()) s += '+';
    s += prefix;
    s += std::to_string(z);
  }
  return s;
}

void row(const char* name, const char* fmt, double value) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(name);
  ImGui::TableNextColumn();
  ImGui::Text(fmt, value);
}

void row_text(const char* name, const std::string& value, const char* key = nullptr) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(name);
  if (key != nullptr && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", key);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(value.c_str());
  if (key != nullptr && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", key);
}

bool begin_table(const char* id) {
  return ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp);
}

ImU32 heat(float t) {
  // Dark blue (low) -> teal -> yellow (high).
  t = std::clamp(t, 0.0f, 1.0f);
  const float r = std::clamp(1.6f * t - 0.4f, 0.0f, 1.0f);
  const float g = std::clamp(0.15f + 0.8f * t, 0.0f, 1.0f);
  const float b = std::clamp(0.55f - 0.45f * t, 0.0f, 1.0f);
  return ImGui::ColorConvertFloat4ToU32(ImVec4(r, g, b, 1.0f));
}

}  // namespace

// What each state code means (core/model/state.cpp, Fig. 3 and Table I), for the hover key.
constexpr const char* kPartnerZoneKey =
    "p: where the partner is (Fig. 3b)\n"
    "p0 nearer than the near radius\n"
    "p1 in the comfort band, behind the robot (bearing over 90 deg)\n"
    "p2 farther than the far radius\n"
    "p3 in the comfort band, ahead or beside (bearing up to 90 deg)\n"
    "none: the partner is not seen";
constexpr const char* kMovementKey =
    "b: how the partner moves relative to the robot (Fig. 3c)\n"
    "b0 towards the robot\nb1 across\nb2 away from it\nnone: standing still";
constexpr const char* kHeadKey =
    "f: where the partner's head points (Fig. 3c)\n"
    "f0 at the robot\nf1 to its left\nf2 to its right\nf3 away from it";
constexpr const char* kHeadingKey =
    "h: the robot's heading against the goal's direction (Fig. 3d)\n"
    "h0 within the tolerance\nh1 the goal is to the left\nh2 the goal is to the right";
constexpr const char* kStaticKey =
    "s: the static-obstacle zones the LRF finds occupied (Fig. 3e, Table I)\n"
    "s0 left, s1 front-left, s4 front, s2 front-right, s3 right";
constexpr const char* kDynamicKey =
    "d: the zones with a person in them (Fig. 3f, Table I)\n"
    "d0 left, d1 front-left, d4 front, d2 front-right, d3 right";

std::vector<HelpRow> state_code_help() {
  // The same key the Inspector's state rows show on hover, one row per feature, for the F1 help.
  const std::pair<const char*, const char*> keys[] = {{"p0..p3", kPartnerZoneKey}, {"b0..b2", kMovementKey},
                                                      {"f0..f3", kHeadKey},        {"h0..h2", kHeadingKey},
                                                      {"s0..s4", kStaticKey},      {"d0..d4", kDynamicKey}};
  std::vector<HelpRow> rows;
  for (const auto& [codes, key] : keys) {
    std::string what = key;
    for (char& c : what)
      if (c == '\n') c = ';';
    rows.push_back({std::string("state ") + codes, what});
  }
  return rows;
}

namespace {

// The state x of eq. 16-17 and its segments (Table I).
void inspect_state(const Frame& f) {
  if (ImGui::CollapsingHeader("State (eq. 16-17)", ImGuiTreeNodeFlags_DefaultOpen)) {
    const StateFeatures s = decode_state(f.state_index);
    ImGui::TextDisabled("hover a row for the key of its codes (also in F1)");
    char b[16];
    if (begin_table("state")) {
      row("state index x", "%.0f", f.state_index);
      row_text("partner position p", segment_name("p", s.partner_zone, b, sizeof b), kPartnerZoneKey);
      row_text("partner movement b", segment_name("b", s.partner_movement, b, sizeof b), kMovementKey);
      row_text("partner head f", segment_name("f", s.partner_head, b, sizeof b), kHeadKey);
      row_text("robot heading h", segment_name("h", s.robot_heading, b, sizeof b), kHeadingKey);
      row_text("static zones s", zones_name("s", s.static_zones), kStaticKey);
      row_text("dynamic zones d", zones_name("d", s.dynamic_zones), kDynamicKey);
      ImGui::EndTable();
    }
  }
}

// The parameters in force and the levels chosen.
void inspect_parameters(const Frame& f) {
  if (ImGui::CollapsingHeader("Parameters in force", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::BeginTable("params", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
      for (std::size_t i = 0; i < kParameterCount; ++i) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(std::string(parameter_name(parameter_at(i))).c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", f.parameters.get(parameter_at(i)));
        ImGui::TableNextColumn();
        if (f.levels[i] > 0)
          ImGui::TextDisabled("level %d", f.levels[i]);
        else
          ImGui::TextDisabled("-");
      }
      ImGui::EndTable();
    }
  }
}

// Each force term of eq. 1-15 and the partner features.
void inspect_forces(const Frame& f) {
  if (ImGui::CollapsingHeader("Forces (eq. 1-15)", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (begin_table("forces")) {
      for (std::size_t i = 0; i < kForceTermCount; ++i) {
        const Vec2 v = force_term_vector(f.forces, force_term_at(i));
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(force_term_name(force_term_at(i)));
        ImGui::TableNextColumn();
        ImGui::Text("%8.2f N  at %4.0f deg", v.norm(), angle_of(v) * 180.0 / kPi);
      }
      row("rho (m)", "%.2f", f.partner_features.rho_m);
      row("alpha (deg)", "%.1f", f.partner_features.alpha_rad * 180.0 / kPi);
      row("beta (deg)", "%.1f", f.partner_features.beta_rad * 180.0 / kPi);
      row("forward (m/s)", "%.2f", f.robot_forward_mps);
      row("turn (deg/s)", "%.1f", f.robot_turn_rps * 180.0 / kPi);
      ImGui::EndTable();
    }
  }
}

// The reward terms of eq. 19-20 of the steps into and from the frame.
void inspect_reward(const ShownReward& reward) {
  if (ImGui::CollapsingHeader("Reward (eq. 19-20)", ImGuiTreeNodeFlags_DefaultOpen)) {
    // A frame's reward rates the step from it to the next; the step into the frame shown is
    // the previous frame's. The live head has not stepped yet: only the step into it exists.
    const RewardTerms* into = reward.into;
    const RewardTerms* from = reward.from;
    if (ImGui::BeginTable("reward", 3, ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableSetupColumn("term");
      ImGui::TableSetupColumn("step into this frame");
      ImGui::TableSetupColumn(from != nullptr ? "step from it" : "step from it (not yet)");
      ImGui::TableHeadersRow();
      auto term = [&](const char* name, double RewardTerms::*member) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(name);
        ImGui::TableNextColumn();
        if (into != nullptr)
          ImGui::Text("%.3f", into->*member);
        else
          ImGui::TextDisabled("-");
        ImGui::TableNextColumn();
        if (from != nullptr)
          ImGui::Text("%.3f", from->*member);
        else
          ImGui::TextDisabled("-");
      };
      term("r_theta", &RewardTerms::r_theta);
      term("r_kappa", &RewardTerms::r_kappa);
      term("r_h", &RewardTerms::r_h);
      term("r_partner", &RewardTerms::r_partner);
      term("r_success", &RewardTerms::r_success);
      term("r_turn", &RewardTerms::r_turn);
      term("r_lag", &RewardTerms::r_lag);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted("total");
      ImGui::TableNextColumn();
      if (into != nullptr) ImGui::Text("%.3f", into->total());
      ImGui::TableNextColumn();
      if (from != nullptr) ImGui::Text("%.3f", from->total());
      ImGui::EndTable();
    }
  }
}

// The episode's metrics up to the frame.
void inspect_metrics(const MetricsCache& metrics) {
  if (ImGui::CollapsingHeader("Metrics so far") && metrics.valid) {
    const EpisodeMetrics& m = metrics.metrics;
    if (begin_table("metrics")) {
      row_text("status", m.status);
      row("time (s)", "%.2f", m.time_s);
      row("smoothness (times)", "%.0f", m.smoothness);
      row("path length (m)", "%.2f", m.path_length_m);
      row("min person distance (m)", "%.2f", m.min_person_distance_m);
      row("intimate time (s)", "%.2f", m.intimate_time_s);
      row("personal time (s)", "%.2f", m.personal_time_s);
      row("partner distance mean (m)", "%.2f", m.partner_distance_mean_m);
      row("partner comfort share", "%.2f", m.partner_comfort_share);
      row("mean jerk (m/s^3)", "%.2f", m.mean_jerk_mps3);
      ImGui::EndTable();
    }
  }
}

// Visits summed per (static code x5, dynamic code x6): 12 x 12 cells over 43,200 states, the
// current state's cell outlined.
void draw_state_coverage(const QView& q, ImDrawList* list) {
  std::array<double, 144> sums{};
  std::size_t visited = 0;
  for (std::uint32_t x = 0; x < kStateCount; ++x) {
    const std::uint32_t n = (*q.coverage)[x];
    if (n == 0) continue;
    ++visited;
    sums[(x / 3600) * 12 + (x % 3600) / 300] += n;
  }
  ImGui::Text("%zu of %u states visited", visited, kStateCount);
  const double top = std::max(1.0, *std::max_element(sums.begin(), sums.end()));
  const float size = std::min(ImGui::GetContentRegionAvail().x / 12.0f, 18.0f);
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const std::uint32_t cur_d = q.state / 3600, cur_s = (q.state % 3600) / 300;
  for (int d = 0; d < 12; ++d)
    for (int s = 0; s < 12; ++s) {
      const double v = sums[static_cast<std::size_t>(d * 12 + s)];
      const ImVec2 a0(o.x + s * size, o.y + d * size), a1(a0.x + size - 1, a0.y + size - 1);
      list->AddRectFilled(
          a0, a1, v > 0 ? heat(static_cast<float>(std::log1p(v) / std::log1p(top))) : IM_COL32(40, 42, 48, 255));
      if (static_cast<std::uint32_t>(d) == cur_d && static_cast<std::uint32_t>(s) == cur_s)
        list->AddRect(a0, a1, IM_COL32(255, 90, 40, 255), 0, 0, 2.0f);
    }
  ImGui::Dummy(ImVec2(12 * size, 12 * size));
  ImGui::TextDisabled("rows: dynamic code x6/3600, columns: static code x5/300");
}

}  // namespace

void draw_inspector(const Frame& f, const ShownReward& reward, const MetricsCache& metrics,
                    const std::string& source_label) {
  ImGui::TextDisabled("%s", source_label.c_str());
  ImGui::Text("frame %d   t = %.2f s", f.index, f.time_s);
  inspect_state(f);
  inspect_parameters(f);
  inspect_forces(f);
  inspect_reward(reward);
  inspect_metrics(metrics);
}

void draw_qvalues(const QView& q, const Frame& frame, bool& want_coverage) {
  if (!q.valid) {
    ImGui::TextWrapped("No Q-table: load a policy (Training > Load policy) or start a training.");
    return;
  }
  ImGui::TextDisabled("%s", q.source.c_str());
  ImGui::Text("state %u, visited %u times", q.state, q.visits);
  const int tables = q.layout == ActionLayout::joint ? 1 : q.table_count;
  int learned = 0;
  for (int t = 0; t < tables; ++t) {
    const CountRow& n = q.counts[static_cast<std::size_t>(t)];
    learned += std::any_of(n.begin(), n.end(), [&](std::uint8_t c) { return c >= q.trusted_updates; }) ? 1 : 0;
  }
  // What the greedy policy does here: its own choice where an action was tried often enough,
  // else the mid level (docs/LEARNING.md, "Selection").
  ImGui::TextWrapped("greedy: learned in %d of %d tables, mid level in %d (trusted after %u updates)", learned, tables,
                     tables - learned, q.trusted_updates);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("heat: Q among the tried levels; grey: untried; dimmed: tried, not yet trusted; bar: eq. (18) p");
  ImGui::PopStyleColor();
  const float label_w = ImGui::CalcTextSize("psi_kappa   ").x;
  const float cell_h = ImGui::GetTextLineHeight();
  ImDrawList* list = ImGui::GetWindowDrawList();
  for (int t = 0; t < tables; ++t) {
    const QRow& r = q.rows[static_cast<std::size_t>(t)];
    const CountRow& n = q.counts[static_cast<std::size_t>(t)];
    const Probabilities p = selection_probabilities(r);  // eq. (18)
    // Colour scale over the tried levels only: an untried 0 would flatten every tried value.
    float lo = 0.0f, hi = 0.0f;
    bool any = false;
    for (int a = 0; a < kActionCount; ++a) {
      if (n[static_cast<std::size_t>(a)] == 0) continue;
      const float v = r[static_cast<std::size_t>(a)];
      lo = any ? std::min(lo, v) : v;
      hi = any ? std::max(hi, v) : v;
      any = true;
    }
    const std::string name = q.layout == ActionLayout::joint
                                 ? std::string("joint")
                                 : std::string(parameter_name(parameter_at(static_cast<std::size_t>(t))));
    ImGui::TextUnformatted(name.c_str());
    ImGui::SameLine(label_w);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x;
    const float cell_w = width / kActionCount;
    const int chosen = frame.levels[static_cast<std::size_t>(t)] - 1;
    for (int a = 0; a < kActionCount; ++a) {
      const std::uint8_t updates = n[static_cast<std::size_t>(a)];
      const float norm = hi > lo ? (r[static_cast<std::size_t>(a)] - lo) / (hi - lo) : 0.5f;
      const ImVec2 a0(origin.x + a * cell_w, origin.y), a1(origin.x + (a + 1) * cell_w - 1, origin.y + cell_h);
      if (updates == 0) {
        list->AddRectFilled(a0, a1, IM_COL32(70, 70, 70, 255));
      } else {
        list->AddRectFilled(a0, a1, heat(norm));
        if (updates < q.trusted_updates) list->AddRectFilled(a0, a1, IM_COL32(30, 30, 30, 150));
      }
      // eq. (18) probability as a bar at the cell's foot.
      const float ph = static_cast<float>(p[static_cast<std::size_t>(a)]) * cell_h * 0.35f;
      list->AddRectFilled(ImVec2(a0.x, a1.y - ph), ImVec2(a1.x, a1.y), IM_COL32(255, 255, 255, 110));
      if (a == chosen)
        list->AddRect(ImVec2(a0.x - 1, a0.y - 1), ImVec2(a1.x + 1, a1.y + 1), IM_COL32(255, 90, 40, 255), 0, 0, 2.0f);
    }
    ImGui::InvisibleButton("##row", ImVec2(width, cell_h));
    ImGui::PushID(t);
    if (ImGui::IsItemHovered()) {
      const int a = std::clamp(static_cast<int>((ImGui::GetIO().MousePos.x - origin.x) / cell_w), 0, kActionCount - 1);
      const std::uint8_t updates = n[static_cast<std::size_t>(a)];
      ImGui::SetTooltip("level %d: Q = %.3f, p = %.2f, %u updates%s%s", a + 1, r[static_cast<std::size_t>(a)],
                        p[static_cast<std::size_t>(a)], static_cast<unsigned>(updates),
                        updates == 0                  ? " (untried)"
                        : updates < q.trusted_updates ? " (not trusted yet)"
                                                      : " (trusted)",
                        a == chosen ? ", chosen" : "");
    }
    ImGui::PopID();
  }
  want_coverage = ImGui::CollapsingHeader("State coverage");
  if (want_coverage && q.coverage != nullptr && q.coverage->size() == kStateCount) draw_state_coverage(q, list);
}

}  // namespace sfgm::studio
