// Window and context set-up, the main loop and the automation flags.
#include "app/studio/studio_app.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/studio/export.hpp"
#include "core/io/policy_io.hpp"
#include "core/io/scenario_io.hpp"
#include "render/framebuffer_capture.hpp"

namespace sfgm::studio {

struct Studio::Window {
  GLFWwindow* handle = nullptr;
  bool imgui_glfw = false, imgui_gl = false;

  Window(int width, int height, bool visible) {
    glfwSetErrorCallback([](int code, const char* text) { std::cerr << "GLFW error " << code << ": " << text << "\n"; });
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

namespace {

void apply_style(float scale) {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.TabRounding = 3.0f;
  style.WindowBorderSize = 0.0f;
  style.FramePadding = ImVec2(6, 4);
  style.ItemSpacing = ImVec2(7, 5);
  ImVec4* c = style.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.135f, 0.143f, 0.157f, 1.0f);
  c[ImGuiCol_MenuBarBg] = ImVec4(0.165f, 0.173f, 0.188f, 1.0f);
  c[ImGuiCol_PopupBg] = ImVec4(0.15f, 0.16f, 0.175f, 0.98f);
  c[ImGuiCol_FrameBg] = ImVec4(0.20f, 0.21f, 0.235f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.26f, 0.28f, 0.31f, 1.0f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.30f, 0.32f, 0.36f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.22f, 0.235f, 0.26f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.28f, 0.30f, 0.34f, 1.0f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.32f, 0.34f, 0.38f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.23f, 0.245f, 0.275f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.95f, 0.55f, 0.15f, 0.55f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.95f, 0.55f, 0.15f, 0.8f);
  c[ImGuiCol_CheckMark] = ImVec4(1.0f, 0.62f, 0.18f, 1.0f);
  c[ImGuiCol_SliderGrab] = ImVec4(1.0f, 0.62f, 0.18f, 0.8f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(1.0f, 0.70f, 0.30f, 1.0f);
  c[ImGuiCol_Tab] = ImVec4(0.19f, 0.20f, 0.22f, 1.0f);
  c[ImGuiCol_TabHovered] = ImVec4(0.95f, 0.55f, 0.15f, 0.55f);
  c[ImGuiCol_TabActive] = ImVec4(0.30f, 0.31f, 0.35f, 1.0f);
  c[ImGuiCol_PlotLines] = ImVec4(1.0f, 0.62f, 0.18f, 1.0f);
  c[ImGuiCol_PlotHistogram] = ImVec4(1.0f, 0.62f, 0.18f, 1.0f);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.03f);
  style.ScaleAllSizes(scale);
}

void load_font(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  const char* candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                              "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf"};
  for (const char* path : candidates) {
    if (!std::filesystem::exists(path)) continue;
    if (io.Fonts->AddFontFromFileTTF(path, std::round(14.0f * scale)) != nullptr) return;
  }
  ImFontConfig config;
  config.SizePixels = std::round(13.0f * scale);
  io.Fonts->AddFontDefault(&config);
}

// Glyphs are rasterised at the display size and drawn at whole pixels, so nearest
// filtering looks the same as linear and is much cheaper for a software rasteriser.
void use_nearest_font_filtering() {
  const auto texture = static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
  if (texture == 0) return;
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double frac = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - frac) + v[i + 1] * frac : v[i];
}

}  // namespace

Studio::Studio(StudioOptions options) : options_(std::move(options)), start_time_(std::chrono::steady_clock::now()) {
  if (!options_.no_settings) settings_ = load_settings(settings_file());
  const bool automated = !options_.screenshot_path.empty() || options_.bench_frames > 0;
  int width = settings_.window_width, height = settings_.window_height;
  if (automated) width = 1280, height = 720;
  if (options_.window_width > 0) width = options_.window_width;
  if (options_.window_height > 0) height = options_.window_height;
  window_ = std::make_unique<Window>(width, height, true);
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
  settings_.add_recent(path);
  if (!options_.policy_path.empty()) {
    auto policy = std::make_shared<Policy>(load_policy(options_.policy_path));
    loaded_policy_ = policy;
    use_policy(std::shared_ptr<const QLearner>(policy, &policy->learner),
               "policy " + std::filesystem::path(options_.policy_path).filename().string());
  }
  if (!options_.replay_path.empty()) {
    if (!open_file(options_.replay_path)) throw std::runtime_error("cannot replay " + options_.replay_path);
    if (options_.replay_frame) {
      const auto& frames = episodes_.back().recording->trajectory.frames;
      view_.cursor = std::min<std::size_t>(static_cast<std::size_t>(*options_.replay_frame),
                                           frames.empty() ? 0 : frames.size() - 1);
    }
  }
  if (options_.bench_frames > 0) {
    settings_.layers.set_all(true);  // --layers can then take some away, to measure them
    auto_restart_ = true;
  }
  if (!options_.layers.empty()) apply_layer_spec(options_.layers);
  if (options_.play || options_.bench_frames > 0) steps_.play();
  select_tab_ = options_.tab;
  EditModeConfig edit_config;
  edit_config.autosave_period_s = options_.autosave_period_s;
  edit_config.autosave = !options_.no_settings || options_.autosave_given;
  // Only a studio that autosaves takes (and locks) a slot: --no-settings touches nothing.
  if (edit_config.autosave) autosave_slot_ = std::make_unique<editor::AutosaveSlot>(settings_directory());
  edit_config.autosave_file = autosave_slot_ ? autosave_slot_->file() : settings_directory() / "autosave.json";
  edit_ = std::make_unique<EditMode>(edit_config);
  edit_->start(live_->scenario(), scenario_path_, options_.edit);
  if (!options_.input_script_path.empty()) input_script_ = InputScript::load(options_.input_script_path);
  layout_viewport();
  actions_.fit = true;
}

