// The numbers of each difficulty tier (docs/SCENARIO.md, "Difficulty tiers"), chosen so that
// on the hard tier fixed mid levels succeed in roughly 40-90 % of trials (docs/SCENARIO.md says
// how they were calibrated).
#include "core/gen/tiers.hpp"

namespace sfgm {

std::string_view tier_name(Tier tier) {
  switch (tier) {
    case Tier::easy:
      return "easy";
    case Tier::medium:
      return "medium";
    case Tier::hard:
      return "hard";
    case Tier::stress:
      return "stress";
  }
  return "easy";
}

std::optional<Tier> tier_from_name(std::string_view name) {
  for (Tier t : kAllTiers)
    if (tier_name(t) == name) return t;
  return std::nullopt;
}

TierSpec tier_spec(Tier tier) {
  TierSpec t;
  t.tier = tier;
  switch (tier) {
    case Tier::easy:
      break;
    case Tier::medium:
      t.corridor_width_m = {1.5, 2.4};
      t.counterflow_width_m = {3.0, 4.0};
      t.narrow_width_m = {1.8, 2.4};
      t.door_width_m = {1.0, 1.4};
      t.min_passage_m = 1.5;
      t.density_per_m2 = {0.05, 0.05};
      t.crossing_share = 0.3;
      t.walking_speed_mps = {0.7, 1.4};
      t.stubborn_share = 0.2;
      t.slow_partner_share = 0.3;
      t.pausing_partner_share = 0.3;
      t.no_right_of_way_share = 0.3;
      t.lrf_noise_m = {0.02, 0.02};
      break;
    case Tier::hard:
      t.corridor_width_m = {1.3, 2.0};
      t.counterflow_width_m = {1.5, 2.3};
      t.narrow_width_m = {1.5, 2.0};
      t.door_width_m = {1.0, 1.3};
      t.min_passage_m = 1.3;
      t.density_per_m2 = {0.08, 0.08};
      t.free_share = 0.3;
      t.crossing_share = 0.7;
      t.walking_speed_mps = {0.8, 1.5};
      t.stubborn_share = 0.5;
      t.slow_partner_share = 0.5;
      t.pausing_partner_share = 0.5;
      t.no_right_of_way_share = 0.5;
      t.lrf_noise_m = {0.03, 0.03};
      break;
    case Tier::stress:
      t.corridor_width_m = {1.2, 1.8};
      t.counterflow_width_m = {1.3, 2.0};
      t.narrow_width_m = {1.4, 1.8};
      t.door_width_m = {1.0, 1.2};
      t.min_passage_m = 1.2;
      t.density_per_m2 = {0.12, 0.20};
      t.free_share = 0.3;
      t.crossing_share = 0.7;
      t.walking_speed_mps = {0.8, 1.6};
      t.stubborn_share = 0.3;
      t.impassive_share = 0.25;
      t.slow_partner_share = 0.7;
      t.pausing_partner_share = 0.7;
      t.no_right_of_way_share = 1.0;
      t.lrf_noise_m = {0.05, 0.05};
      break;
  }
  return t;
}

}  // namespace sfgm
