// The viewer's tools (core/agent_pin.hpp, core/ruler.hpp, core/frame_jump.hpp) fed with ImGui's
// mouse, drawn over the viewport, and their actions: the ruler (M), the frame jump (Ctrl+J),
// Esc, and the ghosts shown or hidden one source at a time (Shift+1..3).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {
namespace {

using K = KeyChord;

ImU32 colour_u32(const Color& c, float alpha) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha)); }

}  // namespace

void Studio::frame_tools(bool mouse_in_viewport) {
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse_m = camera_.screen_to_world({io.MousePos.x, io.MousePos.y});
  const bool pressed = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  const bool released = ImGui::IsMouseReleased(ImGuiMouseButton_Left);
  Ruler& ruler = tools_.ruler;
  if (ruler.active()) {
    ruler.frame(mouse_m, pressed, ImGui::IsMouseDown(ImGuiMouseButton_Left), mouse_in_viewport);
    tools_.click.frame(pressed, false, false, 0.0);  // the ruler's press pins nothing
    return;
  }
  const double moved_px = std::sqrt(static_cast<double>(io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left]));
  if (!tools_.click.frame(pressed, released, mouse_in_viewport, moved_px) || edit_->active()) return;
  // A click (no drag): the agent under it is pinned, empty floor unpins.
  const ShownEpisode s = shown();
  tools_.pin = pick_pin_agent(*s.frame, mouse_m, 4.0 / camera_.pixels_per_m());
  if (tools_.pin) {
    panels_.select_tab = "inspector";
    notify("pinned " + pinned_values(*s.frame, *s.scenario, *tools_.pin).name + " in the Inspector");
  }
}

void Studio::draw_tool_overlays(ImDrawList* list, const ShownEpisode& s) const {
  // The pinned agent: a ring round its disc.
  if (tools_.pin && !edit_->active()) {
    const PinnedValues v = pinned_values(*s.frame, *s.scenario, *tools_.pin);
    if (v.present) {
      const Vec2 c = camera_.world_to_screen(v.state.position);
      const float r = static_cast<float>(v.state.radius_m * camera_.pixels_per_m()) + 5.0f;
      list->AddCircle(ImVec2(static_cast<float>(c.x()), static_cast<float>(c.y())), r, IM_COL32(255, 235, 90, 255), 32,
                      2.5f);
    }
  }
  const std::optional<Measure>& m = tools_.ruler.measure();
  if (!tools_.ruler.active() || !m) return;
  const Vec2 a = camera_.world_to_screen(m->from), b = camera_.world_to_screen(m->to);
  const ImVec2 pa(static_cast<float>(a.x()), static_cast<float>(a.y()));
  const ImVec2 pb(static_cast<float>(b.x()), static_cast<float>(b.y()));
  const Color ink{1.0f, 0.93f, 0.35f, 1.0f};
  list->AddLine(pa, pb, IM_COL32(0, 0, 0, 160), 4.0f);
  list->AddLine(pa, pb, colour_u32(ink, 1.0f), 2.0f);
  list->AddCircleFilled(pa, 4.0f, colour_u32(ink, 1.0f));
  list->AddCircleFilled(pb, 4.0f, colour_u32(ink, 1.0f));
  char text[96];
  std::snprintf(text, sizeof text, "%.2f m  %.0f deg  (dx %.2f, dy %.2f)", m->length_m(), m->angle_deg(),
                m->to.x() - m->from.x(), m->to.y() - m->from.y());
  // Beside the end the mouse holds, inside the viewport, on the first side no label takes.
  const ImVec2 size = ImGui::CalcTextSize(text);
  const render::ScreenRect& vp = camera_.viewport();
  auto place = [&](float dx, float dy) {
    float x = dx >= 0 ? pb.x + dx : pb.x + dx - size.x, y = dy >= 0 ? pb.y + dy : pb.y + dy - size.y;
    x = std::clamp(x, vp.x + 4.0f, std::max(vp.x + 4.0f, vp.x + vp.width - size.x - 10.0f));
    y = std::clamp(y, vp.y + ImGui::GetTextLineHeightWithSpacing() + 14.0f, vp.y + vp.height - size.y - 8.0f);
    return ImVec2(x, y);
  };
  ImVec2 at = place(12, -10);
  bool found = false;
  for (const float dy : {-10.0f, 10.0f, -30.0f, 30.0f, -50.0f, 50.0f})
    for (const float dx : {12.0f, -12.0f}) {
      const ImVec2 c = place(dx, dy);
      const LabelBox box{c.x - 4, c.y - 2, c.x + size.x + 4, c.y + size.y + 2};
      if (found || std::any_of(report_.label_boxes.begin(), report_.label_boxes.end(),
                               [&](const LabelBox& placed) { return placed.overlaps(box); }))
        continue;
      at = c;
      found = true;
    }
  const float x = at.x, y = at.y;
  list->AddRectFilled(ImVec2(x - 4, y - 2), ImVec2(x + size.x + 4, y + size.y + 2), IM_COL32(20, 22, 26, 220));
  list->AddText(ImVec2(x, y), colour_u32(ink, 1.0f), text);
}

