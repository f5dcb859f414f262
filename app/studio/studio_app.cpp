// Window and context set-up and the main loop, frame by frame as a recipe.
#include "app/studio/studio_app.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <variant>

#include "app/studio/export.hpp"
#include "app/studio/input_script_glfw.hpp"
#include "app/studio/key_queue_glfw.hpp"
#include "app/studio/ui_theme.hpp"
#include "core/io/policy_io.hpp"
#include "core/io/scenario_io.hpp"
#include "render/framebuffer_capture.hpp"

namespace sfgm::studio {

Studio::Studio(StudioOptions options)
    : options_(std::move(options)), automation_(options_), timing_(frame_step_s(options_)) {
  if (!options_.no_settings) settings_ = load_settings(settings_file());
  int width = settings_.window_width, height = settings_.window_height;
  if (automation_.automated()) width = 1280, height = 720;
  if (options_.window_width > 0) width = options_.window_width;
  if (options_.window_height > 0) height = options_.window_height;
  window_ = std::make_unique<StudioWindow>(width, height, true);
  float xs = 1.0f, ys = 1.0f;
  glfwGetWindowContentScale(window_->handle, &xs, &ys);
  panels_.ui_scale = std::clamp(std::max(xs, ys), 1.0f, 4.0f);  // HiDPI scale from the monitor
  apply_style(panels_.ui_scale);
  load_font(panels_.ui_scale);
  scene_.renderer = std::make_unique<render::BatchRenderer>();
  steps_.set_speed(settings_.speed);

  const std::string path = options_.scenario_path.empty() ? default_scenario_path() : options_.scenario_path;
  Scenario scenario = load_scenario(path);  // a bad scenario on the command line is fatal
  live_ = std::make_unique<LiveSimulation>(scenario, options_.seed_given ? options_.seed : scenario.seed,
                                           fixed_mid_levels());
  session_.scenario_path = path;
  if (!options_.scenario_path.empty()) settings_.add_recent(path);
  if (!options_.policy_path.empty() && !load_policy_file(options_.policy_path))
    throw std::runtime_error("cannot load the policy " + options_.policy_path);
  if (!options_.replay_path.empty()) {
    if (!open_file(options_.replay_path)) throw std::runtime_error("cannot replay " + options_.replay_path);
    if (options_.replay_frame) {
      const auto& frames = session_.episodes.back().recording->trajectory.frames;
      view_.cursor = std::min<std::size_t>(static_cast<std::size_t>(*options_.replay_frame),
                                           frames.empty() ? 0 : frames.size() - 1);
    }
  }
  if (automation_.bench()) {
    settings_.layers.set_all(true);  // --layers can then take some away, to measure them
    settings_.agent_labels = true;   // every agent and zone named, as the labels cost too
    settings_.force_labels = true;
    session_.auto_restart = true;
  }
  if (options_.ghosts || automation_.bench()) toggle_ghosts();  // the bench measures them too
  if (!options_.layers.empty()) apply_layer_spec(options_.layers);
  if (options_.play || automation_.bench()) steps_.play();
  if (!options_.validate_on.empty()) {
    const std::string& v = options_.validate_on;
    training_.inputs.validate_on = v == "none" ? 0 : v == "training" ? 1 : v == "tiers" ? 2 : 3;
    if (training_.inputs.validate_on == 3) training_.inputs.validate_folder = v;
  }
  training_.inputs.validate_per_tier = options_.validate_per_tier;
  if (automation_.wants_training()) {
    training_.inputs.episodes = automation_.train_episodes();
    training_.inputs.view_live = true;
    actions_.request(Command::start_training);
  }
  panels_.select_tab = options_.tab;
  EditModeConfig edit_config;
  edit_config.autosave_period_s = options_.autosave_period_s;
  edit_config.autosave = !options_.no_settings || options_.autosave_given;
  // Only a studio that autosaves takes (and locks) a slot: --no-settings touches nothing.
  if (edit_config.autosave) session_.autosave_slot = std::make_unique<editor::AutosaveSlot>(settings_directory());
  edit_config.autosave_file =
      session_.autosave_slot ? session_.autosave_slot->file() : settings_directory() / "autosave.json";
  edit_ = std::make_unique<EditMode>(edit_config);
  edit_->start(live_->scenario(), session_.scenario_path, options_.edit);
  if (!options_.input_script_path.empty())
    automation_.script() = InputScript::load(options_.input_script_path, options_.script_wait_limit_s);
  build_actions();
  layout_viewport();
  actions_.fit = true;
  timing_.vsync = !settings_.vsync;  // forces the first glfwSwapInterval call
  settings_saved_.text = settings_text(settings_);
  timing_.last_frame_start = std::chrono::steady_clock::now();
}

Studio::~Studio() {
  training_.worker.stop();
  scene_.renderer.reset();
}

void Studio::apply_layer_spec(const std::string& spec) {
  SceneLayers& l = settings_.layers;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    std::string item = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    start = comma == std::string::npos ? spec.size() + 1 : comma + 1;
    if (item.empty()) continue;
    bool on = true;
    if (item[0] == '+' || item[0] == '-') {
      on = item[0] == '+';
      item.erase(0, 1);
    }
    if (item == "all") {
      l.set_all(on);
      continue;
    }
    if (item == "none") {
      l.set_all(!on);
      continue;
    }
    const auto& fields = scene_layer_fields();
    const auto field =
        std::find_if(fields.begin(), fields.end(), [&](const SceneLayerField& f) { return item == f.option_name; });
    if (field != fields.end())
      l.*field->member = on;
    else
      std::cerr << "sfgm-studio: unknown layer '" << item << "' in --layers\n";
  }
}

