#include "app/studio/plot_widget.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/core/plot_axes.hpp"

namespace sfgm::studio {
namespace {

ImU32 colour_of(const Color& c, float alpha) {
  return IM_COL32(static_cast<int>(c.r * 255), static_cast<int>(c.g * 255), static_cast<int>(c.b * 255),
                  static_cast<int>(alpha * 255));
}

// The title and the last value (or the marked one), at `at`; returns its box.
std::array<float, 4> draw_title(ImDrawList* list, const std::vector<float>& values, const std::vector<float>& average,
                                const PlotStyle& style, ImVec2 at) {
  const std::size_t n = values.size();
  const std::size_t shown = style.marker >= 0 ? std::min(static_cast<std::size_t>(style.marker), n - 1) : n - 1;
  char value[48];
  std::snprintf(value, sizeof value, style.value_format.c_str(), static_cast<double>(values[shown]));
  std::string head = style.title + "  " + value;
  if (!average.empty()) {
    char avg[48];
    std::snprintf(avg, sizeof avg, style.value_format.c_str(), static_cast<double>(average[shown]));
    head += "  (mean of " + std::to_string(style.moving_average) + ": " + avg + ")";
  }
  const ImVec2 head_size = ImGui::CalcTextSize(head.c_str());
  list->AddText(at, colour_of(style.colour, 1.0f), head.c_str());
  return {at.x, at.y, at.x + head_size.x, at.y + head_size.y};
}

// Under the mouse: a line at the nearest point and its value (and mean) as a tooltip.
void draw_hover_tip(ImDrawList* list, const std::vector<float>& values, const std::vector<float>& average,
                    const PlotStyle& style, ImVec2 p0, ImVec2 p1) {
  const std::size_t n = values.size();
  auto sx = [&](double i) {
    return n > 1 ? p0.x + (p1.x - p0.x) * static_cast<float>(i / static_cast<double>(n - 1)) : 0.5f * (p0.x + p1.x);
  };
  const float mx = ImGui::GetIO().MousePos.x;
  const double f = std::clamp(static_cast<double>((mx - p0.x) / std::max(p1.x - p0.x, 1.0f)), 0.0, 1.0);
  const auto i = static_cast<std::size_t>(std::lround(f * static_cast<double>(n - 1)));
  list->AddLine(ImVec2(sx(static_cast<double>(i)), p0.y), ImVec2(sx(static_cast<double>(i)), p1.y),
                IM_COL32(255, 255, 255, 90));
  char tip[48];
  std::snprintf(tip, sizeof tip, style.value_format.c_str(), static_cast<double>(values[i]));
  std::string line = style.x_unit + " " + tick_label(style.x_first + style.x_step * static_cast<double>(i), 1.0) +
                     ": " + style.title + " " + tip;
  if (!average.empty()) {
    std::snprintf(tip, sizeof tip, style.value_format.c_str(), static_cast<double>(average[i]));
    line += "  (mean " + std::string(tip) + ")";
  }
  ImGui::SetTooltip("%s", line.c_str());
}

}  // namespace

PlotDrawn draw_plot(const char* id, const std::vector<float>& values, const PlotStyle& style) {
  PlotDrawn drawn;
  const float font = ImGui::GetFontSize();
  const float width = std::max(ImGui::GetContentRegionAvail().x, 8.0f * font);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  // The title on a line of its own above the curves, never under them.
  const float title_h = ImGui::GetTextLineHeight() + 2.0f;
  ImGui::InvisibleButton(id, ImVec2(width, title_h + style.height_px + font * 1.2f));
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* list = ImGui::GetWindowDrawList();
  if (values.empty()) {
    list->AddText(origin, ImGui::GetColorU32(ImGuiCol_TextDisabled), (style.title + ": no data yet").c_str());
    return drawn;
  }
  const std::vector<float> average =
      style.moving_average > 1 ? moving_average(values, style.moving_average) : std::vector<float>{};

  const std::array<double, 2> y_range = plot_y_range(values, style.y_from_zero, style.y_unit_interval);
  const double lo = y_range[0], hi = y_range[1];
  // As many ticks as fit, and at least two (a 1-2-5 step rounded up over a low plot could
  // leave only the "0" tick).
  std::vector<double> y_ticks;
  for (int m = std::max(2, static_cast<int>(style.height_px / (font * 1.4f))); m < 12 && y_ticks.size() < 2; ++m)
    y_ticks = style.y_unit_interval ? nice_ticks(0.0, 1.0, m) : nice_ticks(lo, hi, m);
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : nice_step(lo, hi, 4);
  float label_w = 0.0f;
  for (double t : y_ticks) {
    drawn.y_labels.push_back(tick_label(t, y_step));
    label_w = std::max(label_w, ImGui::CalcTextSize(drawn.y_labels.back().c_str()).x);
  }
  const ImVec2 p0(origin.x + label_w + 6.0f, origin.y + title_h);
  const ImVec2 p1(origin.x + width - 4.0f, origin.y + title_h + style.height_px);
  drawn.y_range = {lo, hi};
  drawn.area_px = {p0.x, p0.y, p1.x, p1.y};
  const std::size_t n = values.size();
  const double x_last = style.x_first + style.x_step * static_cast<double>(n - 1);
  auto sx = [&](double i) {
    return n > 1 ? p0.x + (p1.x - p0.x) * static_cast<float>(i / static_cast<double>(n - 1)) : 0.5f * (p0.x + p1.x);
  };
  auto sy = [&](double v) { return p1.y - (p1.y - p0.y) * static_cast<float>((v - lo) / (hi - lo)); };

  list->AddRectFilled(p0, p1, IM_COL32(20, 22, 26, 255));
  const ImU32 grid = IM_COL32(255, 255, 255, 28), text = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  for (std::size_t k = 0; k < y_ticks.size(); ++k) {
    const float y = sy(y_ticks[k]);
    list->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), grid);
    const ImVec2 size = ImGui::CalcTextSize(drawn.y_labels[k].c_str());
    list->AddText(ImVec2(p0.x - size.x - 4.0f, y - size.y * 0.5f), text, drawn.y_labels[k].c_str());
  }
  // X ticks in the caller's units.
  // X ticks in the caller's units; a few points get one each.
  const int x_room = std::max(2, static_cast<int>((p1.x - p0.x) / (font * 4.5f)));
  std::vector<double> x_ticks;
  if (n <= static_cast<std::size_t>(x_room))
    for (std::size_t i = 0; i < n; ++i) x_ticks.push_back(style.x_first + style.x_step * static_cast<double>(i));
  else
    x_ticks = nice_ticks(style.x_first, x_last, x_room);
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  for (double t : x_ticks) {
    const float x = sx((t - style.x_first) / style.x_step);
    list->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), grid);
    drawn.x_labels.push_back(tick_label(t, std::max(x_step, style.x_step)));
    const ImVec2 size = ImGui::CalcTextSize(drawn.x_labels.back().c_str());
    list->AddText(ImVec2(std::clamp(x - size.x * 0.5f, p0.x, p1.x - size.x), p1.y + 1.0f), text,
                  drawn.x_labels.back().c_str());
  }
  list->AddRect(p0, p1, IM_COL32(255, 255, 255, 60));

  // The series, at most a couple of vertices per pixel column.
  list->PushClipRect(p0, p1, true);
  const std::size_t stride = std::max<std::size_t>(1, n / static_cast<std::size_t>(std::max(p1.x - p0.x, 1.0f) * 2.0f));
  auto polyline = [&](const std::vector<float>& v, ImU32 c, float thickness) {
    std::vector<ImVec2> points;
    for (std::size_t i = 0; i < n; i += stride) points.emplace_back(sx(static_cast<double>(i)), sy(v[i]));
    if ((n - 1) % stride != 0) points.emplace_back(sx(static_cast<double>(n - 1)), sy(v[n - 1]));
    if (points.size() == 1) list->AddCircleFilled(points[0], 2.0f, c);
    list->AddPolyline(points.data(), static_cast<int>(points.size()), c, 0, thickness);
    return points.size();
  };
  drawn.points = polyline(values, colour_of(style.colour, average.empty() ? 1.0f : 0.45f), 1.0f);
  if (!average.empty()) polyline(average, IM_COL32(255, 255, 255, 230), 2.0f);
  if (style.marker >= 0 && static_cast<std::size_t>(style.marker) < n) {
    const float x = sx(static_cast<double>(style.marker));
    list->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(255, 255, 255, 200), 1.5f);
  }
  list->PopClipRect();

  drawn.title_px = draw_title(list, values, average, style, ImVec2(p0.x, origin.y));
  if (hovered) draw_hover_tip(list, values, average, style, p0, p1);
  return drawn;
}

}  // namespace sfgm::studio