void Studio::jump_to(const std::string& typed) {
  const ShownEpisode s = shown();
  std::vector<double> times;
  if (s.trajectory != nullptr && view_.source != ViewSource::training)
    for (std::size_t i = 0; i < s.frame_count; ++i)
      times.push_back(i < s.trajectory->frames.size() ? s.trajectory->frames[i].time_s : live_->frame(i).time_s);
  const JumpResult r = times.empty() ? JumpResult{std::nullopt, "the training's live view has no frames to jump to"}
                                     : resolve_jump(typed, times);
  tools_.jump.error = r.frame ? std::string() : r.message;
  if (!r.frame) {
    notify("jump: " + r.message);
    return;
  }
  steps_.pause();
  view_.cursor = *r.frame;
  view_.follow_head = *r.frame + 1 == s.frame_count;
  notify("jumped to " + r.message);
}

void Studio::add_tool_actions() {
  ActionTable& t = table_;
  t.add(StudioAction{.name = "Ruler: drag to measure",
                     .shortcut = "M",
                     .keys = {K{GLFW_KEY_M}},
                     .menu = Menu::view,
                     .modes = Modes::both,
                     .separator_before = true,
                     .checked = [this] { return tools_.ruler.active(); },
                     .run =
                         [this] {
                           tools_.ruler.set_active(!tools_.ruler.active());
                           notify(tools_.ruler.active() ? "ruler: drag in the viewport to measure (Esc: leave)"
                                                        : "ruler off");
                         }});
  t.add(StudioAction{.name = "Leave the ruler, or unpin the agent",
                     .shortcut = "Esc",
                     .keys = {K{GLFW_KEY_ESCAPE}},
                     .modes = Modes::both,
                     .run = [this] {
                       if (tools_.ruler.active())
                         tools_.ruler.set_active(false);
                       else if (!edit_->active())
                         tools_.pin.reset();
                     }});
  t.add(StudioAction{.name = "Jump to a frame or time...",
                     .shortcut = "Ctrl+J",
                     .keys = {K{GLFW_KEY_J, true}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .enabled = [this] { return in_live(); },
                     .run =
                         [this] {
                           settings_.show_timeline = true;  // the field is the timeline's
                           tools_.jump.focus = true;
                         }});
  const char* sources[] = {kGhostMidLevels, kGhostPolicy, kGhostTuned};
  for (int i = 0; i < 3; ++i) {
    const std::string source = sources[i];
    t.add(StudioAction{.name = "Show the ghost: " + source,
                       .shortcut = "Shift+" + std::to_string(i + 1),
                       .keys = {K{GLFW_KEY_1 + i, false, true}},
                       .menu = Menu::simulation,
                       .modes = Modes::simulate,
                       .separator_before = i == 0,
                       .enabled = [this] { return ghosts_.active(); },
                       .checked = [this, source] { return ghosts_.active() && ghosts_.shown(source); },
                       .run = [this, source] { ghosts_.set_shown(source, !ghosts_.shown(source)); }});
  }
}

}  // namespace sfgm::studio
