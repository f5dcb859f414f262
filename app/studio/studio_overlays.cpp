// The viewport's overlays drawn with ImGui draw lists over the batched scene: the scale bar,
// the labels of the force arrows, of the people's own forces, of the agents and the state
// zones, and the legend strip. One function for the window and the replay export, so a video
// shows what the viewport shows.
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <memory>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {

OverlayOptions Studio::overlay_options() const {
  OverlayOptions o;
  o.force_labels = settings_.force_labels;
  o.agent_labels = settings_.agent_labels;
  o.legend = settings_.show_legend;
  o.force_log = settings_.force_log;
  o.drive_as_velocity = settings_.drive_as_velocity;
  o.force_scale_m_per_N = settings_.force_scale_m_per_N;
  // The ghosts are drawn over the trial they run (the live episode or a kept training
  // episode) only: named in the legend by their source.
  if (ghosts_in_view())
    for (const GhostRun& g : ghosts_.runs())
      if (ghosts_.shown(g.source.name)) o.ghosts.push_back({"ghost: " + g.source.name, g.source.colour});
  // A recorded crowd's people have a colour of their own: the legend names it.
  const ShownEpisode s = shown();
  if (settings_.layers.people && s.scenario != nullptr && !s.scenario->crowd_tracks.empty())
    o.ghosts.push_back({"recorded people", scene_.palette.replayed});
  return o;
}

void Studio::draw_scene_overlays(ImDrawList* list, const render::Camera& camera, const Scenario& scenario,
                                 const Frame& frame, const SceneLayers& layers, const SceneView& view, ImVec2 mouse,
                                 const OverlayOptions& options, std::vector<std::string>* zone_labels,
                                 std::string* hovered, std::vector<LabelBox>* label_boxes) const {
  draw_scale_bar(list, camera);
  // One placer for every label of the frame. What they name comes first, as places no label may
  // cover: the agents' discs, the force arrows (the robot's and, with their layer, the people's)
  // and the outcome banner; labels stay inside the viewport, below its status line and above
  // the legend. Then the agents' names: they keep their place; then the zones' names, centred on
  // their zones unless a name is there; the force terms make way for both. With "name every
  // agent", the people not hovered come last, each only where its name fits beside it.
  LabelPlacer placer;
  const render::ScreenRect& vp = camera.viewport();
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const float legend = options.legend ? legend_strip_height(layers, vp.width, options.ghosts) : 0.0f;
  placer.keep_within(vp.x, vp.y + line + 10.0f, vp.x + vp.width, vp.y + vp.height - legend);
  const float ppm = static_cast<float>(camera.pixels_per_m());
  auto avoid_agent = [&](const AgentState& a) {
    const Vec2 c = camera.world_to_screen(a.position);
    placer.avoid_disc(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(a.radius_m) * ppm);
  };
  if (layers.robot) avoid_agent(frame.robot);
  if (layers.partner) avoid_agent(frame.partner);
  if (layers.people)
    for (const AgentState& p : frame.people) avoid_agent(p);
  auto avoid_arrow = [&](const Vec2& from, const Vec2& tip) {
    const Vec2 a = camera.world_to_screen(from), b = camera.world_to_screen(tip);
    placer.avoid_segment({static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(b.x()),
                          static_cast<float>(b.y()), 2.0f});
  };
  const std::vector<ForceArrow> arrows = layers.forces ? force_arrows(frame, layers, view) : std::vector<ForceArrow>{};
  for (const ForceArrow& a : arrows) avoid_arrow(a.from, a.tip);
  const std::vector<PersonForceArrow> person_arrows =
      layers.people_forces ? people_force_arrows(frame, view) : std::vector<PersonForceArrow>{};
  for (const PersonForceArrow& a : person_arrows) avoid_arrow(a.from, a.tip);
  const std::array<float, 4>& banner = options.banner_px;
  if (banner[2] > banner[0]) placer.avoid_box(banner[0], banner[1], banner[2], banner[3]);
  if (!options.drag_name.empty() && frame.hand) draw_drag_label(list, placer, camera, *frame.hand, options.drag_name);
  std::string agent = draw_agent_labels(list, placer, camera, scenario, frame, mouse, options.agent_labels);
  const std::string ghost = draw_ghost_labels(list, placer, camera, options.ghost_robots, mouse);
  if (agent.empty()) agent = ghost;
  if (layers.state_zones) {
    std::vector<std::string> shown;
    const std::string zone = draw_zone_labels(list, placer, camera, state_zone_marks(frame, view.zones), mouse,
                                              options.agent_labels, zone_labels != nullptr ? *zone_labels : shown);
    if (agent.empty()) agent = zone;
  }
  if (layers.forces && options.force_labels) draw_force_labels(list, placer, camera, arrows, scene_.palette);
  if (layers.people_forces && options.force_labels)
    draw_people_force_labels(list, placer, camera, person_arrows, scene_.palette);
  if (options.agent_labels) draw_crowd_labels(list, placer, camera, scenario, frame, mouse);
  if (hovered != nullptr) *hovered = agent;
  if (label_boxes != nullptr) *label_boxes = placer.placed();
  if (!options.legend) return;
  char note[96];
  if (options.force_log)
    std::snprintf(note, sizeof note, "arrows: log length");
  else
    std::snprintf(note, sizeof note, "arrows: 1 m = %.0f N", 1.0 / options.force_scale_m_per_N);
  std::string text = note;
  if (options.drive_as_velocity) text += ", F_g F_guide in m/s";
  draw_legend(list, camera, layers, scene_.palette, text, options.ghosts);
}

void Studio::begin_viewport_overlay() {
  if (!scene_.overlay) scene_.overlay = std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData());
  ImDrawList& list = *scene_.overlay;
  list._ResetForNewFrame();
  list.PushTextureID(ImGui::GetIO().Fonts->TexID);
  const render::ScreenRect& vp = camera_.viewport();
  list.PushClipRect(ImVec2(vp.x, vp.y), ImVec2(vp.x + vp.width, vp.y + vp.height));
}

