#include "app/studio/ui_theme.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <cstdint>
#include <filesystem>

namespace sfgm::studio {

void apply_style(float scale) {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  // Square frames, grabs and tabs: a rounded frame is some forty vertices of anti-aliased fan,
  // a square one four, and a software rasteriser (Mesa llvmpipe) pays per triangle.
  style.FrameRounding = 0.0f;
  style.GrabRounding = 0.0f;
  style.TabRounding = 0.0f;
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

}  // namespace sfgm::studio
