#pragma once
// Two features Table I leaves out, each switchable (docs/LEARNING.md, "What the state cannot
// see"): the width of the passage ahead on the global path and the turn the path takes ahead.
// Switched on, each multiplies the state space by 3: the extended index is Table I's index
// plus kStateCount times the extras' mixed-radix code (passage width first, then the turn).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>

#include "core/base/field_count.hpp"
#include "core/model/state.hpp"

namespace sfgm {

// How far ahead along the global path both features look (m): the guide's hold distance
// before a narrow passage (2 m) and the P3DX's length.
constexpr double kAheadLook_m = 3.0;
// Passage width bins: narrower than two can pass (the guide's pass width), narrower than
// this, or wide.
constexpr double kNarrowPassage_m = 1.7;
constexpr double kMediumPassage_m = 3.0;
// Turn bins on the path's direction change within the look-ahead: straight below the first,
// a bend below the second, sharper beyond.
constexpr double kStraightTurn_deg = 20.0;
constexpr double kBendTurn_deg = 60.0;
constexpr std::uint32_t kExtraBins = 3;

// What the episode measures ahead, binned: 0 = wide / straight, 1 = medium / bend,
// 2 = narrow / sharp.
struct SituationAhead {
  int passage = 0;
  int turn = 0;
  bool operator==(const SituationAhead& o) const { return passage == o.passage && turn == o.turn; }
};
int passage_bin(double width_m);
int turn_bin(double turn_rad);

struct StateExtras {
  bool passage_width = false;
  bool turn_ahead = false;
  auto members() const { return std::tie(passage_width, turn_ahead); }
  bool operator==(const StateExtras& o) const { return members() == o.members(); }
  bool operator!=(const StateExtras& o) const { return !(*this == o); }
  bool any() const { return passage_width || turn_ahead; }
};
static_assert(members_cover_fields<StateExtras>(), "a field of StateExtras is missing from members()");

std::uint32_t extras_multiplier(const StateExtras& extras);  // 1, 3 or 9
std::uint32_t state_count(const StateExtras& extras);        // kStateCount x the multiplier
// Table I's index extended by the switched-on extras.
std::uint32_t extended_state(std::uint32_t table_index, const SituationAhead& ahead, const StateExtras& extras);
// Table I's part of an extended index, and the extras' code (0 when none are on).
inline std::uint32_t table_state_of(std::uint32_t extended) { return extended % kStateCount; }
inline std::uint32_t extras_code_of(std::uint32_t extended) { return extended / kStateCount; }

// "passage-width", "turn-ahead", comma-separated (the CLI's --state-extras and the policy
// header); an empty string is none. nullopt names an unknown one through `bad`.
std::optional<StateExtras> parse_state_extras(std::string_view text, std::string* bad = nullptr);
std::string state_extras_text(const StateExtras& extras);

}  // namespace sfgm
