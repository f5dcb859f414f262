#pragma once
// Starting points for File > New: each one is a valid scenario (check_scenario finds
// nothing and the goal is reachable), so a new user starts from something that runs.
#include <optional>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm::editor {

enum class Template { blank, empty_room, corridor, plaza };

const std::vector<Template>& all_templates();
const char* template_name(Template t);         // "blank", "empty room", "corridor", "plaza"
const char* template_description(Template t);  // for the New dialog (not copied into the scenario)
// `sized_as`: the bounds the blank template takes (the scenario open last, so a new drawing
// starts at the size the user works at); the robot a quarter in, the goal 15 % from the far
// side, both at mid height. Without it (and for the other templates) the template's own size.
Scenario make_template(Template t, const std::optional<Bounds>& sized_as = std::nullopt);

}  // namespace sfgm::editor
