// Edit mode's property panels: the selection's properties and the scenario's own fields.
// An edit is committed once: when a field is left after a change, or at once for
// checkboxes, combos and buttons.
#include <imgui.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <variant>

#include "app/studio/edit_panels.hpp"
#include "core/io/scenario_io.hpp"
#include "editor/behaviour_fields.hpp"

namespace sfgm::studio {
namespace {

using editor::ItemKind;
using editor::ItemRef;
using editor::Tool;

constexpr double kDeg = 180.0 / kPi;

// Field editors: the value changes live; `commit` is called once the edit is done.
// What a field shows: a value that prints as zero at `decimals` is 0, never "-0.00".
double shown_value(double v, int decimals) { return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v; }

class Fields {
 public:
  explicit Fields(editor::EditorSession& s) : s_(s) {}
  void number(const char* label, double& v, const char* fmt = "%.3f") {
    double shown = shown_value(v, 3);
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::InputDouble(label, &shown, 0.0, 0.0, fmt)) v = shown;
    done();
  }
  void angle_deg(const char* label, double& rad) {
    double deg = shown_value(rad * kDeg, 2);
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::InputDouble(label, &deg, 0.0, 0.0, "%.2f")) rad = wrap_angle(deg / kDeg) + 0.0;
    done();
  }
  void point(const char* label, Vec2& p) {
    double xy[2] = {shown_value(p.x(), 3), shown_value(p.y(), 3)};
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::InputScalarN(label, ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.3f")) p = Vec2(xy[0], xy[1]);
    done();
  }
  void text(const char* label, std::string& value, bool multiline = false) {
    std::array<char, 1024> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%s", value.c_str());
    const bool changed =
        multiline ? ImGui::InputTextMultiline(label, buffer.data(), buffer.size(), ImVec2(-FLT_MIN, 70))
                  : (ImGui::SetNextItemWidth(-FLT_MIN), ImGui::InputText(label, buffer.data(), buffer.size()));
    if (changed) value = buffer.data();
    done();
  }
  void now() { s_.commit(); }

 private:
  void done() {
    if (ImGui::IsItemDeactivatedAfterEdit()) s_.commit();
  }
  editor::EditorSession& s_;
};

void label(const char* text) {
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(text);
}

// Two-column property table rows.
bool begin_props(const char* id) { return ImGui::BeginTable(id, 2, ImGuiTableFlags_SizingStretchProp); }
void row(const char* name) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  label(name);
  ImGui::TableNextColumn();
}

void vertex_list(Fields& f, std::vector<Vec2>& points, std::size_t min_count, editor::EditorSession& s) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    char name[32];
    std::snprintf(name, sizeof name, "%zu", i);
    row(name);
    f.point("##v", points[i]);
    ImGui::PopID();
  }
  row("");
  if (ImGui::SmallButton("+ vertex") && !points.empty()) {
    points.push_back(points.back() + Vec2(0.5, 0.0));
    s.commit();
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("- last") && points.size() > min_count) {
    points.pop_back();
    s.commit();
  }
}

// Format 3: the person's reactions (editor/behaviour_fields.hpp), a checkbox each.
void person_flags(Fields& f, PersonSpec& p) {
  for (const editor::PersonFlag& flag : editor::kPersonFlags) {
    row(flag.label);
    ImGui::PushID(flag.label);
    if (ImGui::Checkbox("##flag", &(p.*flag.member))) f.now();
    ImGui::PopID();
  }
}

// Format 3: the partner's behaviour, its numbers and the right of way.
void partner_behaviour_fields(Fields& f, PartnerBehaviourSpec& b) {
  for (const editor::BehaviourNumber& field : editor::kPartnerNumbers) {
    row(field.label);
    ImGui::PushID(field.label);
    f.number("##b", b.*field.member, "%.2f");
    ImGui::PopID();
  }
  row("right of way");
  if (ImGui::Checkbox("##row", &b.right_of_way)) f.now();
}