int Studio::run() {
  int exit_code = 0;
  while (!should_close()) {
    const double dt = begin_frame();
    frame_input();
    frame_actions();
    timing_.phase_start = std::chrono::steady_clock::now();
    frame_advance(timing_.frame == 0 ? 0.0 : dt);
    frame_training();
    phase_done(BenchPhase::simulate, false);
    frame_panels();
    phase_done(BenchPhase::ui_build, false);
    render_frame();
    const bool stop = frame_automation();
    end_frame();
    if (stop) break;
    // Wall time: a training runs at the machine's speed, whatever the studio's clock says.
    if (automation_.training_overdue(std::chrono::duration<double>(timing_.frame_start - timing_.start_time).count())) {
      std::cerr << "sfgm-studio: training did not finish in 300 s\n";
      exit_code = 1;
      break;
    }
  }
  if (automation_.failed()) exit_code = 1;
  if (automation_.bench()) {
    BenchFrameStats stats;
    stats.width = static_cast<int>(ImGui::GetIO().DisplaySize.x);
    stats.height = static_cast<int>(ImGui::GetIO().DisplaySize.y);
    stats.scenario = live_->scenario().name;
    stats.scene_vertices = scene_.stats.vertices;
    stats.scene_circles = scene_.stats.circles;
    stats.overlay_vertices = scene_.overlay ? scene_.overlay->VtxBuffer.Size : 0;
    stats.scene_draw_calls = scene_.stats.draw_calls;
    const ImDrawData* ui = ImGui::GetDrawData();
    for (int i = 0; ui != nullptr && i < ui->CmdListsCount; ++i) stats.ui_draw_calls += ui->CmdLists[i]->CmdBuffer.Size;
    stats.ui_vertices = ui != nullptr ? ui->TotalVtxCount : 0;
    automation_.print_bench(stats, timing_.frame);
  }
  save_settings_if_changed(true);
  edit_->clean_exit();  // a clean exit leaves no autosave behind
  return exit_code;
}

bool Studio::should_close() {
  if (!glfwWindowShouldClose(window_->handle)) return false;
  if (quit_allowed()) return true;
  glfwSetWindowShouldClose(window_->handle, GLFW_FALSE);  // unsaved edits or a training: it asks first
  return false;
}

double Studio::begin_frame() {
  const bool want_vsync = settings_.vsync && !automation_.automated();
  if (want_vsync != timing_.vsync) {
    timing_.vsync = want_vsync;
    glfwSwapInterval(timing_.vsync ? 1 : 0);
  }
  glfwPollEvents();
  timing_.frame_start = std::chrono::steady_clock::now();
  const double wall_dt = std::chrono::duration<double>(timing_.frame_start - timing_.last_frame_start).count();
  timing_.last_frame_start = timing_.frame_start;
  if (wall_dt > 0) timing_.fps = timing_.fps * 0.95f + 0.05f / static_cast<float>(std::max(wall_dt, 1e-4));
  // What plays, sleeps and autosaves goes by the studio's clock; the fps above is the machine's.
  const double dt = timing_.clock.advance(wall_dt);
  timing_.now_s = timing_.clock.now_s();
  ImGui_ImplOpenGL3_NewFrame();
  if (timing_.frame == 0) use_nearest_font_filtering();
  ImGui_ImplGlfw_NewFrame();
  // ImGui's time (double-click interval, key repeat) by the same clock: the backend set it from
  // glfwGetTime.
  if (timing_.clock.fixed()) ImGui::GetIO().DeltaTime = static_cast<float>(timing_.clock.step_s());
  if (automation_.script()) {
    ScriptConditions now;
    now.clock_s = timing_.now_s;
    now.exporting = export_.has_value() || actions_.export_gif.has_value();
    now.training_frame_shown = view_.source == ViewSource::training && training_.frame_in_progress();
    now.training_playing =
        !training_.playing_acked && view_.source == ViewSource::episode && view_.episode == training_.playing_episode;
    now.training_ended = training_.ended_and_listed();
    apply_input_script(*automation_.script(), window_->handle, camera_, actions_, now);
  }
  ImGui::NewFrame();
  layout_viewport();
  return dt;
}

