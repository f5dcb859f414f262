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

// The plot's frame: the curves' rectangle and the mapping of element i and value v into it.
struct Axes {
  ImVec2 p0, p1;
  std::size_t n = 0;
  double lo = 0.0, hi = 1.0;
  float sx(double i) const {
    return n > 1 ? p0.x + (p1.x - p0.x) * static_cast<float>(i / static_cast<double>(n - 1)) : 0.5f * (p0.x + p1.x);
  }
  float sy(double v) const { return p1.y - (p1.y - p0.y) * static_cast<float>((v - lo) / (hi - lo)); }
};

// The background, y ticks, values and grid, the x ticks in the caller's units and the
// border, for `n` elements whose values (all series') are `range_of`.
Axes draw_axes(ImDrawList* list, const std::vector<float>& range_of, std::size_t n, const PlotStyle& style,
               ImVec2 origin, float width, float title_h, PlotDrawn& drawn) {
  const float font = ImGui::GetFontSize();
  const std::array<double, 2> y_range = plot_y_range(range_of, style.y_from_zero, style.y_unit_interval);
  Axes a;
  a.n = n;
  a.lo = y_range[0];
  a.hi = y_range[1];
  // As many ticks as fit, and at least two (a 1-2-5 step rounded up over a low plot could
  // leave only the "0" tick).
  std::vector<double> y_ticks;
  for (int m = std::max(2, static_cast<int>(style.height_px / (font * 1.4f))); m < 12 && y_ticks.size() < 2; ++m)
    y_ticks = style.y_unit_interval ? nice_ticks(0.0, 1.0, m) : nice_ticks(a.lo, a.hi, m);
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : nice_step(a.lo, a.hi, 4);
  float label_w = 0.0f;
  for (double t : y_ticks) {
    drawn.y_labels.push_back(tick_label(t, y_step));
    label_w = std::max(label_w, ImGui::CalcTextSize(drawn.y_labels.back().c_str()).x);
  }
  a.p0 = ImVec2(origin.x + label_w + 6.0f, origin.y + title_h);
  a.p1 = ImVec2(origin.x + width - 4.0f, origin.y + title_h + style.height_px);
  const ImVec2 p0 = a.p0, p1 = a.p1;
  drawn.y_range = {a.lo, a.hi};
  drawn.area_px = {p0.x, p0.y, p1.x, p1.y};
  const double x_last = style.x_first + style.x_step * static_cast<double>(n - 1);
  list->AddRectFilled(p0, p1, IM_COL32(20, 22, 26, 255));
  const ImU32 grid = IM_COL32(255, 255, 255, 28), text = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  for (std::size_t k = 0; k < y_ticks.size(); ++k) {
    const float y = a.sy(y_ticks[k]);
    list->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), grid);
    const ImVec2 size = ImGui::CalcTextSize(drawn.y_labels[k].c_str());
    list->AddText(ImVec2(p0.x - size.x - 4.0f, y - size.y * 0.5f), text, drawn.y_labels[k].c_str());
  }
  // X ticks in the caller's units; a few points get one each.
  const int x_room = std::max(2, static_cast<int>((p1.x - p0.x) / (font * 4.5f)));
  std::vector<double> x_ticks;
  if (n <= static_cast<std::size_t>(x_room))
    for (std::size_t i = 0; i < n; ++i) x_ticks.push_back(style.x_first + style.x_step * static_cast<double>(i));
  else
    x_ticks = nice_ticks(style.x_first, x_last, x_room);
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  for (double t : x_ticks) {
    const float x = a.sx((t - style.x_first) / style.x_step);
    list->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), grid);
    drawn.x_labels.push_back(tick_label(t, std::max(x_step, style.x_step)));
    const ImVec2 size = ImGui::CalcTextSize(drawn.x_labels.back().c_str());
    list->AddText(ImVec2(std::clamp(x - size.x * 0.5f, p0.x, p1.x - size.x), p1.y + 1.0f), text,
                  drawn.x_labels.back().c_str());
  }
  list->AddRect(p0, p1, IM_COL32(255, 255, 255, 60));
  return a;
}

