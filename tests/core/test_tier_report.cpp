// `sfgm evaluate --by-tier`'s parts on hand-made inputs: the free floor and crowd density of a
// scenario, the Wilson interval, the density figure's bins and intervals, and the tables per
// tier and family.
#include <gtest/gtest.h>

#include <cmath>

#include "core/learn/statistics.hpp"
#include "core/report/density_figure.hpp"
#include "core/report/scenario_density.hpp"
#include "core/report/tier_report.hpp"
#include "tests/support/trial_results.hpp"

namespace sfgm {
namespace {

Scenario room(double width_m, double height_m) {
  Scenario s;
  s.name = "room";
  s.bounds = {{0.0, 0.0}, {width_m, height_m}};
  s.robot_start = {{1.05, 1.05}, 0.0};
  return s;
}

TEST(FreeArea, EmptyBoundsAreAllFloorAndAWallCutsOffTheOtherSide) {
  // 4 m x 3 m of 0.1 m cells, none near an obstacle: 1200 cells, 12 m^2.
  Scenario s = room(4.0, 3.0);
  EXPECT_NEAR(free_area_m2(s), 12.0, 1e-9);
  // A wall across at x = 2.02: the cells left of it (centres up to 1.95, 0.07 m off) only,
  // 20 x 30 cells = 6 m^2.
  s.obstacles.push_back(WallObstacle{{{2.02, 0.0}, {2.02, 3.0}}, false});
  EXPECT_NEAR(free_area_m2(s), 6.0, 1e-9);
  // A 0.96 m square box from 0.52 to 1.48 in that half: the 10 x 10 cells whose centres are
  // inside are not floor; the next ring's centres are 0.07 m off its faces: floor.
  s.obstacles.push_back(BoxObstacle{{1.0, 1.0}, {0.48, 0.48}, 0.0});
  s.robot_start.position = {1.95, 2.85};
  EXPECT_NEAR(free_area_m2(s), 5.0, 1e-9);
  // Eight people on it: the density.
  s.people.resize(8);
  EXPECT_NEAR(crowd_density_per_m2(s), 8.0 / 5.0, 1e-9);
  // A start inside a solid obstacle: no floor.
  s.robot_start.position = {1.0, 1.0};
  EXPECT_DOUBLE_EQ(free_area_m2(s), 0.0);
  EXPECT_DOUBLE_EQ(crowd_density_per_m2(s), 0.0);
}

TEST(Wilson, MatchesTheScoreIntervalByHand) {
  // 8 of 10 at z = 1.96: centre (0.8 + 0.19208) / 1.38416 = 0.716738, half-width 1.96 / 1.38416 x
  // sqrt(0.016 + 0.009604) = 1.416021 x 0.160012 = 0.226581: [0.490157, 0.943319].
  const Proportion p = wilson_interval(8, 10, 1.96);
  EXPECT_DOUBLE_EQ(p.share, 0.8);
  EXPECT_NEAR(p.low, 0.490157, 2e-6);
  EXPECT_NEAR(p.high, 0.943319, 2e-6);
  // All successes: the upper end is 1, the lower n / (n + z^2) = 30 / 33.8415.
  const Proportion all = wilson_interval(30, 30, 1.96);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
  EXPECT_NEAR(all.low, 30.0 / (30.0 + 1.96 * 1.96), 1e-12);
  const Proportion none = wilson_interval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TrialResult with_spl(const std::string& scenario, const std::string& method, int index, bool success, double spl) {
  TrialResult t = test::trial(scenario, method, index, 0, success);
  t.metrics.spl = spl;
  return t;
}

TEST(DensityFigure, ScenariosBinnedByDensityWithIntervalsPerMethod) {
  // Four scenarios at densities 0.02, 0.04, 0.08, 0.10 in two bins of two: bin 0 at 0.03,
  // bin 1 at 0.09. Method a succeeds 4 of 4 in bin 0 (spl 0.9, 0.9, 0.8, 0.8: mean 0.85) and 1
  // of 4 in bin 1.
  const std::map<std::string, double> density = {{"s1", 0.02}, {"s2", 0.04}, {"s3", 0.08}, {"s4", 0.10}};
  std::vector<TrialResult> trials;
  for (const char* s : {"s1", "s2"})
    for (int k = 0; k < 2; ++k) trials.push_back(with_spl(s, "a", k, true, k == 0 ? 0.9 : 0.8));
  for (const char* s : {"s3", "s4"})
    for (int k = 0; k < 2; ++k) trials.push_back(with_spl(s, "a", k, s[1] == '3' && k == 0, 0.0));
  trials.push_back(with_spl("s1", "b", 0, false, 0.0));
  const std::vector<DensityPoint> points = density_points(trials, density, 2);
  ASSERT_EQ(points.size(), 3u);  // a: 2 bins; b: only bin 0 has trials
  EXPECT_EQ(points[0].method, "a");
  EXPECT_NEAR(points[0].density_per_m2, 0.03, 1e-12);
  EXPECT_EQ(points[0].trials, 4);
  EXPECT_DOUBLE_EQ(points[0].success.share, 1.0);
  EXPECT_NEAR(points[0].spl.mean, 0.85, 1e-12);
  // t interval: sd of (0.9, 0.8, 0.9, 0.8) = 0.057735, t(3) = 3.18245: +- 0.091868.
  EXPECT_NEAR(points[0].spl.half_width, 3.182446 * 0.0577350 / 2.0, 1e-5);
  EXPECT_NEAR(points[1].density_per_m2, 0.09, 1e-12);
  EXPECT_DOUBLE_EQ(points[1].success.share, 0.25);
  EXPECT_EQ(points[2].method, "b");
  const std::string svg = density_svg(points);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find(">a</text>"), std::string::npos);
  EXPECT_NE(svg.find(">b</text>"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(TierReport, TablesPerTierAndFamilyInTheTiersOrder) {
  Scenario hard = room(4.0, 3.0), easy = room(4.0, 3.0), other = room(4.0, 3.0);
  hard.name = "corridor_001";
  hard.tier = "hard";
  hard.people.resize(6);  // 0.5 people per m^2
  easy.name = "corridor_002";
  other.name = "hand made";
  other.tier = "custom";
  const std::map<std::string, ScenarioTag> tags = scenario_tags({hard, easy, other});
  EXPECT_EQ(tags.at("corridor_002").tier, "easy");  // no tier key: easy
  EXPECT_EQ(tags.at("corridor_001").family, "corridor");
  EXPECT_NEAR(tags.at("corridor_001").density_per_m2, 0.5, 1e-9);
  EXPECT_EQ(tier_order(tags), (std::vector<std::string>{"easy", "hard", "custom"}));

  std::vector<TrialResult> trials;
  for (const std::string& m : {std::string("ql-sfgm"), std::string("fixed-mid")})
    for (int k = 0; k < 4; ++k) {
      trials.push_back(with_spl("corridor_001", m, k, k < 2, k < 2 ? 0.5 : 0.0));
      trials.push_back(with_spl("corridor_002", m, k, true, 1.0));
      trials.push_back(with_spl("hand made", m, k, true, 1.0));
    }
  SignificanceConfig significance;
  significance.policies.push_back({"ql-sfgm", "", 0});
  significance.shared_baselines = {"fixed-mid"};
  const std::string md = tiers_markdown(trials, tags, 4, significance);
  const std::size_t e = md.find("## Tier easy"), h = md.find("## Tier hard"), c = md.find("## Tier custom");
  ASSERT_NE(e, std::string::npos) << md;
  ASSERT_LT(e, h);
  ASSERT_LT(h, c);
  // The hard tier's corridor family: 2 of 4, Wilson [15.0, 85.0] %, spl 0.25.
  EXPECT_NE(md.find("| corridor | ql-sfgm | 4 | 50.0 [15.0, 85.0] | 0.250 [", h), std::string::npos) << md;
  EXPECT_NE(md.find("1 scenario, crowd density 0.500", h), std::string::npos) << md;
  EXPECT_NE(md.find("### Headroom of the hard tier against ql-sfgm's baselines", h), std::string::npos) << md;
  EXPECT_NE(md.find("| hand made | fixed-mid | 4 | 100.0", c), std::string::npos) << md;
}

TEST(TierReport, PairedTestsPerTierEachItsOwnHolmFamily) {
  // Two hard corridors and one easy one, 4 trials each: on the hard ones only the policy
  // succeeds (8 discordant pairs of the pooled family: McNemar p = 2 / 2^8 = 0.0078; m = 2
  // tests in the tier, success and smoothness: adjusted 0.0156, better); on the easy one both do.
  Scenario a = room(4.0, 3.0), b = room(4.0, 3.0), e = room(4.0, 3.0);
  a.name = "corridor_h001";
  b.name = "corridor_h002";
  a.tier = b.tier = "hard";
  e.name = "corridor_001";
  const std::map<std::string, ScenarioTag> tags = scenario_tags({a, b, e});
  std::vector<TrialResult> trials;
  for (int k = 0; k < 4; ++k)
    for (const std::string& name : {a.name, b.name, e.name}) {
      const bool hard = name != e.name;
      trials.push_back(with_spl(name, "ql-sfgm", k, true, 0.9));
      trials.push_back(with_spl(name, "fixed-mid", k, !hard, hard ? 0.0 : 0.9));
    }
  SignificanceConfig significance;
  significance.policies.push_back({"ql-sfgm", "", 0});
  significance.shared_baselines = {"fixed-mid"};
  const std::string md = tier_significance_markdown(trials, tags, 4, significance);
  const std::size_t easy = md.find("\n## Tier easy\n"), hard = md.find("\n## Tier hard\n");
  ASSERT_NE(easy, std::string::npos) << md;
  ASSERT_LT(easy, hard) << md;
  // Each tier's report one heading level down, with its own Holm family.
  EXPECT_NE(md.find("\n#### ql-sfgm\n", hard), std::string::npos) << md;
  EXPECT_EQ(md.find("\n### ql-sfgm\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| corridor | fixed-mid | 8 / 0 | 0.0078 | 0.0156 |", hard), std::string::npos) << md;
  EXPECT_NE(md.find("**better** |", hard), std::string::npos) << md;
  const std::string easy_part = md.substr(easy, hard - easy);
  EXPECT_NE(easy_part.find("| corridor | fixed-mid | 0 / 0 | 1.0000 | 1.0000 |"), std::string::npos) << md;
  EXPECT_EQ(easy_part.find("**better**"), std::string::npos) << md;
}

}  // namespace
}  // namespace sfgm
