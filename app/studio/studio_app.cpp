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

struct Studio::Window {
  GLFWwindow* handle = nullptr;
  bool imgui_glfw = false, imgui_gl = false;

  Window(int width, int height, bool visible, KeyQueue& keys) {
    glfwSetErrorCallback(
        [](int code, const char* text) { std::cerr << "GLFW error " << code << ": " << text << "\n"; });
    if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (is DISPLAY set? try xvfb-run)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    handle = glfwCreateWindow(width, height, "SFGM Studio", nullptr, nullptr);
    if (handle == nullptr) {
      glfwTerminate();
      throw std::runtime_error("cannot create a window with an OpenGL 3.3 core context");
    }
    glfwMakeContextCurrent(handle);
    install_key_queue(handle, keys);  // before ImGui's backend, which chains its key callback to it
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // panel state lives in our settings file
    imgui_glfw = ImGui_ImplGlfw_InitForOpenGL(handle, true);
    imgui_gl = ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~Window() {
    if (imgui_gl) ImGui_ImplOpenGL3_Shutdown();
    if (imgui_glfw) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(handle);
    glfwTerminate();
  }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
};

Studio::Studio(StudioOptions options)
    : options_(std::move(options)),
      automation_(options_),
      clock_(frame_step_s(options_)),
      start_time_(std::chrono::steady_clock::now()) {
  if (!options_.no_settings) settings_ = load_settings(settings_file());
  int width = settings_.window_width, height = settings_.window_height;
  if (automation_.automated()) width = 1280, height = 720;
  if (options_.window_width > 0) width = options_.window_width;
  if (options_.window_height > 0) height = options_.window_height;
  window_ = std::make_unique<Window>(width, height, true, keys_);
  glfw_ = window_->handle;
  float xs = 1.0f, ys = 1.0f;
  glfwGetWindowContentScale(window_->handle, &xs, &ys);
  ui_scale_ = std::clamp(std::max(xs, ys), 1.0f, 4.0f);  // HiDPI scale from the monitor
  apply_style(ui_scale_);
  load_font(ui_scale_);
  renderer_ = std::make_unique<render::BatchRenderer>();
  steps_.set_speed(settings_.speed);

  const std::string path = options_.scenario_path.empty() ? default_scenario_path() : options_.scenario_path;
  Scenario scenario = load_scenario(path);  // a bad scenario on the command line is fatal
  live_ = std::make_unique<LiveSimulation>(scenario, options_.seed_given ? options_.seed : scenario.seed,
                                           fixed_mid_levels());
  scenario_path_ = path;
  if (!options_.scenario_path.empty()) settings_.add_recent(path);
  if (!options_.policy_path.empty() && !load_policy_file(options_.policy_path))
    throw std::runtime_error("cannot load the policy " + options_.policy_path);
  if (!options_.replay_path.empty()) {
    if (!open_file(options_.replay_path)) throw std::runtime_error("cannot replay " + options_.replay_path);
    if (options_.replay_frame) {
      const auto& frames = episodes_.back().recording->trajectory.frames;
      view_.cursor = std::min<std::size_t>(static_cast<std::size_t>(*options_.replay_frame),
                                           frames.empty() ? 0 : frames.size() - 1);
    }
  }
  if (automation_.bench()) {
    settings_.layers.set_all(true);  // --layers can then take some away, to measure them
    settings_.agent_labels = true;   // every agent and zone named, as the labels cost too
    settings_.force_labels = true;
    auto_restart_ = true;
  }
  if (options_.ghosts || automation_.bench()) toggle_ghosts();  // the bench measures them too
  if (!options_.layers.empty()) apply_layer_spec(options_.layers);
  if (options_.play || automation_.bench()) steps_.play();
  if (automation_.wants_training()) {
    training_.inputs.episodes = automation_.train_episodes();
    training_.inputs.view_live = true;
    actions_.request(Command::start_training);
  }
  select_tab_ = options_.tab;
  EditModeConfig edit_config;
  edit_config.autosave_period_s = options_.autosave_period_s;
  edit_config.autosave = !options_.no_settings || options_.autosave_given;
  // Only a studio that autosaves takes (and locks) a slot: --no-settings touches nothing.
  if (edit_config.autosave) autosave_slot_ = std::make_unique<editor::AutosaveSlot>(settings_directory());
  edit_config.autosave_file = autosave_slot_ ? autosave_slot_->file() : settings_directory() / "autosave.json";
  edit_ = std::make_unique<EditMode>(edit_config);
  edit_->start(live_->scenario(), scenario_path_, options_.edit);
  if (!options_.input_script_path.empty())
    input_script_ = InputScript::load(options_.input_script_path, options_.script_wait_limit_s);
  build_actions();
  layout_viewport();
  actions_.fit = true;
  vsync_ = !settings_.vsync;  // forces the first glfwSwapInterval call
  saved_settings_text_ = settings_text(settings_);
  last_frame_start_ = std::chrono::steady_clock::now();
}

Studio::~Studio() {
  training_.worker.stop();
  renderer_.reset();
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
    phase_start_ = std::chrono::steady_clock::now();
    frame_advance(frame_ == 0 ? 0.0 : dt);
    frame_training();
    phase_done(BenchPhase::simulate, false);
    frame_panels();
    phase_done(BenchPhase::ui_build, false);
    render_frame();
    const bool stop = frame_automation();
    end_frame();
    if (stop) break;
    // Wall time: a training runs at the machine's speed, whatever the studio's clock says.
    if (automation_.training_overdue(std::chrono::duration<double>(frame_start_ - start_time_).count())) {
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
    stats.scene_vertices = scene_stats_.vertices;
    stats.scene_draw_calls = scene_stats_.draw_calls;
    const ImDrawData* ui = ImGui::GetDrawData();
    for (int i = 0; ui != nullptr && i < ui->CmdListsCount; ++i) stats.ui_draw_calls += ui->CmdLists[i]->CmdBuffer.Size;
    stats.ui_vertices = ui != nullptr ? ui->TotalVtxCount : 0;
    automation_.print_bench(stats, frame_);
  }
  save_settings_if_changed(true);
  edit_->clean_exit();  // a clean exit leaves no autosave behind
  return exit_code;
}

bool Studio::should_close() {
  if (!glfwWindowShouldClose(glfw_)) return false;
  if (quit_allowed()) return true;
  glfwSetWindowShouldClose(glfw_, GLFW_FALSE);  // unsaved edits or a training: it asks first
  return false;
}

double Studio::begin_frame() {
  const bool want_vsync = settings_.vsync && !automation_.automated();
  if (want_vsync != vsync_) {
    vsync_ = want_vsync;
    glfwSwapInterval(vsync_ ? 1 : 0);
  }
  glfwPollEvents();
  frame_start_ = std::chrono::steady_clock::now();
  const double wall_dt = std::chrono::duration<double>(frame_start_ - last_frame_start_).count();
  last_frame_start_ = frame_start_;
  if (wall_dt > 0) fps_ = fps_ * 0.95f + 0.05f / static_cast<float>(std::max(wall_dt, 1e-4));
  // What plays, sleeps and autosaves goes by the studio's clock; the fps above is the machine's.
  const double dt = clock_.advance(wall_dt);
  now_s_ = clock_.now_s();
  ImGui_ImplOpenGL3_NewFrame();
  if (frame_ == 0) use_nearest_font_filtering();
  ImGui_ImplGlfw_NewFrame();
  // ImGui's time (double-click interval, key repeat) by the same clock: the backend set it from
  // glfwGetTime.
  if (clock_.fixed()) ImGui::GetIO().DeltaTime = static_cast<float>(clock_.step_s());
  if (input_script_) {
    ScriptConditions now;
    now.clock_s = now_s_;
    now.exporting = export_.has_value() || actions_.export_gif.has_value();
    now.training_frame_shown =
        view_.source == ViewSource::training && training_.has_frame &&
        (training_.phase_seen == TrainingPhase::running || training_.phase_seen == TrainingPhase::paused);
    now.training_playing =
        !training_.playing_acked && view_.source == ViewSource::episode && view_.episode == training_.playing_episode;
    now.training_ended = training_.phase_seen == TrainingPhase::finished && training_.recordings_listed;
    apply_input_script(*input_script_, glfw_, camera_, actions_, now);
  }
  ImGui::NewFrame();
  layout_viewport();
  return dt;
}

void Studio::render_frame() {
  export_render_frames();  // offscreen, before the window's own frame
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(glfw_, &fb_w, &fb_h);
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
    glfwGetWindowSize(glfw_, &win_w, &win_h);
    renderer_->begin(camera_);
    edit_->draw_scene(*renderer_, camera_, palette_);
    scene_stats_ = renderer_->flush_cached(
        fb_w, fb_h, static_cast<float>(fb_w) / static_cast<float>(std::max(win_w, 1)), palette_.background);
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
  automation_.add_phase(phase, std::chrono::duration<double, std::milli>(now - phase_start_).count());
  phase_start_ = now;
}

bool Studio::frame_automation() {
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(glfw_, &fb_w, &fb_h);
  // A training started by --train-episodes holds the screenshot until it is done: as this
  // frame saw it (finished, so its kept episodes are listed), not as the worker is by now.
  const bool training_busy =
      automation_.wants_training() &&
      (training_.phase_seen != TrainingPhase::finished ||
       training_.plots.summaries.size() < static_cast<std::size_t>(automation_.train_episodes()));
  // So does a replay export (the screenshot shows it done).
  const bool last = automation_.is_last_frame(frame_, training_busy || export_.has_value());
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
  phase_start_ = std::chrono::steady_clock::now();
  glfwSwapBuffers(glfw_);
  phase_done(BenchPhase::swap, true);
  const auto end = std::chrono::steady_clock::now();
  automation_.frame_done(frame_, std::chrono::duration<double, std::milli>(end - frame_start_).count(),
                         std::chrono::duration<double, std::milli>(end - start_time_).count());
  ++frame_;
  if (now_s_ - settings_checked_s_ >= 1.0) {
    // Saved as soon as they change (checked once a second), so a crash or a kill loses at
    // most a second of layout and layer choices, not the whole session's.
    settings_checked_s_ = now_s_;
    save_settings_if_changed(false);
  }
}

void Studio::save_settings_if_changed(bool force) {
  if (!automation_.persists_settings()) return;
  glfwGetWindowSize(glfw_, &settings_.window_width, &settings_.window_height);
  settings_.speed = steps_.speed();  // the step controller owns the speed; the file keeps a copy
  std::string text = settings_text(settings_);
  if (!force && text == saved_settings_text_) return;
  save_settings(settings_, settings_file());
  saved_settings_text_ = std::move(text);
}

}  // namespace sfgm::studio
