#include "core/gen/curriculum.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/learn/trainer.hpp"

namespace sfgm {

std::vector<ScenarioFamily> parse_families(const std::string& list) {
  std::vector<ScenarioFamily> out;
  auto add = [&](ScenarioFamily f) {
    if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
  };
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    if (name == "paper") {
      for (ScenarioFamily f : {ScenarioFamily::indoor, ScenarioFamily::outdoor, ScenarioFamily::narrow}) add(f);
    } else if (name == "all") {
      for (ScenarioFamily f : kAllFamilies) add(f);
    } else if (const auto f = family_from_name(name)) {
      add(*f);
    } else {
      throw std::invalid_argument("unknown scenario family '" + name + "'");
    }
  }
  if (out.empty()) throw std::invalid_argument("no scenario family in '" + list + "'");
  return out;
}

std::uint64_t curriculum_seed(std::uint64_t training_seed) { return mix_seed(training_seed, 0x6375727269ULL); }

std::vector<Scenario> curriculum_scenarios(const CurriculumSpec& spec) {
  std::vector<Scenario> out;
  for (ScenarioFamily f : spec.families) {
    std::vector<Scenario> some = generate_family(f, spec.per_family, spec.seed);
    out.insert(out.end(), std::make_move_iterator(some.begin()), std::make_move_iterator(some.end()));
  }
  return out;
}

}  // namespace sfgm
