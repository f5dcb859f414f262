// Labels in the viewport (ImGui draw lists over the batched scene): each force arrow's name
// and magnitude at its tip, the agents and the goal by name on hover (or always), and the
// episode's outcome.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/panels.hpp"

namespace sfgm::studio {
namespace {

ImU32 to_u32(const Color& c, float alpha) {
  return IM_COL32(static_cast<int>(c.r * 255), static_cast<int>(c.g * 255), static_cast<int>(c.b * 255),
                  static_cast<int>(alpha * 255));
}

// How a label's box looks: its text colour, its background and the padding around the text.
struct LabelLook {
  ImU32 text = IM_COL32(235, 238, 245, 255);
  ImU32 back = IM_COL32(16, 18, 22, 200);
  ImVec2 pad{4, 1};
};

// The one way a viewport label is placed and drawn: its box goes through the frame's placer
// (so it covers no label placed before it), then the box and the text are drawn where it went.
// `at` is where its top-left corner is wanted, or its centre when `centred`.
// Square boxes: a rounded one is some forty vertices of anti-aliased fan, a square one four, and
// a software rasteriser pays per triangle (docs/STUDIO.md, "Frame rate").
void label(ImDrawList* list, LabelPlacer& placer, ImVec2 at, const char* text, LabelKind kind,
           const LabelLook& look = {}, bool centred = false) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  const ImVec2 box_size(size.x + 2 * look.pad.x, size.y + 2 * look.pad.y);
  if (centred) at = ImVec2(at.x - box_size.x * 0.5f, at.y - box_size.y * 0.5f);
  const LabelBox box = placer.place(at.x, at.y, box_size.x, box_size.y, kind);
  const ImVec2 o(box.x0, box.y0);
  list->AddRectFilled(o, ImVec2(o.x + box_size.x, o.y + box_size.y), look.back);
  list->AddText(ImVec2(o.x + look.pad.x, o.y + look.pad.y), look.text, text);
}

// As label(), for a label worth showing only near its spot: drawn if a row within
// `near_moves` is free (LabelPlacer::place_near), else not at all.
bool label_near(ImDrawList* list, LabelPlacer& placer, ImVec2 at, const char* text, LabelKind kind, int near_moves,
                const LabelLook& look = {}) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  LabelBox box;
  if (!placer.place_near(at.x, at.y, size.x + 2 * look.pad.x, size.y + 2 * look.pad.y, kind, near_moves, box))
    return false;
  list->AddRectFilled(ImVec2(box.x0, box.y0), ImVec2(box.x1, box.y1), look.back);
  list->AddText(ImVec2(box.x0 + look.pad.x, box.y0 + look.pad.y), look.text, text);
  return true;
}

LabelLook coloured(ImU32 text) {
  LabelLook look;
  look.text = text;
  return look;
}

ImVec2 screen(const render::Camera& camera, const Vec2& world) {
  const Vec2 p = camera.world_to_screen(world);
  return ImVec2(static_cast<float>(p.x()), static_cast<float>(p.y()));
}

}  // namespace

void draw_force_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                       const std::vector<ForceArrow>& arrows, const ScenePalette& palette) {
  for (const ForceArrow& a : arrows) {
    char text[64];
    if (a.velocity_mps >= 0)
      std::snprintf(text, sizeof text, "%s %.2f m/s (%.0f N)", force_term_name(a.term), a.velocity_mps, a.newtons);
    else
      std::snprintf(text, sizeof text, "%s %.1f N", force_term_name(a.term), a.newtons);
    const ImVec2 tip = screen(camera, a.tip);
    // Clear of the tip, where e0's aim marker sits for F_g.
    label(list, placer, ImVec2(tip.x + 9, tip.y - 8), text, LabelKind::force,
          coloured(to_u32(palette.forces[static_cast<std::size_t>(a.term)], 1.0f)));
  }
}

void draw_people_force_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                              const std::vector<PersonForceArrow>& arrows, const ScenePalette& palette) {
  for (const PersonForceArrow& a : arrows) {
    if (a.mps2 < 0.25) continue;  // a label per short arrow would bury the scene
    char text[48];
    std::snprintf(text, sizeof text, "%s %.2f m/s2", person_force_name(a.term), a.mps2);
    const ImVec2 tip = screen(camera, a.tip);
    label_near(list, placer, ImVec2(tip.x + 6, tip.y - 8), text, LabelKind::people_force, 8,
               coloured(to_u32(palette.people_forces[static_cast<std::size_t>(a.term)], 1.0f)));
  }
}

