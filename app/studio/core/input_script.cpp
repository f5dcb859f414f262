#include "app/studio/core/input_script.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/studio/core/key_codes.hpp"

namespace sfgm::studio {
namespace {

using T = ScriptStep::Type;

ScriptStep step_of(T type) {
  ScriptStep s;
  s.type = type;
  return s;
}

// The ops of one step and no operands.
const std::map<std::string, T>& bare_ops() {
  static const std::map<std::string, T> kOps = {{"down", T::down},
                                                {"up", T::up},
                                                {"close", T::close},
                                                {"quit", T::quit},
                                                {"crash", T::crash},
                                                {"wait_export", T::wait_export},
                                                {"wait_training_frame", T::wait_training_frame},
                                                {"wait_training_playing", T::wait_training_playing},
                                                {"wait_training_end", T::wait_training_end}};
  return kOps;
}

// The ops of one step and a path: `export PATH`, `info PATH`, `screenshot PATH`.
const std::map<std::string, T>& path_ops() {
  static const std::map<std::string, T> kOps = {
      {"export", T::export_replay}, {"info", T::info}, {"screenshot", T::screenshot}};
  return kOps;
}

// One line's words and where the steps it gives go; fail() throws naming the line.
struct LineReader {
  std::istringstream words;
  const std::string& file;
  const std::string& line;
  int number;
  std::vector<ScriptStep>& steps;

  [[noreturn]] void fail() const {
    throw std::runtime_error(file + ":" + std::to_string(number) + ": cannot read '" + line + "'");
  }
  void add(ScriptStep s) {
    s.line = number;
    steps.push_back(std::move(s));
  }
  ScriptStep point(T type) {
    ScriptStep s = step_of(type);
    if (!(words >> s.x >> s.y)) fail();
    return s;
  }
  int key() {
    std::string name;
    if (!(words >> name)) fail();
    const std::optional<int> code = key::code_of(name);
    if (!code) throw std::runtime_error(file + ":" + std::to_string(number) + ": unknown key " + name);
    return *code;
  }
  // A move to a point, then `clicks` presses and releases.
  void clicks(T move, int count) {
    add(point(move));
    for (int i = 0; i < count; ++i) {
      add(step_of(T::down));
      add(step_of(T::up));
    }
  }
  void drag() {
    ScriptStep a = point(T::move_world), b = point(T::move_world);
    ScriptStep mid = step_of(T::move_world);
    mid.x = 0.5 * (a.x + b.x);
    mid.y = 0.5 * (a.y + b.y);
    add(a);
    add(step_of(T::down));
    add(mid);
    add(b);
    add(b);
    add(step_of(T::up));
  }
  void key_press() {
    ScriptStep down = step_of(T::key_down);
    down.key = key();
    std::string mod;
    while (words >> mod) {
      if (mod == "ctrl")
        down.ctrl = true;
      else if (mod == "shift")
        down.shift = true;
      else
        fail();
    }
    ScriptStep up = down;
    up.type = T::key_up;
    add(down);
    add(up);
  }
  void tap() {
    ScriptStep s = step_of(T::key_tap);
    s.key = key();
    s.frames = 1;
    words >> s.frames;
    add(s);
  }
  void menu() {
    ScriptStep s = step_of(T::menu_item);
    std::string name;
    if (!(words >> name)) fail();
    std::getline(words >> std::ws, s.text);
    if (s.text.empty()) fail();
    s.text = name + "/" + s.text;
    add(s);
  }
};

}  // namespace

InputScript InputScript::load(const std::filesystem::path& file, double wait_limit_s) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the input script " + file.string());
  InputScript script;
  script.file_ = file.string();
  script.wait_limit_s_ = wait_limit_s;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) script.parse_line(line, ++number);
  return script;
}

void InputScript::parse_line(const std::string& line, int number) {
  LineReader r{std::istringstream(line), file_, line, number, steps_};
  std::string op;
  if (!(r.words >> op) || op[0] == '#') return;
  if (const auto bare = bare_ops().find(op); bare != bare_ops().end()) {
    ScriptStep s = step_of(bare->second);
    if (op.rfind("wait_", 0) == 0) s.text = op;  // keeps its name for the wait limit's message
    r.add(s);
  } else if (const auto path = path_ops().find(op); path != path_ops().end()) {
    ScriptStep s = step_of(path->second);
    if (!(r.words >> s.text)) r.fail();
    r.add(s);
  } else if (op == "move" || op == "move_px") {
    r.add(r.point(op == "move" ? T::move_world : T::move_px));
  } else if (op == "click" || op == "dblclick") {
    r.clicks(T::move_world, op == "click" ? 1 : 2);
  } else if (op == "click_px" || op == "dblclick_px") {
    r.clicks(T::move_px, op == "click_px" ? 1 : 2);
  } else if (op == "drag") {
    r.drag();
  } else if (op == "key") {
    r.key_press();
  } else if (op == "tap") {
    r.tap();
  } else if (op == "text") {
    ScriptStep s = step_of(T::text);
    std::getline(r.words >> std::ws, s.text);
    r.add(s);
  } else if (op == "wait" || op == "sleep") {
    ScriptStep s = step_of(op == "wait" ? T::wait : T::sleep);
    if (!(op == "wait" ? static_cast<bool>(r.words >> s.frames) : static_cast<bool>(r.words >> s.x))) r.fail();
    r.add(s);
  } else if (op == "menu") {
    r.menu();
  } else {
    r.fail();
  }
}

bool InputScript::holds(const ScriptConditions& now) const {
  if (next_ >= steps_.size()) return false;
  switch (steps_[next_].type) {
    case T::wait_export:
      return now.exporting;
    case T::wait_training_frame:
      return !now.training_frame_shown;
    case T::wait_training_playing:
      return !now.training_playing;
    case T::wait_training_end:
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
  const ScriptStep& s = steps_[next_];
  std::ostringstream message;
  message << file_ << ":" << s.line << ": " << s.text << " still waiting after " << wait_limit_s_
          << " s of wall time (--script-wait-limit): what it waits for has not come";
  throw std::runtime_error(message.str());
}

const ScriptStep* InputScript::advance(const ScriptConditions& now, Actions& actions) {
  if (waiting_ > 0) {
    --waiting_;
    return nullptr;
  }
  if (now.clock_s < sleep_until_s_) return nullptr;  // sleeping: frames go on, the script waits
  if (holds(now)) {
    // what the step waits for has not happened yet; frames go on
    check_wait_limit();
    return nullptr;
  }
  if (next_ >= steps_.size()) return nullptr;
  waiting_since_.reset();
  const ScriptStep& s = steps_[next_++];
  take(s, now.clock_s, actions);
  return &s;
}

void InputScript::take(const ScriptStep& s, double now_s, Actions& actions) {
  switch (s.type) {
    case T::move_px:
      mouse_.x = static_cast<float>(s.x);
      mouse_.y = static_cast<float>(s.y);
      mouse_.scripted = true;
      break;
    case T::down:
      mouse_.down = mouse_.scripted = true;
      break;
    case T::up:
      mouse_.down = false;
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
    default:
      break;  // the caller's (input_script_glfw.cpp)
  }
}

}  // namespace sfgm::studio
