#pragma once
// The studio's look: ImGui's colours and spacing, the UI font at the display scale, and the
// font atlas's texture filtering. Needs a current ImGui context (and, for the filtering, the
// OpenGL context after the backend built the atlas).

namespace sfgm::studio {

void apply_style(float scale);
void load_font(float scale);
void use_nearest_font_filtering();

}  // namespace sfgm::studio