void Studio::render_frame() {
  export_render_frames();  // offscreen, before the window's own frame
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_->handle, &fb_w, &fb_h);
  glViewport(0, 0, fb_w, fb_h);
  // The docked panels' background (they draw none: kPanelFlags), in ImGui's own rounding of
  // the colour to bytes; the viewport is then covered by the scene, cleared to its background.
  const ImU32 panel = ImGui::GetColorU32(ImGuiCol_WindowBg);
  glClearColor(static_cast<float>(panel & 0xff) / 255.0f, static_cast<float>((panel >> 8) & 0xff) / 255.0f,
               static_cast<float>((panel >> 16) & 0xff) / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const ShownEpisode s = shown();
  if (edit_->active()) {
    int win_w = 1, win_h = 1;
    glfwGetWindowSize(window_->handle, &win_w, &win_h);
    scene_.renderer->begin(camera_);
    edit_->draw_scene(*scene_.renderer, camera_, scene_.palette);
    scene_.stats = scene_.renderer->flush_cached(
        fb_w, fb_h, static_cast<float>(fb_w) / static_cast<float>(std::max(win_w, 1)), scene_.palette.background);
  } else {
    draw_viewport_scene(*s.scenario, *s.frame, s.history, s.global_path);
  }
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  phase_done(BenchPhase::ui_raster, true);
}

void Studio::phase_done(BenchPhase phase, bool gpu) {
  if (!automation_.profiling()) return;
  if (gpu) glFinish();
  const auto now = std::chrono::steady_clock::now();
  automation_.add_phase(phase, std::chrono::duration<double, std::milli>(now - timing_.phase_start).count());
  timing_.phase_start = now;
}

bool Studio::frame_automation() {
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window_->handle, &fb_w, &fb_h);
  // A training started by --train-episodes holds the screenshot until it is done: as this
  // frame saw it (finished, so its kept episodes are listed), not as the worker is by now.
  const bool training_busy =
      automation_.wants_training() &&
      (training_.phase_seen != TrainingPhase::finished ||
       training_.plots.summaries.size() < static_cast<std::size_t>(automation_.train_episodes()));
  // So does a replay export (the screenshot shows it done).
  const bool last = automation_.is_last_frame(timing_.frame, training_busy || export_.has_value());
  // Read from the back buffer before the swap.
  if (last && automation_.screenshot()) automation_.write_outputs(render::capture_back_buffer(fb_w, fb_h), info());
  if (actions_.write_info) {
    std::ofstream(*actions_.write_info) << info().dump(2) << "\n";
    actions_.write_info.reset();
  }
  if (actions_.export_png) {
    const render::RgbaImage image = render::capture_back_buffer(fb_w, fb_h);
    notify(write_png(*actions_.export_png, image) ? "saved " + *actions_.export_png
                                                  : "cannot write " + *actions_.export_png);
    actions_.export_png.reset();
  }
  return last;
}

void Studio::end_frame() {
  timing_.phase_start = std::chrono::steady_clock::now();
  glfwSwapBuffers(window_->handle);
  phase_done(BenchPhase::swap, true);
  const auto end = std::chrono::steady_clock::now();
  automation_.frame_done(timing_.frame, std::chrono::duration<double, std::milli>(end - timing_.frame_start).count(),
                         std::chrono::duration<double, std::milli>(end - timing_.start_time).count());
  ++timing_.frame;
  if (timing_.now_s - settings_saved_.checked_s >= 1.0) {
    // Saved as soon as they change (checked once a second), so a crash or a kill loses at
    // most a second of layout and layer choices, not the whole session's.
    settings_saved_.checked_s = timing_.now_s;
    save_settings_if_changed(false);
  }
}

void Studio::save_settings_if_changed(bool force) {
  if (!automation_.persists_settings()) return;
  glfwGetWindowSize(window_->handle, &settings_.window_width, &settings_.window_height);
  settings_.speed = steps_.speed();  // the step controller owns the speed; the file keeps a copy
  std::string text = settings_text(settings_);
  if (!force && text == settings_saved_.text) return;
  save_settings(settings_, settings_file());
  settings_saved_.text = std::move(text);
}

}  // namespace sfgm::studio
