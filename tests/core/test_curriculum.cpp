// The generated curriculum: family lists, a seed of its own, and training that draws a
// scenario of the curriculum per episode.
#include <gtest/gtest.h>

#include <set>

#include "core/gen/curriculum.hpp"
#include "core/learn/trainer.hpp"

namespace sfgm {
namespace {

TEST(Curriculum, FamilyListsWithThePapersThree) {
  const std::vector<ScenarioFamily> f = parse_families("corridor,paper,corridor");
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], ScenarioFamily::corridor);
  EXPECT_EQ(f[1], ScenarioFamily::indoor);
  EXPECT_EQ(f[2], ScenarioFamily::outdoor);
  EXPECT_EQ(f[3], ScenarioFamily::narrow);
  EXPECT_EQ(parse_families("all").size(), std::size(kAllFamilies));
  EXPECT_THROW(parse_families("corridor,maze"), std::invalid_argument);
  EXPECT_THROW(parse_families(""), std::invalid_argument);
}

TEST(Curriculum, OwnSeedDeterministicScenarios) {
  EXPECT_NE(curriculum_seed(1), 1u);  // the validation set was generated with seed 1
  EXPECT_NE(curriculum_seed(1), curriculum_seed(2));
  CurriculumSpec spec{parse_families("doorway,outdoor"), 2, curriculum_seed(3)};
  const std::vector<Scenario> a = curriculum_scenarios(spec), b = curriculum_scenarios(spec);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0].name, "doorway_000");
  EXPECT_EQ(a[3].name, "outdoor_001");
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(scenario_fingerprint(a[i]), scenario_fingerprint(b[i]));
}

TEST(Curriculum, SampledTrainingDrawsAcrossTheCurriculum) {
  std::vector<Scenario> pool = curriculum_scenarios({parse_families("corridor,plaza"), 3, curriculum_seed(4)});
  TrainingConfig config;
  config.order = ScenarioOrder::sample;
  const Trainer trainer(pool, config, 4);
  std::set<std::size_t> drawn;
  for (std::int64_t e = 0; e < 60; ++e) drawn.insert(trainer.scenario_for(e));
  EXPECT_EQ(drawn.size(), pool.size());  // 60 draws over 6 scenarios miss one with p <= 6 (5/6)^60 = 1.1e-4
}

}  // namespace
}  // namespace sfgm
