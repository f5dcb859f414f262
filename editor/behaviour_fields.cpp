#include "editor/behaviour_fields.hpp"

namespace sfgm::editor {

int tier_choice(const Scenario& scenario) {
  for (std::size_t i = 1; i < kTierChoices.size(); ++i)
    if (scenario.tier == kTierChoices[i]) return static_cast<int>(i);
  return 0;
}

void set_tier_choice(Scenario& scenario, int choice) {
  scenario.tier = choice > 0 && choice < static_cast<int>(kTierChoices.size())
                      ? kTierChoices[static_cast<std::size_t>(choice)]
                      : "";
}

}  // namespace sfgm::editor
