// The numbers of each difficulty tier (docs/SCENARIO.md, "Difficulty tiers"), chosen so that
// on the hard tier fixed mid levels succeed in roughly 40-90 % of trials (docs/SCENARIO.md says
// how they were calibrated).
#include "core/gen/tiers.hpp"

#include <cstddef>
#include <iterator>

#include "core/base/field_count.hpp"
#include "core/base/tier_names.hpp"

namespace sfgm {

std::string_view tier_name(Tier tier) {
  // Tier's order is kTierNames's (core/base/tier_names.hpp), which the scenario reader accepts.
  static_assert(std::size(kAllTiers) == kTierNames.size());
  return kTierNames[static_cast<std::size_t>(tier)];
}

std::optional<Tier> tier_from_name(std::string_view name) {
  for (Tier t : kAllTiers)
    if (tier_name(t) == name) return t;
  return std::nullopt;
}

namespace {

// One number of the tiers: its field and its value in easy, medium, hard and stress (the
// order of Tier). Easy's widths are the families' own ranges, and easy adds nothing on top.
template <class T>
struct TierRow {
  T TierSpec::*field;
  T by_tier[std::size(kAllTiers)];
};

// clang-format off
constexpr TierRow<Span> kRanges[] = {
    //                                easy          medium        hard          stress
    {&TierSpec::corridor_width_m,    {{1.6, 2.6},   {1.5, 2.4},   {1.3, 2.0},   {1.2, 1.8}}},
    {&TierSpec::counterflow_width_m, {{3.5, 4.5},   {3.0, 4.0},   {1.5, 2.3},   {1.3, 2.0}}},
    {&TierSpec::narrow_width_m,      {{2.0, 2.6},   {1.8, 2.4},   {1.5, 2.0},   {1.4, 1.8}}},
    {&TierSpec::door_width_m,        {{1.0, 1.6},   {1.0, 1.4},   {1.0, 1.3},   {1.0, 1.2}}},
    {&TierSpec::density_per_m2,      {{0.0, 0.0},   {0.05, 0.05}, {0.08, 0.08}, {0.12, 0.20}}},
    {&TierSpec::walking_speed_mps,   {{0.7, 1.3},   {0.7, 1.4},   {0.8, 1.5},   {0.8, 1.6}}},
    {&TierSpec::lrf_noise_m,         {{0.01, 0.01}, {0.02, 0.02}, {0.03, 0.03}, {0.05, 0.05}}},
};
constexpr TierRow<double> kNumbers[] = {
    //                                  easy  medium hard  stress
    {&TierSpec::min_passage_m,         {1.6,  1.5,   1.3,  1.2}},
    {&TierSpec::free_share,            {0.5,  0.5,   0.3,  0.3}},
    {&TierSpec::crossing_share,        {0.0,  0.3,   0.7,  0.7}},
    {&TierSpec::stubborn_share,        {0.0,  0.2,   0.5,  0.3}},
    {&TierSpec::impassive_share,       {0.0,  0.0,   0.0,  0.25}},
    {&TierSpec::slow_partner_share,    {0.0,  0.3,   0.5,  0.7}},
    {&TierSpec::pausing_partner_share, {0.0,  0.3,   0.5,  0.7}},
    {&TierSpec::no_right_of_way_share, {0.0,  0.3,   0.5,  1.0}},
};
// clang-format on
static_assert(field_count<TierSpec>() == 1 + std::size(kRanges) + std::size(kNumbers),
              "every number of TierSpec has its row in the table");

}  // namespace

TierSpec tier_spec(Tier tier) {
  const auto column = static_cast<std::size_t>(tier);
  TierSpec t;
  t.tier = tier;
  for (const TierRow<Span>& row : kRanges) t.*row.field = row.by_tier[column];
  for (const TierRow<double>& row : kNumbers) t.*row.field = row.by_tier[column];
  return t;
}

}  // namespace sfgm