namespace {

// A person's name: the scenario's, else "person N"; a replayed one by its file's track id.
// Replayed people (recorded crowds) come last in `people`.
std::string person_name(const Scenario& scenario, const Frame& frame, std::size_t i) {
  const std::size_t first_replayed = frame.people.size() - std::min(frame.people.size(), frame.track_ids.size());
  if (i >= first_replayed) return "track " + std::to_string(frame.track_ids[i - first_replayed]) + " (recorded)";
  if (i < scenario.people.size() && !scenario.people[i].name.empty()) return scenario.people[i].name;
  return "person " + std::to_string(i);
}

// A replayed person before his track starts or after it ends waits far outside the scene.
bool parked(const Scenario& scenario, const Frame& frame, std::size_t i) {
  const std::size_t first_replayed = frame.people.size() - std::min(frame.people.size(), frame.track_ids.size());
  return i >= first_replayed && frame.people[i].position.x() > scenario.bounds.max.x() + 500.0;
}

bool hovered_at(const render::Camera& camera, const Vec2& p, double radius_m, ImVec2 mouse) {
  const ImVec2 s = screen(camera, p);
  return std::hypot(s.x - mouse.x, s.y - mouse.y) <= radius_m * camera.pixels_per_m() + 10.0;
}

}  // namespace

std::string draw_agent_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                              const Scenario& scenario, const Frame& frame, ImVec2 mouse, bool always) {
  std::string hovered;
  // `always` names the robot, the partner and the goal; a person only on hover here (the
  // crowd's names come last, draw_crowd_labels).
  auto show = [&](const Vec2& p, double radius_m, const std::string& name, const std::string& detail, bool named) {
    const bool hover = hovered_at(camera, p, radius_m, mouse);
    if (!hover && !named) return;
    const ImVec2 s = screen(camera, p);
    const float r = static_cast<float>(radius_m * camera.pixels_per_m());
    const std::string text = hover ? name + "  " + detail : name;
    label(list, placer, ImVec2(s.x + r + 3, s.y - r - 6), text.c_str(), LabelKind::agent);
    if (hover && hovered.empty()) hovered = name;
  };
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f) m  %.0f deg  %.2f m/s", frame.robot.position.x(),
                frame.robot.position.y(), frame.robot.heading_rad * 180.0 / kPi, frame.robot_forward_mps);
  show(frame.robot.position, 0.25, "robot", buf, always);
  std::snprintf(buf, sizeof buf, "rho %.2f m  alpha %.0f deg  beta %.0f deg", frame.partner_features.rho_m,
                frame.partner_features.alpha_rad * 180.0 / kPi, frame.partner_features.beta_rad * 180.0 / kPi);
  show(frame.partner.position, frame.partner.radius_m, "partner", buf, always);
  for (std::size_t i = 0; i < frame.people.size(); ++i) {
    const AgentState& p = frame.people[i];
    if (parked(scenario, frame, i) || !hovered_at(camera, p.position, p.radius_m, mouse)) continue;
    std::snprintf(buf, sizeof buf, "%.2f m/s  %.2f m from the robot", p.velocity.norm(),
                  (p.position - frame.robot.position).norm());
    show(p.position, p.radius_m, person_name(scenario, frame, i), buf, false);
  }
  std::snprintf(buf, sizeof buf, "%.2f m away", (scenario.goal.position - frame.robot.position).norm());
  show(scenario.goal.position, scenario.goal.radius_m, "goal", buf, always);
  return hovered;
}

void draw_crowd_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera, const Scenario& scenario,
                       const Frame& frame, ImVec2 mouse) {
  const render::ScreenRect& vp = camera.viewport();
  for (std::size_t i = 0; i < frame.people.size(); ++i) {
    const AgentState& p = frame.people[i];
    if (parked(scenario, frame, i) || hovered_at(camera, p.position, p.radius_m, mouse)) continue;  // named already
    const ImVec2 s = screen(camera, p.position);
    if (s.x < vp.x || s.y < vp.y || s.x > vp.x + vp.width || s.y > vp.y + vp.height) continue;  // off the viewport
    const float r = static_cast<float>(p.radius_m * camera.pixels_per_m());
    // Within two rows of its spot, or not at all: farther, nobody could tell whom it names.
    label_near(list, placer, ImVec2(s.x + r + 3, s.y - r - 6), person_name(scenario, frame, i).c_str(),
               LabelKind::agent, 2);
  }
}

