// File > Export replay: GIF (at most 300 frames) or, for a .mp4 name, every frame through
// ffmpeg. The episode, camera and layers are copied when it starts; each UI frame renders as
// many of its frames as fit in a few milliseconds into an offscreen target (GL stays on the
// UI thread) and the export's worker encodes them, so the window keeps drawing, shows the
// progress and can cancel.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <chrono>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {
namespace {

constexpr double kRenderBudgetMs = 8.0;  // per UI frame, so the UI stays near its frame rate
constexpr std::size_t kMaxGifFrames = 300;

bool ends_with(const std::string& s, const char* tail) {
  const std::size_t n = std::char_traits<char>::length(tail);
  return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
}

}  // namespace

void Studio::export_gif(const std::string& path) {
  if (export_) {
    notify("an export is already running (cancel it first)");
    return;
  }
  const ShownEpisode s = shown();
  if (s.trajectory == nullptr || s.trajectory->frames.empty()) {
    notify("nothing to export: no recorded frames");
    return;
  }
  int fb_w = 0, fb_h = 0, win_w = 1, win_h = 1;
  glfwGetFramebufferSize(window_->handle, &fb_w, &fb_h);
  glfwGetWindowSize(window_->handle, &win_w, &win_h);
  const float scale = static_cast<float>(fb_w) / static_cast<float>(std::max(win_w, 1));
  const render::ScreenRect vp = camera_.viewport();
  ReplayExport e;
  e.scenario = *s.scenario;
  e.trajectory = *s.trajectory;
  e.has_global_path = s.global_path != nullptr;
  if (e.has_global_path) e.global_path = *s.global_path;
  e.layers = settings_.layers;
  e.view = scene_view();
  e.overlays = overlay_options();
  // What the viewport shows goes in: the side-by-side ghosts of the live episode too.
  if (ghosts_in_view()) e.ghosts = copy_ghosts(ghosts_);
  e.fb_scale = scale;
  // The viewport as it is now, moved to the target's origin.
  e.camera = camera_;
  e.camera.set_viewport({0.0f, 0.0f, vp.width, vp.height});
  ExportPlan plan;
  plan.output = path;
  plan.mp4 = ends_with(path, ".mp4");
  plan.width = static_cast<int>(vp.width * scale);
  plan.height = static_cast<int>(vp.height * scale);
  if (plan.mp4) {  // yuv420p needs even sizes
    plan.width &= ~1;
    plan.height &= ~1;
  }
  const std::size_t n = e.trajectory.frames.size();
  e.stride = plan.mp4 ? 1 : std::max<std::size_t>(1, (n + kMaxGifFrames - 1) / kMaxGifFrames);
  plan.frames = (n + e.stride - 1) / e.stride;
  plan.frame_period_s = e.trajectory.decision_period_s * static_cast<double>(e.stride);
  try {
    e.target = std::make_unique<render::OffscreenTarget>(plan.width, plan.height);
    e.job = std::make_unique<ExportJob>(plan);
  } catch (const std::exception& ex) {
    notify(ex.what());
    return;
  }
  export_ = std::move(e);
}

void Studio::export_render_frames() {
  if (!export_) return;
  ReplayExport& e = *export_;
  const auto start = std::chrono::steady_clock::now();
  bool drew = false;
  while (e.job->wants_frame()) {
    const std::size_t i = e.job->next_frame() * e.stride;
    e.target->bind();
    const Color& bg = scene_.palette.background;
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    SceneView view = e.view;
    view.global_path = e.has_global_path ? &e.global_path : nullptr;
    const Frame& frame = e.trajectory.frames[i];
    build_scene(e.camera, e.scenario, frame, {&e.trajectory.frames, i + 1}, e.layers, view, nullptr,
                e.ghosts.empty() ? nullptr : &e.ghosts);
    scene_.renderer->flush(e.target->width(), e.target->height(), e.fb_scale);
    draw_export_overlays(e, frame, view);
    e.job->submit(e.target->read());
    drew = true;
    if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() > kRenderBudgetMs)
      break;
  }
  if (drew) render::OffscreenTarget::bind_window();
  const ExportProgress p = e.job->progress();
  if (p.finished) {
    notify(p.message);
    export_.reset();
  }
}

void Studio::draw_export_overlays(const ReplayExport& e, const Frame& frame, const SceneView& view) {
  // The viewport's labels, legend and scale bar into a draw list of our own, rendered by the
  // ImGui backend into the offscreen target (bound) like the window's overlays.
  ImDrawList list(ImGui::GetDrawListSharedData());
  list._ResetForNewFrame();
  list.PushTextureID(ImGui::GetIO().Fonts->TexID);
  const render::ScreenRect& vp = e.camera.viewport();
  list.PushClipRect(ImVec2(0, 0), ImVec2(vp.width, vp.height));
  draw_scene_overlays(&list, e.camera, e.scenario, frame, e.layers, view, ImVec2(-1e6f, -1e6f), e.overlays, nullptr,
                      nullptr);
  render_draw_list(list, ImVec2(vp.width, vp.height), e.fb_scale);
}

void Studio::draw_export_progress() {
  report_.export_cancel_px = {};
  report_.export_box_px = {};
  if (!export_) return;
  const ExportProgress p = export_->job->progress();
  const render::ScreenRect& vp = camera_.viewport();
  // Below the status line, at the right.
  ImGui::SetNextWindowPos(ImVec2(vp.x + vp.width - 10.0f, vp.y + 36.0f), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 24.0f, 0.0f));
  if (ImGui::Begin("##export", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                       ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav)) {
    const std::string name = export_->job->plan().output.filename().string();
    ImGui::Text("Exporting %s: %zu / %zu frames", name.c_str(), p.encoded, p.total);
    const float fraction = p.total > 0 ? static_cast<float>(p.encoded) / static_cast<float>(p.total) : 0.0f;
    ImGui::ProgressBar(fraction, ImVec2(-ImGui::GetFontSize() * 5.0f, 0.0f));
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(-FLT_MIN, 0.0f))) export_->job->cancel();
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    report_.export_cancel_px = {a.x, a.y, b.x, b.y};
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    report_.export_box_px = {at.x, at.y, at.x + size.x, at.y + size.y};
  }
  ImGui::End();
}

}  // namespace sfgm::studio
