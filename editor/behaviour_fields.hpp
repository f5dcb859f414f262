#pragma once
// The scenario format 3 keys as the property panels list them (docs/SCENARIO.md, "Version 3
// additions"): each person's reactions, the partner's behaviour and the scenario's tier. One
// table, so the studio's panels and the editor's tests edit the same fields.
#include <array>
#include <string>

#include "core/base/scenario.hpp"

namespace sfgm::editor {

struct PersonFlag {
  const char* label;
  bool PersonSpec::*member;
};
inline constexpr std::array<PersonFlag, 2> kPersonFlags{{
    {"reacts to robot", &PersonSpec::reacts_to_robot},  // false: impassive
    {"gives way", &PersonSpec::gives_way},              // false: no give-way or back-off
}};

struct BehaviourNumber {
  const char* label;
  double PartnerBehaviourSpec::*member;
};
inline constexpr std::array<BehaviourNumber, 5> kPartnerNumbers{{
    {"min speed m/s", &PartnerBehaviourSpec::min_speed_mps},
    {"pause every min s", &PartnerBehaviourSpec::pause_every_min_s},
    {"pause every max s", &PartnerBehaviourSpec::pause_every_max_s},
    {"pause min s", &PartnerBehaviourSpec::pause_duration_min_s},
    {"pause max s", &PartnerBehaviourSpec::pause_duration_max_s},
}};

// The tier as a combo: index 0 is none (older files), then easy, medium, hard, stress.
inline constexpr std::array<const char*, 5> kTierChoices{{"(none)", "easy", "medium", "hard", "stress"}};
int tier_choice(const Scenario& scenario);  // 0 when none or unknown
void set_tier_choice(Scenario& scenario, int choice);

}  // namespace sfgm::editor