Studio::~Studio() {
  training_.stop();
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
    const auto field = std::find_if(fields.begin(), fields.end(),
                                    [&](const SceneLayerField& f) { return item == f.option_name; });
    if (field != fields.end())
      l.*field->member = on;
    else
      std::cerr << "sfgm-studio: unknown layer '" << item << "' in --layers\n";
  }
}

int Studio::run() {
  const bool bench = options_.bench_frames > 0;
  const bool screenshot = !options_.screenshot_path.empty();
  const int frame_limit = bench ? options_.bench_frames : (screenshot ? std::max(1, options_.frames) : -1);
  std::vector<double> frame_ms;
  frame_ms.reserve(static_cast<std::size_t>(std::max(0, frame_limit)));
  double first_frame_ms = -1.0;
  bool vsync = !settings_.vsync;  // forces the first glfwSwapInterval call
  auto last = std::chrono::steady_clock::now();
  int frame = 0;
  bool training_requested = options_.train_episodes > 0;
  if (training_requested) {
    training_inputs_.episodes = options_.train_episodes;
    training_inputs_.view_live = true;
    actions_.start_training = true;
  }
  int exit_code = 0;
  const bool persist_settings = !options_.no_settings && !bench && !screenshot;
  std::string saved_settings_text = settings_text(settings_);
  double settings_checked_s = 0.0;
  while (!glfwWindowShouldClose(window_->handle)) {
    const bool want_vsync = settings_.vsync && !bench && !screenshot;
    if (want_vsync != vsync) {
      vsync = want_vsync;
      glfwSwapInterval(vsync ? 1 : 0);
    }
    glfwPollEvents();
    if (glfwWindowShouldClose(window_->handle) && !edit_->quit_allowed())
      glfwSetWindowShouldClose(window_->handle, GLFW_FALSE);  // unsaved edits: it asks first
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    now_s_ = std::chrono::duration<double>(now - start_time_).count();
    if (dt > 0) fps_ = fps_ * 0.95f + 0.05f / static_cast<float>(std::max(dt, 1e-4));

    ImGui_ImplOpenGL3_NewFrame();
    if (frame == 0) use_nearest_font_filtering();
    ImGui_ImplGlfw_NewFrame();
    if (input_script_) input_script_->apply(window_->handle, camera_, actions_);
    ImGui::NewFrame();
    layout_viewport();
    frame_input();
    frame_actions();
    if (actions_.quit) {
      if (edit_->quit_allowed()) glfwSetWindowShouldClose(window_->handle, GLFW_TRUE);
      actions_.quit = false;
    }
    frame_advance(frame == 0 ? 0.0 : dt);
    frame_training();
    frame_panels();

    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window_->handle, &fb_w, &fb_h);
    glViewport(0, 0, fb_w, fb_h);
    const Color& bg = palette_.background;
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    frame_scene();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    // Automation: a training started from the UI holds the screenshot until it is done.
    const bool training_busy = training_requested && (training_.phase() == TrainingPhase::running ||
                                                       plots_.summaries.size() < static_cast<std::size_t>(options_.train_episodes));
    const bool last_frame = frame_limit > 0 && frame + 1 >= frame_limit && !training_busy;
    if (screenshot && last_frame) {
      const render::RgbaImage image = render::capture_back_buffer(fb_w, fb_h);
      if (!write_png(options_.screenshot_path, image)) {
        std::cerr << "sfgm-studio: cannot write " << options_.screenshot_path << "\n";
        exit_code = 1;
      }
      if (!options_.info_path.empty()) write_info(options_.info_path);
    }
    if (actions_.export_png) {
      const render::RgbaImage image = render::capture_back_buffer(fb_w, fb_h);
      notify(write_png(*actions_.export_png, image) ? "saved " + *actions_.export_png
                                                    : "cannot write " + *actions_.export_png);
      actions_.export_png.reset();
    }
    glfwSwapBuffers(window_->handle);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - now).count();
    if (first_frame_ms < 0)
      first_frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_time_).count();
    if (bench && frame > 0) frame_ms.push_back(ms + 0.0);
    ++frame;
    if (last_frame) break;
    if (persist_settings && now_s_ - settings_checked_s >= 1.0) {
      // Saved as soon as they change (checked once a second), so a crash or a kill loses at
      // most a second of layout and layer choices, not the whole session's.
      settings_checked_s = now_s_;
      glfwGetWindowSize(window_->handle, &settings_.window_width, &settings_.window_height);
      std::string text = settings_text(settings_);
      if (text != saved_settings_text) {
        save_settings(settings_, settings_file());
        saved_settings_text = std::move(text);
      }
    }
    if (training_requested && now_s_ > 300.0) {
      std::cerr << "sfgm-studio: training did not finish in 300 s\n";
      exit_code = 1;
      break;
    }
  }
  if (bench) {
    // Frame time: wall time from one frame's start to the next one's, vsync off.
    std::vector<double> intervals;
    std::printf("sfgm-studio bench: %d frames at %dx%d, every layer on, scenario %s\n", frame,
                static_cast<int>(ImGui::GetIO().DisplaySize.x), static_cast<int>(ImGui::GetIO().DisplaySize.y),
                live_->scenario().name.c_str());
    std::printf("first_frame_ms %.1f\n", first_frame_ms);
    std::printf("frame_ms p50 %.2f p90 %.2f p99 %.2f max %.2f\n", percentile(frame_ms, 0.5), percentile(frame_ms, 0.9),
                percentile(frame_ms, 0.99), percentile(frame_ms, 1.0));
    const ImDrawData* ui = ImGui::GetDrawData();
    int ui_commands = 0;
    for (int i = 0; ui != nullptr && i < ui->CmdListsCount; ++i) ui_commands += ui->CmdLists[i]->CmdBuffer.Size;
    std::printf("last frame: scene %zu vertices in %d draw call(s); ui %d vertices in %d draw calls\n",
                scene_stats_.vertices, scene_stats_.draw_calls, ui != nullptr ? ui->TotalVtxCount : 0, ui_commands);
    const double median = percentile(frame_ms, 0.5);
    std::printf("fps %.1f\n", median > 0 ? 1000.0 / median : 0.0);
    std::fflush(stdout);
  }
  if (persist_settings) {
    glfwGetWindowSize(window_->handle, &settings_.window_width, &settings_.window_height);
    save_settings(settings_, settings_file());
  }
  edit_->clean_exit();  // a clean exit leaves no autosave behind
  return exit_code;
}