const std::vector<unsigned char>& Studio::viewport_overlay_key() {
  // Everything the list would draw: vertices, indices and each command's clip and range.
  std::vector<unsigned char>& key = scene_.overlay_key;
  key.clear();
  if (!scene_.overlay) return key;
  const ImDrawList& list = *scene_.overlay;
  auto append = [&key](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    key.insert(key.end(), p, p + bytes);
  };
  append(list.VtxBuffer.Data, static_cast<std::size_t>(list.VtxBuffer.Size) * sizeof(ImDrawVert));
  append(list.IdxBuffer.Data, static_cast<std::size_t>(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
  for (const ImDrawCmd& c : list.CmdBuffer) {
    append(&c.ClipRect, sizeof c.ClipRect);
    append(&c.ElemCount, sizeof c.ElemCount);
    append(&c.IdxOffset, sizeof c.IdxOffset);
    append(&c.VtxOffset, sizeof c.VtxOffset);
  }
  return key;
}

void Studio::render_draw_list(ImDrawList& list, ImVec2 display_size, float framebuffer_scale) const {
  // The ImGui backend draws one list of ours into whatever framebuffer is bound.
  if (list.VtxBuffer.Size == 0) return;
  ImDrawList* lists[] = {&list};
  ImDrawData data;
  data.Valid = true;
  data.CmdLists = lists;
  data.CmdListsCount = 1;
  data.TotalVtxCount = list.VtxBuffer.Size;
  data.TotalIdxCount = list.IdxBuffer.Size;
  data.DisplayPos = ImVec2(0, 0);
  data.DisplaySize = display_size;
  data.FramebufferScale = ImVec2(framebuffer_scale, framebuffer_scale);
  ImGui_ImplOpenGL3_RenderDrawData(&data);
}

}  // namespace sfgm::studio