// A series as a polyline, at most a couple of vertices per pixel column; returns its vertices.
std::size_t polyline(ImDrawList* list, const Axes& a, const std::vector<float>& v, ImU32 c, float thickness) {
  const std::size_t n = std::min(a.n, v.size());
  if (n == 0) return 0;
  const std::size_t stride =
      std::max<std::size_t>(1, n / static_cast<std::size_t>(std::max(a.p1.x - a.p0.x, 1.0f) * 2.0f));
  std::vector<ImVec2> points;
  for (std::size_t i = 0; i < n; i += stride) points.emplace_back(a.sx(static_cast<double>(i)), a.sy(v[i]));
  if ((n - 1) % stride != 0) points.emplace_back(a.sx(static_cast<double>(n - 1)), a.sy(v[n - 1]));
  if (points.size() == 1) list->AddCircleFilled(points[0], 2.0f, c);
  list->AddPolyline(points.data(), static_cast<int>(points.size()), c, 0, thickness);
  return points.size();
}

// The space a plot takes (title line, curves, x labels), reserved as one item.
struct PlotPlace {
  ImVec2 origin;
  float width = 0.0f, title_h = 0.0f;
  bool hovered = false;
};
// `title_lines`: the title's (and legend's) lines above the curves.
PlotPlace place_plot(const char* id, const PlotStyle& style, int title_lines = 1) {
  PlotPlace at;
  const float font = ImGui::GetFontSize();
  at.width = std::max(ImGui::GetContentRegionAvail().x, 8.0f * font);
  at.origin = ImGui::GetCursorScreenPos();
  // The title on a line of its own above the curves, never under them.
  at.title_h = ImGui::GetTextLineHeight() * static_cast<float>(title_lines) + 2.0f;
  ImGui::InvisibleButton(id, ImVec2(at.width, at.title_h + style.height_px + font * 1.2f));
  at.hovered = ImGui::IsItemHovered();
  return at;
}

}  // namespace

PlotDrawn draw_plot(const char* id, const std::vector<float>& values, const PlotStyle& style) {
  PlotDrawn drawn;
  const PlotPlace at = place_plot(id, style);
  ImDrawList* list = ImGui::GetWindowDrawList();
  if (values.empty()) {
    list->AddText(at.origin, ImGui::GetColorU32(ImGuiCol_TextDisabled), (style.title + ": no data yet").c_str());
    return drawn;
  }
  const std::vector<float> average =
      style.moving_average > 1 ? moving_average(values, style.moving_average) : std::vector<float>{};
  const Axes a = draw_axes(list, values, values.size(), style, at.origin, at.width, at.title_h, drawn);
  list->PushClipRect(a.p0, a.p1, true);
  drawn.points = polyline(list, a, values, colour_of(style.colour, average.empty() ? 1.0f : 0.45f), 1.0f);
  if (!average.empty()) polyline(list, a, average, IM_COL32(255, 255, 255, 230), 2.0f);
  if (style.marker >= 0 && static_cast<std::size_t>(style.marker) < values.size()) {
    const float x = a.sx(static_cast<double>(style.marker));
    list->AddLine(ImVec2(x, a.p0.y), ImVec2(x, a.p1.y), IM_COL32(255, 255, 255, 200), 1.5f);
  }
  list->PopClipRect();
  drawn.title_px = draw_title(list, values, average, style, ImVec2(a.p0.x, at.origin.y));
  if (at.hovered) draw_hover_tip(list, values, average, style, a.p0, a.p1);
  return drawn;
}

