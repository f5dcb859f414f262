#include "app/studio/input_script.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sfgm::studio {
namespace {

int key_code(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  static const std::map<std::string, int> kNames = {{"ENTER", GLFW_KEY_ENTER},
                                                    {"ESCAPE", GLFW_KEY_ESCAPE},
                                                    {"DELETE", GLFW_KEY_DELETE},
                                                    {"BACKSPACE", GLFW_KEY_BACKSPACE},
                                                    {"TAB", GLFW_KEY_TAB},
                                                    {"SPACE", GLFW_KEY_SPACE},
                                                    {"LEFT", GLFW_KEY_LEFT},
                                                    {"RIGHT", GLFW_KEY_RIGHT},
                                                    {"UP", GLFW_KEY_UP},
                                                    {"DOWN", GLFW_KEY_DOWN},
                                                    {"HOME", GLFW_KEY_HOME},
                                                    {"END", GLFW_KEY_END},
                                                    {"LEFT_BRACKET", GLFW_KEY_LEFT_BRACKET},
                                                    {"RIGHT_BRACKET", GLFW_KEY_RIGHT_BRACKET},
                                                    {"F1", GLFW_KEY_F1},
                                                    {"F12", GLFW_KEY_F12},
                                                    {"EQUAL", GLFW_KEY_EQUAL},
                                                    {"MINUS", GLFW_KEY_MINUS}};
  const auto it = kNames.find(name);
  if (it == kNames.end()) throw std::runtime_error("unknown key " + name);
  return it->second;
}

void key_event(GLFWwindow* window, int key, int action, int mods) {
  // The installed callback (imgui_impl_glfw's, chaining to any user callback).
  GLFWkeyfun callback = glfwSetKeyCallback(window, nullptr);
  glfwSetKeyCallback(window, callback);
  if (callback != nullptr) callback(window, key, 0, action, mods);
}

void char_event(GLFWwindow* window, unsigned codepoint) {
  GLFWcharfun callback = glfwSetCharCallback(window, nullptr);
  glfwSetCharCallback(window, callback);
  if (callback != nullptr) callback(window, codepoint);
}

}  // namespace

InputScript InputScript::load(const std::filesystem::path& file, double wait_limit_s) {
  using T = Step::Type;
  const auto step_of = [](T type) {
    Step s;
    s.type = type;
    return s;
  };
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the input script " + file.string());
  InputScript script;
  script.file_ = file.string();
  script.wait_limit_s_ = wait_limit_s;
  std::string line;
  int number = 0;
  auto add = [&script, &number](Step s) {
    s.line = number;
    script.steps_.push_back(std::move(s));
  };
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string op;
    if (!(words >> op) || op[0] == '#') continue;
    auto fail = [&]() {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": cannot read '" + line + "'");
    };
    auto wait_step = [&](T type) {  // keeps its name for the wait limit's message
      Step s = step_of(type);
      s.text = op;
      return s;
    };
    auto point = [&](T type) {
      Step s = step_of(type);
      if (!(words >> s.x >> s.y)) fail();
      return s;
    };
    if (op == "move")
      add(point(T::move_world));
    else if (op == "move_px")
      add(point(T::move_px));
    else if (op == "down")
      add(step_of(T::down));
    else if (op == "up")
      add(step_of(T::up));
    else if (op == "click") {
      add(point(T::move_world));
      add(step_of(T::down));
      add(step_of(T::up));
    } else if (op == "dblclick") {
      add(point(T::move_world));
      for (int i = 0; i < 2; ++i) {
        add(step_of(T::down));
        add(step_of(T::up));
      }
    } else if (op == "drag") {
      Step a = point(T::move_world), b = point(T::move_world);
      Step mid = step_of(T::move_world);
      mid.x = 0.5 * (a.x + b.x);
      mid.y = 0.5 * (a.y + b.y);
      add(a);
      add(step_of(T::down));
      add(mid);
      add(b);
      add(b);
      add(step_of(T::up));
    } else if (op == "key") {
      std::string name, mod;
      if (!(words >> name)) fail();
      Step down = step_of(T::key_down);
      down.key = key_code(name);
      while (words >> mod) {
        if (mod == "ctrl")
          down.ctrl = true;
        else if (mod == "shift")
          down.shift = true;
        else
          fail();
      }
      Step up = down;
      up.type = T::key_up;
      add(down);
      add(up);
    } else if (op == "tap") {
      std::string name;
      if (!(words >> name)) fail();
      Step s = step_of(T::key_tap);
      s.key = key_code(name);
      s.frames = 1;
      words >> s.frames;
      add(s);
    } else if (op == "text") {
      Step s = step_of(T::text);
      std::getline(words >> std::ws, s.text);
      add(s);
    } else if (op == "wait") {
      Step s = step_of(T::wait);
      if (!(words >> s.frames)) fail();
      add(s);
    } else if (op == "sleep") {
      Step s = step_of(T::sleep);
      if (!(words >> s.x)) fail();
      add(s);
    } else if (op == "export") {
      Step s = step_of(T::export_replay);
      if (!(words >> s.text)) fail();
      add(s);
    } else if (op == "wait_export") {
      add(wait_step(T::wait_export));
    } else if (op == "wait_training_frame") {
      add(wait_step(T::wait_training_frame));
    } else if (op == "wait_training_playing") {
      add(wait_step(T::wait_training_playing));
    } else if (op == "wait_training_end") {
      add(wait_step(T::wait_training_end));
    } else if (op == "menu") {
      Step s = step_of(T::menu_item);
      std::string menu;
      if (!(words >> menu)) fail();
      std::getline(words >> std::ws, s.text);
      if (s.text.empty()) fail();
      s.text = menu + "/" + s.text;
      add(s);
    } else if (op == "info") {
      Step s = step_of(T::info);
      if (!(words >> s.text)) fail();
      add(s);
    } else if (op == "screenshot") {
      Step s = step_of(T::screenshot);
      if (!(words >> s.text)) fail();
      add(s);
    } else if (op == "click_px") {
      add(point(T::move_px));
      add(step_of(T::down));
      add(step_of(T::up));
    } else if (op == "dblclick_px") {
      add(point(T::move_px));
      for (int i = 0; i < 2; ++i) {
        add(step_of(T::down));
        add(step_of(T::up));
      }
    } else if (op == "close")
      add(step_of(T::close));
    else if (op == "quit")
      add(step_of(T::quit));
    else if (op == "crash")
      add(step_of(T::crash));
    else
      fail();
  }
  return script;
}

