#pragma once
// Jump to a typed frame or time (Ctrl+J, the timeline's field): "123" is frame 123 (the
// timeline's frame number), "12.5s" or "12.5 s" the first frame at or after 12.5 s of the
// episode's time. Anything else, or a frame or time outside the episode, is refused with a
// message that says what was typed, what is accepted and the episode's range. No GL here.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sfgm::studio {

struct JumpResult {
  std::optional<std::size_t> frame;  // the frame to show; none: refused
  std::string message;               // what was done, or why not
};

// `frame_times`: each frame's time (s), in order; frame i is index i.
JumpResult resolve_jump(const std::string& typed, const std::vector<double>& frame_times);

// The field's state: what is typed, whether Ctrl+J asked for the keyboard, the last answer.
struct FrameJumpField {
  std::array<char, 32> typed{};
  bool focus = false;
  std::string error;  // the last refusal, shown beside the field until the next jump
};

}  // namespace sfgm::studio