void Studio::write_info(const std::string& path) const {
  const ShownEpisode s = shown();
  const Frame& f = *s.frame;
  const Vec2 px = camera_.world_to_screen(f.robot.position);
  const render::ScreenRect& vp = camera_.viewport();
  auto color = [](const Color& c) { return nlohmann::json::array({c.r, c.g, c.b, c.a}); };
  const SceneLayers& l = settings_.layers;
  nlohmann::json info = {
      {"source", view_.source == ViewSource::live ? "live" : view_.source == ViewSource::episode ? "episode" : "training"},
      {"cursor", view_.cursor},
      {"frame_index", f.index},
      {"time_s", f.time_s},
      {"frame_count", s.frame_count},
      {"robot", {{"x", f.robot.position.x()}, {"y", f.robot.position.y()}, {"heading_rad", f.robot.heading_rad}}},
      {"robot_px", {px.x(), px.y()}},
      {"camera", {{"center", {camera_.center().x(), camera_.center().y()}},
                  {"pixels_per_m", camera_.pixels_per_m()},
                  {"viewport", {vp.x, vp.y, vp.width, vp.height}}}},
      {"display", {ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y}},
      {"layers", {{"forces", l.forces}, {"lrf", l.lrf}, {"proxemics", l.proxemics},
                  {"ellipse", l.interaction_ellipse}, {"zones", l.state_zones}, {"trails", l.trails}}},
      {"palette", {{"background", color(palette_.background)}, {"robot", color(palette_.robot)},
                   {"lrf_ray", color(palette_.lrf_ray)}, {"lrf_hit", color(palette_.lrf_hit_obstacle)}}},
      {"training", {{"episodes_plotted", plots_.returns.size()},
                    {"returns", plots_.returns},
                    {"success_rate", plots_.success_rate},
                    {"epsilon", plots_.epsilon},
                    {"steps", plots_.steps}}},
      {"scan_beams", f.scan.ranges_m.size()},
      {"scenario", s.scenario->name}};
  std::ofstream(path) << info.dump(2) << "\n";
}

}  // namespace sfgm::studio
