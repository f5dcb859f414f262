// The Inspector's pinned agent (a click on it in the viewport, core/agent_pin.hpp): its values
// at the frame shown, so they follow it while playing, stepping or replaying.
#include <imgui.h>

#include <cmath>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {

bool Studio::draw_pinned_section(const ShownEpisode& s) {
  const PinnedValues v = pinned_values(*s.frame, *s.scenario, *tools_.pin);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.92f, 0.35f, 1.0f));
  ImGui::Text("Pinned: %s", v.name.c_str());
  ImGui::PopStyleColor();
  ImGui::SameLine();
  if (ImGui::SmallButton("Unpin")) {
    tools_.pin.reset();
    return false;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("or Esc, or a click on empty floor");
  if (!v.present) {
    ImGui::TextDisabled("not in this frame");
    ImGui::Separator();
    return true;
  }
  const AgentState& a = v.state;
  if (ImGui::BeginTable("pinned", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    auto line = [](const char* name, const char* format, auto... values) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      ImGui::TableNextColumn();
      ImGui::Text(format, values...);
    };
    line("position (m)", "%.2f, %.2f", a.position.x(), a.position.y());
    line("velocity (m/s)", "%.2f, %.2f  (%.2f m/s)", a.velocity.x(), a.velocity.y(), a.velocity.norm());
    line("heading (deg)", "%.1f", a.heading_rad * 180.0 / kPi);
    if (v.track_id) line("track id", "%lld (replayed)", static_cast<long long>(*v.track_id));
    for (const PinnedForce& f : v.forces) {
      const double deg = std::round(std::atan2(f.value.y(), f.value.x()) * 180.0 / kPi);
      line(f.name.c_str(), "%7.2f %s  at %4.0f deg", f.value.norm(), f.unit.c_str(), deg == 0.0 ? 0.0 : deg);
    }
    ImGui::EndTable();
  }
  if (!v.forces_note.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", v.forces_note.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::Separator();
  return true;
}

}  // namespace sfgm::studio
