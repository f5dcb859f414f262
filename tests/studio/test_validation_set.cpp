// The held-out scenarios of a live training: a few of each tier, spread through each tier's
// files, the same every time.
#include <gtest/gtest.h>

#include "app/studio/core/validation_set.hpp"
#include "core/base/source_dir.hpp"

namespace sfgm::studio {
namespace {

Scenario named(const std::string& name, const std::string& tier) {
  Scenario s;
  s.name = name;
  s.tier = tier;
  return s;
}

std::vector<std::string> names(const std::vector<Scenario>& scenarios) {
  std::vector<std::string> out;
  for (const Scenario& s : scenarios) out.push_back(s.name);
  return out;
}

TEST(ValidationSet, KeepsAtMostKOfEachTierSpreadEvenly) {
  // easy: e0..e5 (6), k = 3 -> floor(i 6 / 3) = 0, 2, 4; hard: h0, h1 (2 <= 3: both); the
  // order given is kept, tiers interleaved as they were.
  const std::vector<Scenario> all{named("e0", ""), named("h0", "hard"), named("e1", ""),     named("e2", "easy"),
                                  named("e3", ""), named("e4", ""),     named("h1", "hard"), named("e5", "easy")};
  EXPECT_EQ(names(sample_per_tier(all, 3)), (std::vector<std::string>{"e0", "h0", "e2", "e4", "h1"}));
  // k = 4 of 6: floor(i 6 / 4) = 0, 1, 3, 4.
  EXPECT_EQ(names(sample_per_tier(all, 4)), (std::vector<std::string>{"e0", "h0", "e1", "e3", "e4", "h1"}));
  EXPECT_TRUE(sample_per_tier(all, 0).empty());
  EXPECT_EQ(sample_per_tier(all, 100).size(), all.size());
}

TEST(ValidationSet, SevenOfEachTierFolderAreOneOfEachFamily) {
  std::vector<Scenario> all;
  for (const auto& folder : tier_folders(sfgm::data_dir())) {
    const std::vector<Scenario> tier = load_folder(folder);
    ASSERT_EQ(tier.size(), 70u) << folder;
    all.insert(all.end(), tier.begin(), tier.end());
  }
  const std::vector<Scenario> kept = sample_per_tier(all, 7);
  ASSERT_EQ(kept.size(), 28u);
  const std::vector<std::string> families{"corridor", "counterflow", "doorway", "indoor", "narrow", "outdoor", "plaza"};
  const std::vector<std::string> tiers{"", "medium", "hard", "stress"};
  for (std::size_t t = 0; t < 4; ++t)
    for (std::size_t f = 0; f < 7; ++f) {
      const Scenario& s = kept[t * 7 + f];
      EXPECT_EQ(s.tier, tiers[t]) << s.name;
      EXPECT_EQ(s.name.rfind(families[f], 0), 0u) << s.name << " is not of " << families[f];
    }
}

}  // namespace
}  // namespace sfgm::studio
