// Closing the studio: unsaved edits ask through edit mode's own prompt; a training whose
// policy was never saved asks Save / Discard / Cancel here, so closing the window does not
// throw away minutes of learning. Starting a new training over an unsaved one asks the same.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <array>
#include <cstdio>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {

bool Studio::quit_allowed() {
  if (!edit_->quit_allowed()) return false;
  const bool has_learning = training_.unsaved && training_.plots.summaries.size() > 0;
  if (!has_learning || dialogs_.training_quit_confirmed) return true;
  dialogs_.unsaved = UnsavedAsk::quit;
  return false;
}

void Studio::request_training_start() {
  // A finished training's policy not saved yet: the new one would replace it, so ask first.
  if (training_.unsaved && !training_.plots.summaries.empty() && !training_.active()) {
    dialogs_.unsaved = UnsavedAsk::new_training;
    return;
  }
  start_training();
}

void Studio::draw_quit_prompt() {
  static constexpr const char* kTitle = "Unsaved training";
  if (dialogs_.unsaved != UnsavedAsk::none && !ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
  const bool quitting = dialogs_.unsaved == UnsavedAsk::quit;
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  std::array<char, 512>& path = dialogs_.quit_policy_path;
  if (ImGui::IsWindowAppearing()) std::snprintf(path.data(), path.size(), "%s", "studio.policy");
  const std::size_t episodes = training_.plots.summaries.size();
  ImGui::Text("The policy trained in this session (%zu episode%s) has not been saved.", episodes,
              episodes == 1 ? "" : "s");
  if (training_.active()) ImGui::TextDisabled("The training is still running; saving stops it first.");
  if (!quitting) ImGui::TextDisabled("A new training replaces it (its kept episodes stay listed).");
  ImGui::SetNextItemWidth(360);
  ImGui::InputText("file", path.data(), path.size());
  auto close = [this] {
    dialogs_.unsaved = UnsavedAsk::none;
    ImGui::CloseCurrentPopup();
  };
  if (ImGui::Button(quitting ? "Save and quit" : "Save and start", ImVec2(130, 0))) {
    training_.worker.stop();  // the learner as far as it got
    if (save_trained_policy(path.data())) {
      if (quitting) {
        dialogs_.training_quit_confirmed = true;
        glfwSetWindowShouldClose(window_->handle, GLFW_TRUE);
      } else {
        start_training();
      }
    }
    close();
  }
  ImGui::SameLine();
  if (ImGui::Button(quitting ? "Discard" : "Discard and start", ImVec2(quitting ? 110 : 150, 0))) {
    if (quitting) {
      dialogs_.training_quit_confirmed = true;
      glfwSetWindowShouldClose(window_->handle, GLFW_TRUE);
    } else {
      start_training();
    }
    close();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(110, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) close();
  ImGui::EndPopup();
}

}  // namespace sfgm::studio
