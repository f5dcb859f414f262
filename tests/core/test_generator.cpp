// The scenario generator: every family gives files the loader accepts, with a planned path
// from the robot to the goal, 6-25 m apart, the same for the same seed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/source_dir.hpp"
#include "core/gen/scenario_generator.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/path_planner.hpp"

namespace sfgm {
namespace {

TEST(Generator, EveryFamilyIsValidReachableAndInRange) {
  for (ScenarioFamily f : kAllFamilies) {
    for (const Scenario& s : generate_family(f, 8, 17)) {
      SCOPED_TRACE(s.name);
      // What the file holds is what the loader reads, with every check.
      const std::string text = scenario_to_json(s).dump(2);
      const Scenario loaded = parse_scenario(text, s.name);
      EXPECT_EQ(scenario_to_json(loaded).dump(2), text);  // every field read back as written
      const double d = (s.goal.position - s.robot_start.position).norm();
      EXPECT_GE(d, 6.0);
      EXPECT_LE(d, 25.0);
      EXPECT_TRUE(plan_path(s, s.robot_start.position, s.goal.position).has_value());
      EXPECT_TRUE(plan_path(s, s.partner.start, s.goal.position).has_value());
      EXPECT_EQ(family_of(s.name), f);
    }
  }
}

TEST(Generator, SameSeedSameFileOtherSeedOtherFile) {
  for (ScenarioFamily f : kAllFamilies) {
    const std::string a = scenario_to_json(generate_scenario(f, 5, 3)).dump();
    EXPECT_EQ(a, scenario_to_json(generate_scenario(f, 5, 3)).dump());
    EXPECT_NE(a, scenario_to_json(generate_scenario(f, 6, 3)).dump());
  }
}

TEST(Generator, FamiliesHaveTheirPeople) {
  // Counter-flow: a dozen or so walkers; plaza: a crowd of 6 to 20.
  for (const Scenario& s : generate_family(ScenarioFamily::counterflow, 5, 2)) EXPECT_GE(s.people.size(), 8u);
  for (const Scenario& s : generate_family(ScenarioFamily::plaza, 5, 2)) {
    EXPECT_GE(s.people.size(), 6u);
    EXPECT_LE(s.people.size(), 20u);
  }
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Tiers, EasyIsTheGeneratorAsItWasByteForByte) {
  // scenarios/validation was made with `sfgm generate all --count 10 --seed 1 --out
  // scenarios/validation` before tiers existed (docs/SCENARIO.md); easy must give those files.
  // Every compiler: the generator never draws twice in one call's arguments (generator_parts.hpp).
  int compared = 0;
  for (ScenarioFamily f : kAllFamilies)
    for (const Scenario& s : generate_family(f, 10, 1, {}, Tier::easy)) {
      const std::filesystem::path file = source_dir() / "scenarios/validation" / (s.name + ".json");
      ASSERT_TRUE(std::filesystem::exists(file)) << file;
      EXPECT_EQ(scenario_text(s), file_text(file)) << file;
      EXPECT_TRUE(s.tier.empty());
      ++compared;
    }
  EXPECT_EQ(compared, 70);
}

TEST(Tiers, HarderTiersAreValidReachableAndCarryTheirNumbers) {
  for (Tier tier : {Tier::medium, Tier::hard, Tier::stress}) {
    const TierSpec spec = tier_spec(tier);
    for (ScenarioFamily f : kAllFamilies) {
      const Scenario s = generate_scenario(f, 23, 1, {}, tier);
      SCOPED_TRACE(s.name);
      const std::string text = scenario_text(s);
      const Scenario loaded = parse_scenario(text, s.name);  // every check of the loader
      EXPECT_EQ(scenario_text(loaded), text);
      EXPECT_EQ(loaded.tier, tier_name(tier));
      EXPECT_EQ(family_of(s.name), f);
      EXPECT_EQ(s.name.substr(s.name.size() - 4), std::string(1, tier_name(tier).front()) + "001");
      EXPECT_TRUE(plan_path(s, s.robot_start.position, s.goal.position).has_value());
      for (const PersonSpec& p : s.people) {
        EXPECT_GE(p.speed_mps, spec.walking_speed_mps.lo - 0.005);
        EXPECT_LE(p.speed_mps, spec.walking_speed_mps.hi + 0.005);
        if (!p.reacts_to_robot) {
          EXPECT_FALSE(p.gives_way);
        }
      }
      EXPECT_GE(s.lrf.noise_stddev_m, spec.lrf_noise_m.lo - 1e-9);
      EXPECT_LE(s.lrf.noise_stddev_m, spec.lrf_noise_m.hi + 1e-9);
    }
  }
}

TEST(Tiers, PeoplePerSquareMetreOfFreeFloorReachTheTierDensity) {
  // An open plaza has no closed walls: its free floor is the bounds less the obstacles, and the
  // hard tier fills it to 0.08 people per m^2 (up to rounding and the families' own crowd).
  for (int index = 0; index < 3; ++index) {
    const Scenario s = generate_scenario(ScenarioFamily::plaza, 5, index, {}, Tier::hard);
    double obstacles_m2 = 0.0;
    for (const Obstacle& o : s.obstacles) {
      if (const auto* c = std::get_if<CircleObstacle>(&o)) obstacles_m2 += kPi * c->radius_m * c->radius_m;
      if (const auto* b = std::get_if<BoxObstacle>(&o))
        obstacles_m2 += 4.0 * b->half_extents_m.x() * b->half_extents_m.y();
    }
    const Vec2 size = s.bounds.max - s.bounds.min;
    const double free_m2 = size.x() * size.y() - obstacles_m2;
    EXPECT_GE(static_cast<double>(s.people.size()), 0.08 * free_m2 - 2.0) << s.name << ": " << free_m2 << " m^2";
  }
}

TEST(Tiers, EachTierIsHarderOnEveryAxis) {
  const TierSpec easy = tier_spec(Tier::easy), medium = tier_spec(Tier::medium), hard = tier_spec(Tier::hard),
                 stress = tier_spec(Tier::stress);
  EXPECT_DOUBLE_EQ(easy.corridor_width_m.lo, 1.6);  // the families' own ranges
  EXPECT_DOUBLE_EQ(hard.corridor_width_m.lo, 1.3);
  EXPECT_DOUBLE_EQ(stress.corridor_width_m.lo, 1.2);
  EXPECT_DOUBLE_EQ(medium.density_per_m2.lo, 0.05);
  EXPECT_DOUBLE_EQ(hard.density_per_m2.lo, 0.08);
  EXPECT_DOUBLE_EQ(stress.density_per_m2.lo, 0.12);
  EXPECT_DOUBLE_EQ(stress.density_per_m2.hi, 0.20);
  EXPECT_DOUBLE_EQ(stress.walking_speed_mps.hi, 1.6);
  EXPECT_EQ(hard.impassive_share, 0.0);
  EXPECT_GT(hard.stubborn_share, 0.0);
  EXPECT_GT(stress.impassive_share, 0.0);
  EXPECT_EQ(tier_from_name("hard"), Tier::hard);
  EXPECT_FALSE(tier_from_name("brutal").has_value());
}

TEST(Generator, FamilyNames) {
  EXPECT_EQ(family_from_name("doorway"), ScenarioFamily::doorway);
  EXPECT_FALSE(family_from_name("kitchen").has_value());
  EXPECT_EQ(family_of("counterflow_012"), ScenarioFamily::counterflow);
  EXPECT_EQ(family_of("counterflow_h012"), ScenarioFamily::counterflow);
  EXPECT_FALSE(family_of("test_indoor").has_value());
}

}  // namespace
}  // namespace sfgm