namespace {

// The legend: the title, then each series' name and last value, left to right, a new line
// when the next one would pass `width`; positions relative to the title's corner.
struct Legend {
  std::vector<std::string> entries;
  std::vector<ImVec2> at;
  int lines = 1;
};
Legend lay_out_legend(const std::vector<PlotSeries>& series, const PlotStyle& style, float width) {
  Legend legend;
  const float gap = ImGui::GetFontSize(), line_h = ImGui::GetTextLineHeight();
  float x = ImGui::CalcTextSize(style.title.c_str()).x + gap;
  for (const PlotSeries& s : series) {
    char entry[96];
    std::snprintf(entry, sizeof entry, ("%s " + style.value_format).c_str(), s.label.c_str(),
                  s.values.empty() ? 0.0 : static_cast<double>(s.values.back()));
    const float w = ImGui::CalcTextSize(entry).x;
    if (x > 0.0f && x + w > width) {
      x = 0.0f;
      ++legend.lines;
    }
    legend.entries.emplace_back(entry);
    legend.at.emplace_back(x, line_h * static_cast<float>(legend.lines - 1));
    x += w + gap;
  }
  return legend;
}

// The title and each legend entry in its series' colour; returns the title's box and notes
// each entry's.
std::array<float, 4> draw_legend_title(ImDrawList* list, const std::vector<PlotSeries>& series, const Legend& legend,
                                       const PlotStyle& style, ImVec2 at, PlotDrawn& drawn) {
  const ImVec2 title_size = ImGui::CalcTextSize(style.title.c_str());
  list->AddText(at, ImGui::GetColorU32(ImGuiCol_Text), style.title.c_str());
  for (std::size_t k = 0; k < series.size(); ++k) {
    const ImVec2 p(at.x + legend.at[k].x, at.y + legend.at[k].y);
    const ImVec2 size = ImGui::CalcTextSize(legend.entries[k].c_str());
    list->AddText(p, colour_of(series[k].colour, 1.0f), legend.entries[k].c_str());
    drawn.series[k].legend_px = {p.x, p.y, p.x + size.x, p.y + size.y};
  }
  return {at.x, at.y, at.x + title_size.x, at.y + title_size.y};
}

// Under the mouse: a line at the nearest element and every series' value there.
void draw_series_tip(ImDrawList* list, const Axes& a, const std::vector<PlotSeries>& series, const PlotStyle& style) {
  const float mx = ImGui::GetIO().MousePos.x;
  const double f = std::clamp(static_cast<double>((mx - a.p0.x) / std::max(a.p1.x - a.p0.x, 1.0f)), 0.0, 1.0);
  const auto i = static_cast<std::size_t>(std::lround(f * static_cast<double>(a.n - 1)));
  list->AddLine(ImVec2(a.sx(static_cast<double>(i)), a.p0.y), ImVec2(a.sx(static_cast<double>(i)), a.p1.y),
                IM_COL32(255, 255, 255, 90));
  std::string tip = style.x_unit + " " + tick_label(style.x_first + style.x_step * static_cast<double>(i), 1.0) + ":";
  for (const PlotSeries& s : series) {
    if (i >= s.values.size()) continue;
    char value[48];
    std::snprintf(value, sizeof value, style.value_format.c_str(), static_cast<double>(s.values[i]));
    tip += "  " + s.label + " " + value;
  }
  ImGui::SetTooltip("%s", tip.c_str());
}

}  // namespace

PlotDrawn draw_plot(const char* id, const std::vector<PlotSeries>& series, const PlotStyle& style) {
  PlotDrawn drawn;
  // The legend starts where the curves do: a y label's width in (two digits and a point).
  const float inset = ImGui::CalcTextSize("0.0").x + 6.0f;
  const Legend legend =
      lay_out_legend(series, style, std::max(ImGui::GetContentRegionAvail().x, 8.0f * ImGui::GetFontSize()) - inset);
  const PlotPlace at = place_plot(id, style, legend.lines);
  ImDrawList* list = ImGui::GetWindowDrawList();
  std::vector<float> all;
  std::size_t n = 0;
  for (const PlotSeries& s : series) {
    all.insert(all.end(), s.values.begin(), s.values.end());
    n = std::max(n, s.values.size());
  }
  if (all.empty()) {
    list->AddText(at.origin, ImGui::GetColorU32(ImGuiCol_TextDisabled), (style.title + ": no data yet").c_str());
    return drawn;
  }
  const Axes a = draw_axes(list, all, n, style, at.origin, at.width, at.title_h, drawn);
  // The first drawn thickest, so that curves on the same values (all at 1.0, say) show as
  // nested stripes, none hidden under another; a stripe at 0 or 1 may pass the border.
  const float widest = 1.5f + 1.5f * static_cast<float>(series.size() - 1);
  list->PushClipRect(ImVec2(a.p0.x, a.p0.y - widest), ImVec2(a.p1.x, a.p1.y + widest), true);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    PlotDrawn::Series d;
    d.label = s.label;
    d.points =
        polyline(list, a, s.values, colour_of(s.colour, 1.0f), 1.5f + 1.5f * static_cast<float>(series.size() - 1 - k));
    d.last = s.values.empty() ? 0.0 : static_cast<double>(s.values.back());
    d.colour = {s.colour.r, s.colour.g, s.colour.b};
    drawn.points = std::max(drawn.points, d.points);
    drawn.series.push_back(std::move(d));
  }
  list->PopClipRect();
  drawn.title_px = draw_legend_title(list, series, legend, style, ImVec2(a.p0.x, at.origin.y), drawn);
  if (at.hovered) draw_series_tip(list, a, series, style);
  return drawn;
}

}  // namespace sfgm::studio
