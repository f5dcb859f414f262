#pragma once
// Difficulty tiers of the generated families (docs/SCENARIO.md, "Difficulty tiers"): easy is
// the families as they always were; medium, hard and stress raise the crowd's density, narrow
// the passages, speed the walkers up, turn off their give-way rules or their reactions to the
// robot altogether, slow the partner down and make him pause, and add LRF noise.
#include <optional>
#include <string_view>

namespace sfgm {

enum class Tier { easy, medium, hard, stress };

inline constexpr Tier kAllTiers[] = {Tier::easy, Tier::medium, Tier::hard, Tier::stress};

std::string_view tier_name(Tier tier);
std::optional<Tier> tier_from_name(std::string_view name);

// A [lo, hi] range drawn uniformly.
struct Span {
  double lo = 0.0, hi = 0.0;
};

// The numbers of one tier (the table in docs/SCENARIO.md; their one home is the table in
// core/gen/tiers.cpp, which tier_spec reads). Easy's widths are the families' own, and easy
// adds nothing on top of a family's draw.
struct TierSpec {
  Tier tier = Tier::easy;
  // Widths of the passages, m (the families' ranges; easy: the ranges they always had).
  Span corridor_width_m;
  Span counterflow_width_m;
  Span narrow_width_m;
  Span door_width_m;
  double min_passage_m = 0.0;  // the narrow family's cabinet leaves at least this
  // On top of the family's draw (none for easy):
  Span density_per_m2;                 // people per m^2 of free area; walkers are added up to it
  double free_share = 0.0;             // open ground: of the added people, free ones (the rest walk routes)
  double crossing_share = 0.0;         // of the added route walkers: their way crosses the robot's line
  Span walking_speed_mps;              // every person's speed is drawn again in this range
  double stubborn_share = 0.0;         // of the people: gives_way false
  double impassive_share = 0.0;        // of the people: reacts_to_robot false (and gives_way false)
  double slow_partner_share = 0.0;     // partner speeds U[0.3, 0.5] m/s instead of U[0, 0.75]
  double pausing_partner_share = 0.0;  // stop-and-look pauses every 5-12 s for 1-3 s
  double no_right_of_way_share = 0.0;  // nobody gives way to the partner
  Span lrf_noise_m;
};

// The numbers of `tier`, every field from the table.
TierSpec tier_spec(Tier tier);

}  // namespace sfgm
