// Closing the studio: unsaved edits ask through edit mode's own prompt; a training whose
// policy was never saved asks Save / Discard / Cancel here, so closing the window does not
// throw away minutes of learning.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <array>
#include <cstdio>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {

bool Studio::quit_allowed() {
  if (!edit_->quit_allowed()) return false;
  const bool has_learning = training_.unsaved && training_.plots.summaries.size() > 0;
  if (!has_learning || training_quit_confirmed_) return true;
  ask_training_quit_ = true;
  return false;
}

void Studio::draw_quit_prompt() {
  static constexpr const char* kTitle = "Unsaved training";
  if (ask_training_quit_ && !ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  std::array<char, 512>& path = quit_policy_path_;
  if (ImGui::IsWindowAppearing()) std::snprintf(path.data(), path.size(), "%s", "studio.policy");
  const std::size_t episodes = training_.plots.summaries.size();
  ImGui::Text("The policy trained in this session (%zu episode%s) has not been saved.", episodes,
              episodes == 1 ? "" : "s");
  if (training_.active()) ImGui::TextDisabled("The training is still running; saving stops it first.");
  ImGui::SetNextItemWidth(360);
  ImGui::InputText("file", path.data(), path.size());
  auto close = [this] {
    ask_training_quit_ = false;
    ImGui::CloseCurrentPopup();
  };
  if (ImGui::Button("Save and quit", ImVec2(130, 0))) {
    training_.worker.stop();  // the learner as far as it got
    if (save_trained_policy(path.data())) {
      training_quit_confirmed_ = true;
      glfwSetWindowShouldClose(glfw_, GLFW_TRUE);
    }
    close();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard", ImVec2(110, 0))) {
    training_quit_confirmed_ = true;
    glfwSetWindowShouldClose(glfw_, GLFW_TRUE);
    close();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(110, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) close();
  ImGui::EndPopup();
}

}  // namespace sfgm::studio
