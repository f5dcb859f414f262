// Any bytes as a scenario file; every one that validates builds its World and Episode and
// runs 50 decisions (with Box2D's assertions on): never an abort, a hang or a state that is
// not finite. docs/SCENARIO.md, "Limits": a file `sfgm validate` accepts never stops a run.
#include <cmath>
#include <cstdint>
#include <string>

#include "core/io/scenario_io.hpp"
#include "core/model/decision.hpp"
#include "core/sim/episode.hpp"

namespace {

bool finite(const sfgm::Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sfgm::Scenario scenario;
  try {
    scenario = sfgm::parse_scenario(text, "fuzz.json");
  } catch (const sfgm::FileError&) {
    return 0;
  }
  sfgm::Episode episode(scenario, scenario.seed);
  const sfgm::Decision mid = sfgm::Decision::of_levels(sfgm::mid_levels());
  for (int k = 0; k < 50 && !episode.done(); ++k) {
    const sfgm::Frame& frame = episode.step(mid);
    if (!finite(frame.robot.position) || !std::isfinite(frame.robot.heading_rad) || !finite(frame.partner.position))
      __builtin_trap();
    for (const auto& person : frame.people)
      if (!finite(person.position)) __builtin_trap();
  }
  return 0;
}
