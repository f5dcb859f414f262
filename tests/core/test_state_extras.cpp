// The switchable state features beyond Table I (docs/LEARNING.md, "What the state cannot
// see"): their bins, the extended index, what the episode measures ahead on its path, and
// policies that keep them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/base/file_error.hpp"
#include "core/io/policy_header.hpp"
#include "core/io/policy_io.hpp"
#include "core/learn/trainer.hpp"
#include "core/model/state_extras.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/narrow_passages.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/sight_lines.hpp"

namespace sfgm {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(StateExtras, BinsSplitWhereDeclared) {
  EXPECT_EQ(passage_bin(1.69), 2);
  EXPECT_EQ(passage_bin(1.70), 1);
  EXPECT_EQ(passage_bin(2.99), 1);
  EXPECT_EQ(passage_bin(3.00), 0);
  EXPECT_EQ(passage_bin(INFINITY), 0);
  EXPECT_EQ(turn_bin(19.9 * kDeg), 0);
  EXPECT_EQ(turn_bin(-20.0 * kDeg), 1);
  EXPECT_EQ(turn_bin(59.9 * kDeg), 1);
  EXPECT_EQ(turn_bin(60.01 * kDeg), 2);
  EXPECT_EQ(turn_bin(3.1), 2);
}

TEST(StateExtras, TheExtendedIndexIsMixedRadixAboveTableI) {
  const SituationAhead narrow_bend{2, 1};
  EXPECT_EQ(extended_state(1234, narrow_bend, StateExtras{}), 1234u);
  EXPECT_EQ(extended_state(1234, narrow_bend, StateExtras{true, false}), 1234u + 2u * kStateCount);
  EXPECT_EQ(extended_state(1234, narrow_bend, StateExtras{false, true}), 1234u + 1u * kStateCount);
  EXPECT_EQ(extended_state(1234, narrow_bend, StateExtras{true, true}), 1234u + (2u + 3u * 1u) * kStateCount);
  EXPECT_EQ(state_count(StateExtras{}), 43200u);
  EXPECT_EQ(state_count(StateExtras{true, false}), 129600u);
  EXPECT_EQ(state_count(StateExtras{true, true}), 388800u);
  // The largest index fits the largest count.
  EXPECT_EQ(extended_state(kStateCount - 1, {2, 2}, StateExtras{true, true}), state_count(StateExtras{true, true}) - 1);
  EXPECT_EQ(table_state_of(1234u + 5u * kStateCount), 1234u);
  EXPECT_EQ(extras_code_of(1234u + 5u * kStateCount), 5u);
}

TEST(StateExtras, NamesParseAndUnknownOnesAreNamed) {
  EXPECT_EQ(parse_state_extras(""), StateExtras{});
  EXPECT_EQ(parse_state_extras("turn-ahead"), (StateExtras{false, true}));
  EXPECT_EQ(parse_state_extras("turn-ahead,passage-width"), (StateExtras{true, true}));
  std::string bad;
  EXPECT_FALSE(parse_state_extras("passage-width,width", &bad).has_value());
  EXPECT_EQ(bad, "width");
  EXPECT_EQ(state_extras_text(StateExtras{true, true}), "passage-width,turn-ahead");
  EXPECT_EQ(state_extras_text(StateExtras{}), "");
}

// A room of 20 m x 10 m; a 1.3 m corridor from x = 8 to 12 along y = 5 (walls above and below),
// then open floor. The path runs straight along y = 5.
Scenario corridor_room() {
  Scenario s;
  s.name = "corridor_room";
  s.bounds = {{0.0, 0.0}, {20.0, 10.0}};
  s.obstacles.push_back(WallObstacle{{{0.0, 0.0}, {20.0, 0.0}, {20.0, 10.0}, {0.0, 10.0}}, true});
  s.obstacles.push_back(BoxObstacle{{10.0, 2.175}, {2.0, 2.175}, 0.0});
  s.obstacles.push_back(BoxObstacle{{10.0, 7.825}, {2.0, 2.175}, 0.0});
  s.robot_start = {{2.0, 5.0}, 0.0};
  s.partner.start = {0.8, 5.0};
  s.goal.position = {18.0, 5.0};
  s.time_limit_s = 60.0;
  return s;
}

TEST(SituationAhead, TheCorridorShowsWithinThreeMetresAndNotBefore) {
  const Scenario s = corridor_room();
  const std::optional<Path> path = plan_path(s, s.robot_start.position, s.goal.position);
  ASSERT_TRUE(path.has_value());
  const SightLines sight(s.obstacles, s.bounds);
  NarrowPassages narrow(*path, sight, 1.7);
  narrow.entrance_ahead({2.0, 5.0});  // 6 m before the corridor: wide floor (2 x 1.7 m cap)
  EXPECT_NEAR(narrow.width_ahead_m(kAheadLook_m), 3.4, 1e-9);
  EXPECT_EQ(passage_bin(narrow.width_ahead_m(kAheadLook_m)), 0);
  EXPECT_NEAR(narrow.turn_ahead_rad(kAheadLook_m), 0.0, 1e-9);
  for (double x = 2.0; x <= 5.5; x += 0.1) narrow.entrance_ahead({x, 5.0});  // 2.5 m before it
  EXPECT_NEAR(narrow.width_ahead_m(kAheadLook_m), 1.3, 0.02);
  EXPECT_EQ(passage_bin(narrow.width_ahead_m(kAheadLook_m)), 2);
}

// An L: a 3 m wide lane east along y = 1.5, then north along x = 13.5.
Scenario l_corner() {
  Scenario s;
  s.name = "l_corner";
  s.bounds = {{0.0, 0.0}, {15.0, 15.0}};
  s.obstacles.push_back(WallObstacle{{{0.0, 0.0}, {15.0, 0.0}, {15.0, 15.0}, {0.0, 15.0}}, true});
  s.obstacles.push_back(BoxObstacle{{6.0, 9.0}, {6.0, 6.0}, 0.0});
  s.robot_start = {{1.5, 1.5}, 0.0};
  s.partner.start = {0.6, 1.5};
  s.goal.position = {13.5, 13.5};
  s.time_limit_s = 90.0;
  return s;
}

TEST(SituationAhead, TheCornerIsASharpTurnOnlyWhenItIsNear) {
  const Scenario s = l_corner();
  const std::optional<Path> path = plan_path(s, s.robot_start.position, s.goal.position);
  ASSERT_TRUE(path.has_value());
  const SightLines sight(s.obstacles, s.bounds);
  NarrowPassages narrow(*path, sight, 1.7);
  narrow.entrance_ahead(s.robot_start.position);
  EXPECT_EQ(turn_bin(narrow.turn_ahead_rad(kAheadLook_m)), 0);  // 12 m from the corner
  // Walk the path's first leg (east) up to 2 m before its end, where the path turns north.
  ASSERT_GE(path->points.size(), 3u);
  const Vec2 from = path->points[0], to = path->points[1];
  const Vec2 along = (to - from).normalized();
  for (double d = 0.0; d <= (to - from).norm() - 2.0; d += 0.1) narrow.entrance_ahead(from + along * d);
  const double turn = narrow.turn_ahead_rad(kAheadLook_m);
  EXPECT_GT(turn, 60.0 * kDeg) << "turn ahead " << turn / kDeg << " deg";
  EXPECT_LE(turn, 90.0 * kDeg + 1e-9);
}

TEST(StateExtras, ALearnerWithExtrasHasTablesForThemAndItsPolicyKeepsThem) {
  TrainingConfig config;
  config.q.state_extras = {true, true};
  Policy p{config, 7, {{"room", 1}}, {}, std::nullopt, QLearner(config.q)};
  EXPECT_EQ(p.learner.tables().state_count(), 388800u);
  Action a;
  const std::uint32_t high = extended_state(600, {2, 2}, config.q.state_extras);
  p.learner.update(high, a, 2.5, 27, false);
  const Policy back = parse_policy(serialize_policy(p), "extras.policy");
  EXPECT_EQ(back.config.q.state_extras, config.q.state_extras);
  EXPECT_EQ(back.learner.tables().state_count(), 388800u);
  EXPECT_FLOAT_EQ(back.learner.tables().q(0, high, 0), p.learner.tables().q(0, high, 0));
  EXPECT_EQ(back.learner.tables().visits(high), 1u);
}

TEST(StateExtras, AnUnknownExtraInAPolicyHeaderIsLocated) {
  policy_detail::PolicyHeader header;
  header.tables = 1;
  nlohmann::json j = policy_detail::header_to_json(header);
  j["config"]["state_extras"] = "passage-width,stairs";
  try {
    policy_detail::read_policy_header(j.dump(1) + "\n", "p.policy", 2);
    FAIL() << "accepted";
  } catch (const FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("p.policy"), std::string::npos) << m;
    EXPECT_NE(m.find("/config/state_extras"), std::string::npos) << m;
    EXPECT_NE(m.find("stairs"), std::string::npos) << m;
  }
}

TEST(StateExtras, TrainingThroughACorridorVisitsTheNarrowStates) {
  TrainingConfig config;
  config.q.state_extras = {true, false};
  Trainer trainer({corridor_room()}, config, 5);
  for (int e = 0; e < 3; ++e) trainer.run_episode();
  bool narrow = false, wide = false;
  for (std::uint32_t x : trainer.learner().tables().visited_states()) {
    narrow = narrow || extras_code_of(x) == 2;
    wide = wide || extras_code_of(x) == 0;
  }
  EXPECT_TRUE(narrow);
  EXPECT_TRUE(wide);
}

}  // namespace
}  // namespace sfgm