std::string draw_ghost_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                              const std::vector<std::pair<std::string, AgentState>>& robots, ImVec2 mouse) {
  // A ghost under the mouse is named by its source, in its colour's legend words.
  for (const auto& [name, robot] : robots) {
    const ImVec2 s = screen(camera, robot.position);
    const float r = static_cast<float>(robot.radius_m * camera.pixels_per_m());
    if (std::hypot(s.x - mouse.x, s.y - mouse.y) > r + 10.0f) continue;
    char detail[96];
    std::snprintf(detail, sizeof detail, "  (%.2f, %.2f) m  %.0f deg", robot.position.x(), robot.position.y(),
                  robot.heading_rad * 180.0 / kPi);
    const std::string text = "ghost: " + name + detail;
    label(list, placer, ImVec2(s.x + r + 3, s.y - r - 6), text.c_str(), LabelKind::agent);
    return "ghost: " + name;
  }
  return "";
}

void draw_drag_label(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera, const Hand& hand,
                     const std::string& name) {
  // Beside the point the agent is pulled to, through the placer: over no name and no agent.
  const ImVec2 b = screen(camera, hand.target_m);
  const std::string text = "dragging " + name;
  label(list, placer, ImVec2(b.x + 8.0f, b.y - 18.0f), text.c_str(), LabelKind::agent,
        coloured(IM_COL32(255, 235, 120, 240)));
}

std::string draw_zone_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                             const std::vector<ZoneMark>& marks, ImVec2 mouse, bool always,
                             std::vector<std::string>& shown) {
  // The nearest mark within a few pixels is the one hovered.
  const float pick_px = 14.0f;
  std::size_t nearest = marks.size();
  float best = pick_px;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const ImVec2 s = screen(camera, marks[i].at);
    const float d = std::hypot(s.x - mouse.x, s.y - mouse.y);
    if (d <= best) {
      best = d;
      nearest = i;
    }
  }
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const ZoneMark& m = marks[i];
    if (!m.active && !always && i != nearest) continue;
    // Centred on its zone (lit: amber box), moved by whole rows only where a name is there.
    LabelLook look;
    look.text = m.active ? IM_COL32(255, 230, 150, 255) : IM_COL32(220, 224, 232, 255);
    look.back = m.active ? IM_COL32(120, 80, 10, 220) : IM_COL32(16, 18, 22, 190);
    look.pad = ImVec2(3, 1);
    label(list, placer, screen(camera, m.at), m.name.c_str(), LabelKind::zone, look, true);
    shown.push_back(m.name);
  }
  return nearest < marks.size() ? marks[nearest].name : "";
}

std::string outcome_text(const Trajectory& t, const Scenario& scenario) {
  char buf[160];
  switch (t.status) {
    case EpisodeStatus::success:
      std::snprintf(buf, sizeof buf, "SUCCESS: the goal reached at %.1f s", t.end_time_s);
      return buf;
    case EpisodeStatus::collision: {
      std::string with = "something";
      for (const Frame& f : t.frames)
        for (const CollisionEvent& c : f.collisions) {
          if (c.a.kind != BodyKind::robot) continue;
          switch (c.b.kind) {
            case BodyKind::obstacle:
              with = "obstacle " + std::to_string(c.b.index);
              break;
            case BodyKind::partner:
              with = "the partner";
              break;
            case BodyKind::person:
              with = c.b.index < static_cast<int>(scenario.people.size()) &&
                             !scenario.people[static_cast<std::size_t>(c.b.index)].name.empty()
                         ? scenario.people[static_cast<std::size_t>(c.b.index)].name
                         : "person " + std::to_string(c.b.index);
              break;
            case BodyKind::robot:
              break;
          }
          std::snprintf(buf, sizeof buf, "COLLISION with %s at %.1f s", with.c_str(), c.time_s);
          return buf;
        }
      std::snprintf(buf, sizeof buf, "COLLISION at %.1f s", t.end_time_s);
      return buf;
    }
    case EpisodeStatus::partner_lost:
      std::snprintf(buf, sizeof buf, "PARTNER LOST at %.1f s (more than 5 m behind)", t.end_time_s);
      return buf;
    case EpisodeStatus::timeout:
      std::snprintf(buf, sizeof buf, "TIMEOUT at %.1f s", t.end_time_s);
      return buf;
    case EpisodeStatus::running:
      break;
  }
  return "";
}

}  // namespace sfgm::studio