// A shape's own fields: centre, size, angle, radius, vertices.
void obstacle_fields(Fields& f, Obstacle& o, std::size_t index, editor::EditorSession& s) {
  if (auto* box = std::get_if<BoxObstacle>(&o)) {
    row("rectangle");
    ImGui::Text("obstacle %zu", index);
    row("centre");
    f.point("##c", box->center);
    Vec2 size = 2.0 * box->half_extents_m;
    row("size");
    f.point("##s", size);
    box->half_extents_m = 0.5 * size.cwiseAbs();
    row("angle deg");
    f.angle_deg("##a", box->angle_rad);
  } else if (auto* circle = std::get_if<CircleObstacle>(&o)) {
    row("circle");
    ImGui::Text("obstacle %zu", index);
    row("centre");
    f.point("##c", circle->center);
    row("radius m");
    f.number("##r", circle->radius_m);
  } else if (auto* polygon = std::get_if<PolygonObstacle>(&o)) {
    row("polygon");
    ImGui::Text("obstacle %zu, %zu vertices", index, polygon->vertices.size());
    vertex_list(f, polygon->vertices, 3, s);
  } else if (auto* wall = std::get_if<WallObstacle>(&o)) {
    row("wall");
    ImGui::Text("obstacle %zu, %zu points", index, wall->points.size());
    row("closed");
    if (ImGui::Checkbox("##closed", &wall->closed)) f.now();
    vertex_list(f, wall->points, 2, s);
  }
}

// A route's waypoints, each with its remove button, and "+ waypoint".
void waypoint_rows(PersonSpec& p, const ItemRef& item, editor::EditorSession& s) {
  for (std::size_t k = 0; k < p.waypoints.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    char name[48];
    std::snprintf(name, sizeof name, "%swaypoint %zu", item.kind == ItemKind::waypoint && item.sub == k ? "> " : "", k);
    row(name);
    const float w = ImGui::GetContentRegionAvail().x - ImGui::GetFrameHeight() - ImGui::GetStyle().ItemSpacing.x;
    double xy[2] = {p.waypoints[k].x(), p.waypoints[k].y()};
    ImGui::SetNextItemWidth(w);
    if (ImGui::InputScalarN("##w", ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.3f"))
      p.waypoints[k] = Vec2(xy[0], xy[1]);
    if (ImGui::IsItemDeactivatedAfterEdit()) s.commit();
    ImGui::SameLine();
    const bool remove = ImGui::Button("x", ImVec2(ImGui::GetFrameHeight(), 0)) && p.waypoints.size() > 1;
    ImGui::PopID();
    if (remove) {
      p.waypoints.erase(p.waypoints.begin() + static_cast<std::ptrdiff_t>(k));
      editor::keep_single_waypoint_loop(p);
      s.commit();
      break;
    }
  }
  row("");
  if (ImGui::SmallButton("+ waypoint")) {
    p.waypoints.push_back((p.waypoints.empty() ? p.start : p.waypoints.back()) + Vec2(1.0, 0.0));
    s.commit();
  }
}

// A person's name, kind, start, size, speed, reactions and route.
void person_fields(Fields& f, PersonSpec& p, const ItemRef& item, editor::EditorSession& s) {
  row("person");
  f.text("##name", p.name);
  row("kind");
  int kind = static_cast<int>(p.kind);
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::Combo("##kind", &kind, "static\0route\0free\0")) {
    p.kind = static_cast<PersonKind>(kind);
    if (p.kind != PersonKind::route) {
      p.waypoints.clear();
      p.loop = false;
    } else if (p.waypoints.empty()) {
      p.waypoints.push_back(p.start + Vec2(2.0, 0.0));
    }
    f.now();
  }
  row("start");
  f.point("##start", p.start);
  row("radius m");
  f.number("##radius", p.radius_m);
  if (p.kind != PersonKind::static_person) {
    row("speed m/s");
    f.number("##speed", p.speed_mps);
  }
  person_flags(f, p);  // format 3
  if (p.kind == PersonKind::route) {
    row("loop");
    if (ImGui::Checkbox("##loop", &p.loop)) {
      editor::keep_single_waypoint_loop(p);  // one waypoint: the way back to the start is added
      f.now();
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "walk from the last waypoint back to the first, for ever; with one waypoint, back and\n"
          "forth between the start and it (the start is added as the way back)");
    waypoint_rows(p, item, s);
  }
}

}  // namespace

