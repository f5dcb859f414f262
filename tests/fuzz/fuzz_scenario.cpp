// Any bytes as a scenario file: refused with a FileError or read; never a crash, a hang or
// another exception. A file that reads must also save and read back to the same scenario.
#include <cstdint>
#include <string>

#include "core/io/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<sfgm::ScenarioIssue> geometric;
  try {
    const sfgm::Scenario s = sfgm::parse_scenario_for_editing(text, "fuzz.json", geometric);
    if (geometric.empty()) {
      const sfgm::Scenario back = sfgm::parse_scenario(sfgm::scenario_to_json(s).dump(2), "fuzz-saved.json");
      if (sfgm::scenario_to_json(back) != sfgm::scenario_to_json(s)) __builtin_trap();
    }
  } catch (const sfgm::FileError&) {
  }
  return 0;
}
