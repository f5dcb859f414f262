// The force panel: every term's magnitude over the shown episode (eq. 1-15), one plot per
// term with its range on the axis, the frame shown marked by a vertical line.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "app/studio/panels.hpp"

namespace sfgm::studio {

int draw_force_panel(const Trajectory* trajectory, std::size_t end, std::size_t cursor, const ScenePalette& palette,
                     PlotsDrawn& drawn) {
  if (trajectory == nullptr || trajectory->frames.empty()) {
    ImGui::TextDisabled("no recorded frames (the training's live view has none)");
    return 0;
  }
  const std::size_t n = std::min(end, trajectory->frames.size());
  if (n < 2) {
    ImGui::TextDisabled("step once to plot the forces over the episode");
    return static_cast<int>(n);
  }
  ImGui::TextDisabled("|F| in newtons per frame; the white line marks frame %zu", std::min(cursor, n - 1));
  std::vector<float> values(n);
  for (std::size_t t = 0; t < kForceTermCount; ++t) {
    for (std::size_t i = 0; i < n; ++i)
      values[i] = static_cast<float>(force_term_vector(trajectory->frames[i].forces, force_term_at(t)).norm());
    PlotStyle style;
    style.title = std::string(force_term_name(force_term_at(t))) + " (N)";
    style.x_unit = "frame";
    style.value_format = "%.1f";
    style.height_px = 58.0f * ImGui::GetFontSize() / 14.0f;
    style.x_first = 0.0;
    style.y_from_zero = true;
    style.marker = static_cast<long>(std::min(cursor, n - 1));
    style.colour = palette.forces[t];
    ImGui::PushID(static_cast<int>(t));
    drawn[force_term_name(force_term_at(t))] = draw_plot("##f", values, style);
    ImGui::PopID();
  }
  return static_cast<int>(n);
}

}  // namespace sfgm::studio
