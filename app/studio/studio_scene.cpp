// The viewport: its layout, the camera's fit and the batched scene.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/studio/export.hpp"
#include "app/studio/studio_app.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/policy_io.hpp"
#include "core/io/scenario_io.hpp"
#include "render/framebuffer_capture.hpp"
#include "render/grid.hpp"

namespace sfgm::studio {
namespace {

// The side panels' widths on a window 1000 px wide or more; under that, in both modes, they
// fold into strips of icons (compact_panels), so an 800 px window keeps its width for the scene.
float left_width(float scale) { return 300.0f * scale; }
float right_width(float scale) { return 370.0f * scale; }
float timeline_height() { return ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetStyle().WindowPadding.y * 2.0f; }

}  // namespace

void Studio::layout_viewport() {
  const ImGuiIO& io = ImGui::GetIO();
  const float menu = ImGui::GetFrameHeight();
  const float w = std::max(io.DisplaySize.x, 1.0f), h = std::max(io.DisplaySize.y, 1.0f);
  const bool compact = compact_panels();
  const float left = !settings_.show_left_panel ? 0.0f : compact ? compact_strip_width() : left_width(panels_.ui_scale);
  const float right = !settings_.show_right_panel ? 0.0f
                      : compact                   ? compact_strip_width()
                                                  : right_width(panels_.ui_scale);
  const float bottom = settings_.show_timeline ? timeline_height() : 0.0f;
  camera_.set_viewport({left, menu, std::max(w - left - right, 16.0f), std::max(h - menu - bottom, 16.0f)});
}

void Studio::fit_camera(const Bounds& bounds) {
  // The scenario fits the part of the viewport the status line (top) and the legend strip
  // (bottom) leave free, so neither covers the scene.
  const render::ScreenRect vp = camera_.viewport();
  const float top = ImGui::GetTextLineHeightWithSpacing() + 14.0f;
  const float bottom = !edit_->active() && settings_.show_legend
                           ? legend_strip_height(settings_.layers, vp.width, overlay_options().ghosts)
                           : ImGui::GetTextLineHeightWithSpacing() + 14.0f;  // the scale bar
  render::Camera free = camera_;
  free.set_viewport({vp.x, vp.y + top, vp.width, std::max(vp.height - top - bottom, 16.0f)});
  free.fit(bounds, 0.02);
  const double ppm = free.pixels_per_m();
  camera_.set(free.center() + Vec2(0.0, 0.5 * static_cast<double>(top - bottom) / ppm), ppm);
}

SceneView Studio::scene_view() const {
  SceneView view;
  view.metres_per_pixel = 1.0 / camera_.pixels_per_m();
  view.force_scale_m_per_N = settings_.force_scale_m_per_N;
  view.force_length = settings_.force_log ? ForceLength::logarithmic : ForceLength::linear;
  view.drive_as_velocity = settings_.drive_as_velocity;
  view.relaxation_time_s = RobotConstants{}.relaxation_time_s;
  return view;
}

void Studio::draw_viewport_scene(const Scenario& scenario, const Frame& frame, SceneHistory history,
                                 const std::vector<Vec2>* global_path) {
  int fb_w = 0, fb_h = 0, win_w = 1, win_h = 1;
  glfwGetFramebufferSize(window_->handle, &fb_w, &fb_h);
  glfwGetWindowSize(window_->handle, &win_w, &win_h);
  SceneView view = scene_view();
  view.global_path = global_path;
  const bool ghosts = ghosts_in_view();
  build_scene(camera_, scenario, frame, history, settings_.layers, view, ghosts ? &ghosts_ : nullptr);
  phase_done(BenchPhase::scene_build, false);
  // Drawn only when the batch changed (a decision, the camera, a layer); else the last one is copied.
  const float scale = static_cast<float>(fb_w) / static_cast<float>(std::max(win_w, 1));
  render::CachedExtra labels;
  if (scene_.overlay) {
    labels.key = &viewport_overlay_key();
    labels.draw = [this, win_w, win_h, scale] {
      render_draw_list(*scene_.overlay, ImVec2(static_cast<float>(win_w), static_cast<float>(win_h)), scale);
    };
  }
  scene_.stats = scene_.renderer->flush_cached(fb_w, fb_h, scale, scene_.palette.background, labels);
  automation_.scene_shown(scene_.stats.from_cache);
  phase_done(BenchPhase::scene_raster, true);
}

void Studio::build_scene(const render::Camera& camera, const Scenario& scenario, const Frame& frame,
                         SceneHistory history, const SceneLayers& layers, const SceneView& view,
                         const GhostRuns* ghosts, const std::vector<GhostCopy>* ghost_copies) {
  scene_.renderer->begin(camera);
  render::draw_metric_grid(*scene_.renderer, camera, {0.16f, 0.17f, 0.185f, 1.0f}, {0.21f, 0.22f, 0.24f, 1.0f},
                           {0.30f, 0.31f, 0.34f, 1.0f});
  draw_scene(*scene_.renderer, scenario, frame, layers, view, scene_.palette, history);
  if (ghosts != nullptr)
    draw_ghosts(*scene_.renderer, *ghosts, static_cast<std::size_t>(frame.index), view.robot_body,
                view.metres_per_pixel);
  if (ghost_copies != nullptr)
    draw_ghosts(*scene_.renderer, *ghost_copies, static_cast<std::size_t>(frame.index), view.robot_body,
                view.metres_per_pixel);
}

}  // namespace sfgm::studio
