// Viewport overlays drawn with ImGui draw lists: scale bar, legend, status line.
#include <imgui.h>

#include <cstdio>

#include "app/studio/panels.hpp"
#include "render/grid.hpp"

namespace sfgm::studio {
namespace {

ImU32 to_u32(const Color& c, float alpha = -1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha < 0 ? c.a : alpha));
}

}  // namespace

void draw_scale_bar(ImDrawList* list, const render::Camera& camera) {
  const render::ScreenRect& vp = camera.viewport();
  const double step = render::grid_step_m(camera.pixels_per_m(), 80.0);
  const float length = static_cast<float>(step * camera.pixels_per_m());
  const ImVec2 a(vp.x + 16, vp.y + vp.height - 20), b(a.x + length, a.y);
  const ImU32 white = IM_COL32(230, 232, 238, 230);
  list->AddRectFilled(ImVec2(a.x - 8, a.y - 22), ImVec2(b.x + 8, a.y + 8), IM_COL32(20, 22, 26, 170));
  list->AddLine(a, b, white, 2.0f);
  list->AddLine(ImVec2(a.x, a.y - 5), ImVec2(a.x, a.y + 3), white, 2.0f);
  list->AddLine(ImVec2(b.x, b.y - 5), ImVec2(b.x, b.y + 3), white, 2.0f);
  char text[32];
  std::snprintf(text, sizeof text, step >= 1.0 ? "%.0f m" : "%.1f m", step);
  list->AddText(ImVec2(a.x + length * 0.5f - ImGui::CalcTextSize(text).x * 0.5f, a.y - 19), white, text);
}

std::vector<LegendEntry> legend_entries(const SceneLayers& layers, const ScenePalette& p,
                                        const std::vector<LegendEntry>& extra) {
  std::vector<LegendEntry> entries;
  if (layers.robot) entries.push_back({"robot (P3DX)", p.robot});
  if (layers.partner) entries.push_back({"partner, head", p.partner});
  if (layers.people) entries.push_back({"people", p.person});
  if (layers.goal) entries.push_back({"goal", p.goal});
  if (layers.path) entries.push_back({"global path, e0 aim", p.global_path});
  if (layers.obstacles) entries.push_back({"wall", p.wall});
  if (layers.lrf) entries.push_back({"LRF hits", p.lrf_hit_obstacle});
  if (layers.proxemics) {
    entries.push_back({"intimate 0.45 m", p.intimate});
    entries.push_back({"personal 1.2 m", p.personal});
    entries.push_back({"social 3.6 m", p.social});
  }
  if (layers.state_zones) {
    entries.push_back({"static zone lit", p.zone_static_active});
    entries.push_back({"dynamic zone lit", p.zone_dynamic_active});
    entries.push_back({"partner zone lit", p.zone_partner_active});
  }
  if (layers.forces)
    for (std::size_t i = 0; i < kForceTermCount; ++i)
      if (layers.force_terms[i]) entries.push_back({force_term_name(force_term_at(i)), p.forces[i]});
  if (layers.people_forces) {
    static const char* const kNames[kPersonForceTermCount] = {"person: goal", "person: people", "person: robot",
                                                              "person: avoid", "person: walls"};
    for (std::size_t i = 0; i < kPersonForceTermCount; ++i) entries.push_back({kNames[i], p.people_forces[i]});
  }
  entries.insert(entries.end(), extra.begin(), extra.end());
  return entries;
}

namespace {

float entry_width(const LegendEntry& e) { return ImGui::GetFontSize() + 14.0f + ImGui::CalcTextSize(e.name.c_str()).x; }

// Rows of entries flowed left to right within `width` (after the scale bar's place).
int legend_rows(const std::vector<LegendEntry>& entries, float width, const std::string& note) {
  if (entries.empty()) return 0;
  int rows = 1;
  float x = 0.0f;
  for (const LegendEntry& e : entries) {
    const float w = entry_width(e);
    if (x > 0.0f && x + w > width) {
      ++rows;
      x = 0.0f;
    }
    x += w;
  }
  if (!note.empty() && x + ImGui::CalcTextSize(note.c_str()).x + 12.0f > width) ++rows;
  return rows;
}

constexpr float kScaleBarRoom = 150.0f;  // the scale bar sits at the strip's left

}  // namespace

float legend_strip_height(const SceneLayers& layers, float viewport_width, const std::vector<LegendEntry>& extra) {
  const std::vector<LegendEntry> entries = legend_entries(layers, ScenePalette{}, extra);
  const int rows =
      legend_rows(entries, viewport_width - kScaleBarRoom - 16.0f, "arrows: 1 m = 200 N, F_g F_guide in m/s");
  return 12.0f + ImGui::GetTextLineHeightWithSpacing() * static_cast<float>(std::max(rows, 1));
}

void draw_legend(ImDrawList* list, const render::Camera& camera, const SceneLayers& layers, const ScenePalette& p,
                 const std::string& arrow_note, const std::vector<LegendEntry>& extra) {
  // A strip along the viewport's bottom: the camera's fit leaves it free (Studio::fit_camera),
  // so the legend does not cover the scene.
  const std::vector<LegendEntry> entries = legend_entries(layers, p, extra);
  if (entries.empty()) return;
  const render::ScreenRect& vp = camera.viewport();
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const float x0 = vp.x + kScaleBarRoom, width = vp.width - kScaleBarRoom - 16.0f;
  const std::string note = layers.forces ? arrow_note : std::string();
  const int rows = legend_rows(entries, width, note);
  const float height = 8.0f + line * static_cast<float>(rows);
  const ImVec2 o(x0, vp.y + vp.height - height - 4.0f);
  list->AddRectFilled(o, ImVec2(vp.x + vp.width - 6.0f, o.y + height), IM_COL32(20, 22, 26, 200));
  const float s = ImGui::GetFontSize();
  float x = 0.0f, y = o.y + 4.0f;
  for (const LegendEntry& e : entries) {
    const float w = entry_width(e);
    if (x > 0.0f && x + w > width) {
      x = 0.0f;
      y += line;
    }
    list->AddRectFilled(ImVec2(o.x + 8 + x, y + 2), ImVec2(o.x + 8 + x + s, y + s), to_u32(e.color, 1.0f));
    list->AddText(ImVec2(o.x + 8 + x + s + 5, y), IM_COL32(225, 228, 235, 255), e.name.c_str());
    x += w;
  }
  if (!note.empty()) {
    const float nw = ImGui::CalcTextSize(note.c_str()).x + 12.0f;
    if (x > 0.0f && x + nw > width) {
      x = 0.0f;
      y += line;
    }
    list->AddText(ImVec2(o.x + 8 + x + 4, y), IM_COL32(170, 175, 185, 255), note.c_str());
  }
}

void draw_viewport_status(ImDrawList* list, const render::Camera& camera, const std::string& text) {
  const render::ScreenRect& vp = camera.viewport();
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  const ImVec2 o(vp.x + 10, vp.y + 10);
  list->AddRectFilled(o, ImVec2(o.x + size.x + 12, o.y + size.y + 8), IM_COL32(20, 22, 26, 190));
  list->AddText(ImVec2(o.x + 6, o.y + 4), IM_COL32(225, 228, 235, 255), text.c_str());
}

}  // namespace sfgm::studio
