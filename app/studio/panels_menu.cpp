// Main menu bar, the Open / Save as / Export path prompts, help and about.
#include <imgui.h>

#include <array>
#include <cstring>
#include <filesystem>

#include "core/base/source_dir.hpp"
#include "app/studio/panels.hpp"

namespace sfgm::studio {
namespace {

using Prompt = PathPrompt::Kind;

void open_prompt(PathPrompt& s, Prompt p, const char* initial) {
  s.prompt = p;
  std::snprintf(s.path.data(), s.path.size(), "%s", initial);
  s.just_opened = true;
}

const char* prompt_title(Prompt p) {
  switch (p) {
    case Prompt::open: return "Open scenario or recording";
    case Prompt::save_as: return "Save scenario as";
    case Prompt::export_png: return "Export screenshot (PNG)";
    case Prompt::export_gif: return "Export replay (GIF)";
    case Prompt::export_csv: return "Export trajectory (CSV)";
    case Prompt::load_policy: return "Load policy";
    case Prompt::save_policy: return "Save policy";
    case Prompt::none: break;
  }
  return "";
}

void draw_prompt(PathPrompt& s, Actions& actions) {
  if (s.prompt == Prompt::none) return;
  const char* title = prompt_title(s.prompt);
  if (s.just_opened) {
    ImGui::OpenPopup(title);
    s.just_opened = false;
  }
  ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
  bool open = true;
  if (!ImGui::BeginPopupModal(title, &open)) {
    if (!open) s.prompt = Prompt::none;
    return;
  }
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText("path", s.path.data(), s.path.size(), ImGuiInputTextFlags_EnterReturnsTrue);
  if (s.prompt == Prompt::open) {
    // The project's scenarios, one click away.
    const std::filesystem::path dir = sfgm::data_dir() / "scenarios";
    std::error_code ec;
    ImGui::BeginChild("files", ImVec2(0, 180), true);
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.path().extension() != ".json") continue;
      const std::string name = entry.path().filename().string();
      if (ImGui::Selectable(name.c_str())) std::snprintf(s.path.data(), s.path.size(), "%s", entry.path().c_str());
    }
    ImGui::EndChild();
  }
  const bool ok = ImGui::Button("OK") || enter;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel");
  if (ok && s.path[0] != '\0') {
    const std::string path = s.path.data();
    switch (s.prompt) {
      case Prompt::open: actions.open_path = path; break;
      case Prompt::save_as: actions.save_path = path; break;
      case Prompt::export_png: actions.export_png = path; break;
      case Prompt::export_gif: actions.export_gif = path; break;
      case Prompt::export_csv: actions.export_csv = path; break;
      case Prompt::load_policy: actions.load_policy = path; break;
      case Prompt::save_policy: actions.save_policy = path; break;
      case Prompt::none: break;
    }
  }
  if (ok || cancel) {
    s.prompt = Prompt::none;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace

void draw_main_menu(StudioSettings& settings, StepController& steps, PathPrompt& prompt, Actions& actions,
                    bool training_active) {
  if (ImGui::BeginMainMenuBar()) {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Open...", "Ctrl+O")) open_prompt(prompt, Prompt::open, "");
      if (ImGui::BeginMenu("Open recent", !settings.recent_files.empty())) {
        for (const std::string& path : settings.recent_files)
          if (ImGui::MenuItem(path.c_str())) actions.open_path = path;
        ImGui::EndMenu();
      }
      if (ImGui::MenuItem("Save", "Ctrl+S")) actions.save_path = std::string();
      if (ImGui::MenuItem("Save as...")) open_prompt(prompt, Prompt::save_as, "scenario.json");
      ImGui::Separator();
      if (ImGui::MenuItem("Export screenshot (PNG)...", "F12")) open_prompt(prompt, Prompt::export_png, "sfgm-studio.png");
      if (ImGui::MenuItem("Export replay (GIF)...")) open_prompt(prompt, Prompt::export_gif, "replay.gif");
      if (ImGui::MenuItem("Export trajectory (CSV)...")) open_prompt(prompt, Prompt::export_csv, "trajectory.csv");
      ImGui::Separator();
      if (ImGui::MenuItem("Quit", "Ctrl+Q")) actions.quit = true;
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      SceneLayers& l = settings.layers;
      ImGui::MenuItem("Force vectors", "1", &l.forces);
      ImGui::MenuItem("LRF rays and hits", "2", &l.lrf);
      ImGui::MenuItem("Proxemic zones (Hall)", "3", &l.proxemics);
      ImGui::MenuItem("Interaction ellipse", "4", &l.interaction_ellipse);
      ImGui::MenuItem("State zones (Fig. 3)", "5", &l.state_zones);
      ImGui::MenuItem("Trails", "6", &l.trails);
      ImGui::MenuItem("Routes", "7", &l.routes);
      ImGui::MenuItem("People", nullptr, &l.people);
      ImGui::MenuItem("Partner", nullptr, &l.partner);
      ImGui::MenuItem("Obstacles", nullptr, &l.obstacles);
      ImGui::MenuItem("Goal", nullptr, &l.goal);
      if (ImGui::MenuItem("All layers on", "0")) l.set_all(true);
      ImGui::Separator();
      ImGui::MenuItem("Legend", "L", &settings.show_legend);
      ImGui::MenuItem("Left panel", "Ctrl+1", &settings.show_left_panel);
      ImGui::MenuItem("Right panel", "Ctrl+2", &settings.show_right_panel);
      ImGui::MenuItem("Timeline", "Ctrl+3", &settings.show_timeline);
      if (ImGui::MenuItem("Fit to scenario", "F")) actions.fit = true;
      ImGui::MenuItem("Vertical sync", nullptr, &settings.vsync);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Simulation")) {
      if (ImGui::MenuItem(steps.paused() ? "Play" : "Pause", "Space")) steps.toggle();
      if (ImGui::MenuItem("Step", "Right")) actions.step_forward = true;
      if (ImGui::MenuItem("Step back", "Left")) actions.step_back = true;
      if (ImGui::MenuItem("Continue from this frame", "B")) actions.branch = true;
      if (ImGui::MenuItem("Faster", "+")) steps.faster();
      if (ImGui::MenuItem("Slower", "-")) steps.slower();
      ImGui::Separator();
      if (ImGui::MenuItem("Reset", "R")) actions.reset = true;
      if (ImGui::MenuItem("New seed", "N")) actions.new_seed = true;
      ImGui::Separator();
      if (ImGui::MenuItem("Jump to collision", "C")) actions.jump_collision = true;
      if (ImGui::MenuItem("Jump to largest heading change", "H")) actions.jump_heading = true;
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Training")) {
      if (ImGui::MenuItem("Start", nullptr, false, !training_active)) actions.start_training = true;
      if (ImGui::MenuItem("Pause", nullptr, false, training_active)) actions.pause_training = true;
      if (ImGui::MenuItem("Resume", nullptr, false, training_active)) actions.resume_training = true;
      if (ImGui::MenuItem("Stop", nullptr, false, training_active)) actions.stop_training = true;
      ImGui::Separator();
      if (ImGui::MenuItem("Load policy...")) open_prompt(prompt, Prompt::load_policy, "assets/ql-sfgm.policy");
      if (ImGui::MenuItem("Save policy...")) open_prompt(prompt, Prompt::save_policy, "studio.policy");
      if (ImGui::MenuItem("Drive with trained policy")) actions.use_trained_policy = true;
      if (ImGui::MenuItem("Drive with fixed parameters")) actions.use_fixed_parameters = true;
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
      if (ImGui::MenuItem("Keyboard shortcuts", "F1")) actions.show_help = true;
      if (ImGui::MenuItem("About")) actions.show_about = true;
      ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
  }
  if (ImGui::GetIO().KeyCtrl && !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed('O', false))
    open_prompt(prompt, Prompt::open, "");
  draw_prompt(prompt, actions);
}

void draw_help_windows(Actions& actions) {
  if (actions.show_help) {
    ImGui::SetNextWindowSize(ImVec2(440, 0), ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Keyboard shortcuts", &actions.show_help, ImGuiWindowFlags_NoCollapse)) {
      static const char* const kRows[][2] = {
          {"Space", "play / pause"},        {"Right / Left", "step one decision / step back"},
          {"+ / -", "speed x2 / x0.5"},     {"R", "reset the episode"},
          {"N", "new seed"},                {"Home / End", "first / last frame"},
          {"C / H", "jump to collision / largest heading change"},
          {"F", "fit the scenario"},        {"Wheel", "zoom to cursor"},
          {"Middle / right drag", "pan"},   {"1..7", "layers: forces, LRF, proxemics, ellipse, zones, trails, routes"},
          {"0", "every layer on"},          {"L", "legend"},
          {"Ctrl+1/2/3", "left / right panel, timeline"}, {"Ctrl+O / Ctrl+S", "open / save"},
          {"F12", "screenshot to sfgm-studio.png"},       {"Ctrl+Q", "quit"}};
      if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
        for (const auto& row : kRows) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(row[0]);
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(row[1]);
        }
        ImGui::EndTable();
      }
    }
    ImGui::End();
  }
  if (actions.show_about) {
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("About SFGM Studio", &actions.show_about, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted("SFGM Studio 0.1");
      ImGui::TextUnformatted("A socially aware guide robot: the Social Force Guiding Model");
      ImGui::TextUnformatted("with Q-learning of its parameters (QL-SFGM).");
      ImGui::TextUnformatted("Dear ImGui " IMGUI_VERSION ", GLFW, OpenGL 3.3, Box2D.");
    }
    ImGui::End();
  }
}

}  // namespace sfgm::studio
