// Any bytes as a recording (JSON Lines): refused with a FileError or read; a recording that
// reads writes back to the same text.
#include <cstdint>
#include <string>

#include "core/io/trajectory_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const sfgm::RecordedEpisode e =
        sfgm::parse_trajectory(std::string(reinterpret_cast<const char*>(data), size), "fuzz.jsonl");
    const std::string text = sfgm::trajectory_to_jsonl(e.trajectory, e.scenario);
    const sfgm::RecordedEpisode back = sfgm::parse_trajectory(text, "fuzz-saved.jsonl");
    if (sfgm::trajectory_to_jsonl(back.trajectory, back.scenario) != text) __builtin_trap();
  } catch (const sfgm::FileError&) {
  }
  return 0;
}