bool InputScript::holds(const ScriptConditions& now) const {
  if (next_ >= steps_.size()) return false;
  switch (steps_[next_].type) {
    case Step::Type::wait_export:
      return now.exporting;
    case Step::Type::wait_training_frame:
      return !now.training_frame_shown;
    case Step::Type::wait_training_playing:
      return !now.training_playing;
    case Step::Type::wait_training_end:
      return !now.training_ended;
    default:
      return false;
  }
}

void InputScript::check_wait_limit() {
  const auto now = std::chrono::steady_clock::now();
  if (!waiting_since_) waiting_since_ = now;
  const double waited_s = std::chrono::duration<double>(now - *waiting_since_).count();
  if (waited_s <= wait_limit_s_) return;
  const Step& s = steps_[next_];
  std::ostringstream message;
  message << file_ << ":" << s.line << ": " << s.text << " still waiting after " << wait_limit_s_
          << " s of wall time (--script-wait-limit): what it waits for has not come";
  throw std::runtime_error(message.str());
}

void InputScript::apply(GLFWwindow* window, const render::Camera& camera, Actions& actions,
                        const ScriptConditions& now) {
  ImGuiIO& io = ImGui::GetIO();
  const double now_s = now.clock_s;
  if (waiting_ > 0) {
    --waiting_;
  } else if (now_s < sleep_until_s_) {
    // sleeping: frames go on, the script waits
  } else if (holds(now)) {
    // what the step waits for has not happened yet; frames go on
    check_wait_limit();
  } else if (next_ < steps_.size()) {
    waiting_since_.reset();
    const Step& s = steps_[next_++];
    using T = Step::Type;
    switch (s.type) {
      case T::move_world: {
        const Vec2 px = camera.world_to_screen({s.x, s.y});
        mouse_x_ = static_cast<float>(px.x());
        mouse_y_ = static_cast<float>(px.y());
        mouse_scripted_ = true;
        break;
      }
      case T::move_px:
        mouse_x_ = static_cast<float>(s.x);
        mouse_y_ = static_cast<float>(s.y);
        mouse_scripted_ = true;
        break;
      case T::down:
        button_down_ = mouse_scripted_ = true;
        break;
      case T::up:
        button_down_ = false;
        break;
      case T::key_down:
      case T::key_up: {
        const int action = s.type == T::key_down ? GLFW_PRESS : GLFW_RELEASE;
        const int mods = (s.ctrl ? GLFW_MOD_CONTROL : 0) | (s.shift ? GLFW_MOD_SHIFT : 0);
        if (s.type == T::key_down && s.ctrl) key_event(window, GLFW_KEY_LEFT_CONTROL, action, mods);
        if (s.type == T::key_down && s.shift) key_event(window, GLFW_KEY_LEFT_SHIFT, action, mods);
        key_event(window, s.key, action, mods);
        if (s.type == T::key_up && s.shift) key_event(window, GLFW_KEY_LEFT_SHIFT, action, 0);
        if (s.type == T::key_up && s.ctrl) key_event(window, GLFW_KEY_LEFT_CONTROL, action, 0);
        break;
      }
      case T::key_tap:
        for (int i = 0; i < s.frames; ++i) {
          key_event(window, s.key, GLFW_PRESS, 0);
          key_event(window, s.key, GLFW_RELEASE, 0);
        }
        break;
      case T::text:
        for (unsigned char c : s.text) char_event(window, c);
        break;
      case T::wait:
        waiting_ = s.frames;
        break;
      case T::sleep:
        sleep_until_s_ = now_s + s.x;
        break;
      case T::export_replay:
        actions.export_gif = s.text;
        break;
      case T::wait_export:
      case T::wait_training_frame:
      case T::wait_training_playing:
      case T::wait_training_end:
        break;
      case T::menu_item:
        actions.menu_item = s.text;
        break;
      case T::info:
        actions.write_info = s.text;
        break;
      case T::screenshot:
        actions.export_png = s.text;
        break;
      case T::quit:
        actions.quit = true;
        break;
      case T::close:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
      case T::crash:
        std::cerr << "sfgm-studio: input script: crash (exit without cleaning up)\n";
        std::_Exit(70);
    }
  }
  if (mouse_scripted_) {
    io.MousePos = ImVec2(mouse_x_, mouse_y_);
    io.MouseDown[0] = button_down_;
  }
}

}  // namespace sfgm::studio
