#include "app/studio/core/key_codes.hpp"

#include <map>

namespace sfgm::studio::key {

std::optional<int> code_of(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return a + (name[0] - 'A');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return digit0 + (name[0] - '0');
  static const std::map<std::string, int> kNames = {{"ENTER", enter},
                                                    {"ESCAPE", escape},
                                                    {"DELETE", del},
                                                    {"BACKSPACE", backspace},
                                                    {"TAB", tab},
                                                    {"SPACE", space},
                                                    {"LEFT", left},
                                                    {"RIGHT", right},
                                                    {"UP", up},
                                                    {"DOWN", down},
                                                    {"HOME", home},
                                                    {"END", end},
                                                    {"F1", f1},
                                                    {"F12", f12},
                                                    {"EQUAL", equal},
                                                    {"MINUS", minus},
                                                    {"LEFT_BRACKET", left_bracket},
                                                    {"RIGHT_BRACKET", right_bracket}};
  const auto it = kNames.find(name);
  if (it == kNames.end()) return std::nullopt;
  return it->second;
}

}  // namespace sfgm::studio::key