void draw_edit_properties(editor::EditorSession& s) {
  Scenario& sc = s.edit();
  Fields f(s);
  if (s.selection.empty()) {
    ImGui::TextDisabled("Nothing selected: click an item with the Select tool (V).");
    return;
  }
  if (s.selection.size() > 1) {
    ImGui::Text("%zu items selected", s.selection.size());
    ImGui::TextDisabled("drag to move, Ctrl+drag or [ ] to rotate, Del to erase");
    return;
  }
  const ItemRef item = s.selection.front();
  if (!editor::item_exists(sc, item)) return;
  ImGui::PushID("props");
  if (!begin_props("props")) {
    ImGui::PopID();
    return;
  }
  switch (item.kind) {
    case ItemKind::obstacle: {
      obstacle_fields(f, sc.obstacles[item.index], item.index, s);
      break;
    }
    case ItemKind::person:
    case ItemKind::waypoint: {
      person_fields(f, sc.people[item.index], item, s);
      break;
    }
    case ItemKind::robot:
      row("robot start");
      ImGui::TextUnformatted("P3DX");
      row("position");
      f.point("##p", sc.robot_start.position);
      row("heading deg");
      f.angle_deg("##h", sc.robot_start.heading_rad);
      break;
    case ItemKind::goal:
      row("goal");
      ImGui::TextUnformatted("");
      row("position");
      f.point("##p", sc.goal.position);
      row("radius m");
      f.number("##r", sc.goal.radius_m);
      break;
    case ItemKind::partner:
      row("partner start");
      ImGui::TextUnformatted("");
      row("position");
      f.point("##p", sc.partner.start);
      row("radius m");
      f.number("##r", sc.partner.radius_m);
      row("max speed m/s");
      f.number("##v", sc.partner.max_speed_mps);
      partner_behaviour_fields(f, sc.partner.behaviour);  // format 3
      break;
  }
  ImGui::EndTable();
  if (item.kind == ItemKind::obstacle || item.kind == ItemKind::person || item.kind == ItemKind::waypoint)
    if (ImGui::Button("Erase (Del)")) s.erase_selection();
  ImGui::PopID();
}

void draw_edit_scenario_fields(editor::EditorSession& s) {
  Scenario& sc = s.edit();
  Fields f(s);
  if (!begin_props("scenario")) return;
  row("name");
  f.text("##name", sc.name);
  ImGui::EndTable();
  label("description");
  f.text("##description", sc.description, true);
  if (!begin_props("scenario2")) return;
  row("bounds min");
  f.point("##bmin", sc.bounds.min);
  row("bounds max");
  f.point("##bmax", sc.bounds.max);
  row("LRF preset");
  int preset = static_cast<int>(sc.lrf.preset);
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::Combo("##lrf", &preset, "URG-04LX (5.6 m, 240 deg)\0UTM-30LX (30 m, 270 deg)\0")) {
    sc.lrf.preset = static_cast<LrfPreset>(preset);
    f.now();
  }
  row("LRF noise m");
  f.number("##noise", sc.lrf.noise_stddev_m);
  row("time limit s");
  f.number("##time", sc.time_limit_s, "%.1f");
  row("tier");
  int tier = editor::tier_choice(sc);
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::Combo("##tier", &tier, editor::kTierChoices.data(), static_cast<int>(editor::kTierChoices.size()))) {
    editor::set_tier_choice(sc, tier);
    f.now();
  }
  row("seed");
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::InputScalar("##seed", ImGuiDataType_U64, &sc.seed);
  if (ImGui::IsItemDeactivatedAfterEdit()) s.commit();
  ImGui::EndTable();
  ImGui::TextDisabled("%zu obstacles, %zu people", sc.obstacles.size(), sc.people.size());
  // Recorded crowds (format 3): shown on the map (routes layer), kept as they are on saving.
  for (const CrowdTracks& c : sc.crowd_tracks)
    ImGui::TextDisabled("recorded: %s, %zu people, window [%g, %g] s", c.file.c_str(), c.replay ? c.replay->size() : 0,
                        c.window_start_s, c.window_end_s);
}

}  // namespace sfgm::studio
