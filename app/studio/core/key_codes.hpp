#pragma once
// The key codes the studio's input scripts name, with GLFW's values (key_queue_glfw.cpp checks
// them against GLFW's header at compile time), so the studio core knows keys without GLFW.
#include <optional>
#include <string>

namespace sfgm::studio::key {

constexpr int space = 32, minus = 45, digit0 = 48, equal = 61, a = 65, left_bracket = 91, right_bracket = 93;
constexpr int escape = 256, enter = 257, tab = 258, backspace = 259, del = 261, right = 262, left = 263, down = 264,
              up = 265, home = 268, end = 269, f1 = 290, f12 = 301, left_shift = 340, left_control = 341;

// The code of a script's key name: A..Z, 0..9, ENTER, ESCAPE, DELETE, BACKSPACE, TAB, SPACE,
// LEFT, RIGHT, UP, DOWN, HOME, END, LEFT_BRACKET, RIGHT_BRACKET, F1, F12, EQUAL, MINUS.
std::optional<int> code_of(const std::string& name);

}  // namespace sfgm::studio::key
