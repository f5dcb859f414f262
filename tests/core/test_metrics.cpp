// Metrics on hand-made trajectories whose answers are computed by hand in each test.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "core/learn/metrics.hpp"

namespace sfgm {
namespace {

constexpr double kDt = 0.1;

Trajectory make_trajectory(std::size_t frames) {
  Trajectory t;
  t.decision_period_s = kDt;
  t.frames.resize(frames);
  for (std::size_t i = 0; i < frames; ++i) {
    t.frames[i].index = static_cast<int>(i);
    t.frames[i].time_s = kDt * static_cast<double>(i);
  }
  return t;
}

Trajectory with_headings(const std::vector<double>& headings_rad) {
  Trajectory t = make_trajectory(headings_rad.size());
  for (std::size_t i = 0; i < headings_rad.size(); ++i) t.frames[i].robot.heading_rad = headings_rad[i];
  return t;
}

TEST(Smoothness, CountsExactlyThreeSuddenTurnsAndIgnoresTheWrapAtPi) {
  std::vector<double> h = {0.0, 0.0, 0.0};
  // (1) a ramp up 0.3 + 0.3 rad: the centred difference reaches 0.6 rad > 30 deg once.
  for (double v : {0.3, 0.6, 0.6, 0.6}) h.push_back(v);
  // (2) a ramp down: -0.6 rad once (the magnitude counts).
  for (double v : {0.3, 0.0, 0.0, 0.0}) h.push_back(v);
  // Not counted: 0.25 rad steps give 0.5 rad (28.6 deg) differences, up to 3.0 rad.
  for (int i = 1; i <= 12; ++i) h.push_back(0.25 * i);
  for (double v : {3.0, 3.0}) h.push_back(v);
  // Not counted: a slow crossing of +-pi (0.1 rad a frame) that jumps by ~2 pi when wrapped.
  for (double v : {3.1, -3.1, -3.0, -3.0, -3.0}) h.push_back(v);
  // (3) a ramp of -0.3, -0.3 rad across -pi: wrapped values jump from -3.3 to +2.98.
  for (double v : {wrap_angle(-3.3), wrap_angle(-3.6), wrap_angle(-3.6), wrap_angle(-3.6)}) h.push_back(v);
  ASSERT_GT(wrap_angle(-3.3), 2.9);  // really wrapped

  const Trajectory t = with_headings(h);
  EXPECT_EQ(compute_metrics(t).smoothness, 3);

  // Without unwrapping, the two crossings would add counts: the heading really is unwrapped.
  const std::vector<double> u = unwrapped_headings_rad(t);
  ASSERT_EQ(u.size(), h.size());
  EXPECT_NEAR(u.back(), 2.0 * kPi - 3.6, 1e-12);  // 3.28 - 0.3 - 0.3, no 2 pi jump
  for (std::size_t i = 1; i < u.size(); ++i) EXPECT_LE(std::abs(u[i] - u[i - 1]), 0.3 + 1e-12);
}

TEST(Smoothness, AFilteredSampleIsTheCentredHeadingDifference) {
  const Trajectory t = with_headings({0.0, 0.1, 0.3, 0.6, 1.0});
  const std::vector<double> c = heading_changes_rad(t);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_NEAR(c[0], 0.3, 1e-12);
  EXPECT_NEAR(c[1], 0.5, 1e-12);
  EXPECT_NEAR(c[2], 0.7, 1e-12);
  EXPECT_EQ(compute_metrics(t).smoothness, 1);  // only 0.7 rad > 0.5236 rad
  EXPECT_TRUE(heading_changes_rad(with_headings({0.0, 1.0})).empty());
}

TEST(Smoothness, OneAbruptJumpCountsTwiceAsBothCentredSamplesSpanIt) {
  // The paper's plain reading: every filtered sample above 30 deg counts.
  EXPECT_EQ(compute_metrics(with_headings({0.0, 0.0, 0.0, 0.7, 0.7, 0.7})).smoothness, 2);
  MetricsConfig c;
  c.smoothness_threshold_rad = 0.8;
  EXPECT_EQ(compute_metrics(with_headings({0.0, 0.0, 0.0, 0.7, 0.7, 0.7}), c).smoothness, 0);
}

TEST(EpisodeOutcome, SuccessAndTimeToGoal) {
  Trajectory t = make_trajectory(5);
  t.status = EpisodeStatus::success;
  t.end_time_s = 12.3;
  EpisodeMetrics m = compute_metrics(t);
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.status, "success");
  EXPECT_DOUBLE_EQ(m.time_s, 12.3);
  EXPECT_EQ(m.frames, 5);

  t.status = EpisodeStatus::collision;
  t.end_time_s = 4.5;
  m = compute_metrics(t);
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.status, "collision");
  EXPECT_DOUBLE_EQ(m.time_s, 4.5);
}

TEST(PathLength, StraightLineAndAnLShape) {
  Trajectory t = make_trajectory(11);
  const Vec2 direction = unit_from_angle(kPi / 6.0);
  for (std::size_t i = 0; i < 11; ++i) t.frames[i].robot.position = Vec2(1.0, -2.0) + 0.1 * i * direction;
  EXPECT_NEAR(compute_metrics(t).path_length_m, 1.0, 1e-12);

  Trajectory l = make_trajectory(3);
  l.frames[1].robot.position = {3.0, 0.0};
  l.frames[2].robot.position = {3.0, 4.0};
  EXPECT_NEAR(compute_metrics(l).path_length_m, 7.0, 1e-12);  // not the 5 m chord
}

TEST(Proxemics, PersonPassingAtKnownDistanceAndAStaticNeighbour) {
  // Robot still at the origin. Person 0 walks along y = 0.3 from x = -2 to 2 in 0.1 m steps;
  // person 1 stands 1.0 m away throughout.
  Trajectory t = make_trajectory(41);
  for (std::size_t i = 0; i < 41; ++i) {
    t.frames[i].people.resize(2);
    t.frames[i].people[0].position = {-2.0 + 0.1 * static_cast<double>(i), 0.3};
    t.frames[i].people[1].position = {0.0, -1.0};
  }
  const EpisodeMetrics m = compute_metrics(t);
  EXPECT_NEAR(m.min_person_distance_m, 0.3, 1e-12);
  // Intimate (< 0.45 m): x^2 < 0.45^2 - 0.09 = 0.1125 -> |x| <= 0.3: 7 frames = 0.7 s.
  EXPECT_NEAR(m.intimate_time_s, 0.7, 1e-9);
  // Personal (< 1.2 m): x^2 < 1.35 -> |x| <= 1.1: 23 frames, plus person 1 in all 41.
  EXPECT_NEAR(m.personal_time_s, 2.3 + 4.1, 1e-9);

  // Once the episode has ended, its last frame is the terminal state: no time of its own.
  t.status = EpisodeStatus::timeout;
  t.frames.back().people[0].position = {0.0, 0.2};  // even if it is the closest
  const EpisodeMetrics ended = compute_metrics(t);
  EXPECT_NEAR(ended.min_person_distance_m, 0.2, 1e-12);
  EXPECT_NEAR(ended.intimate_time_s, 0.7, 1e-9);
  EXPECT_NEAR(ended.personal_time_s, 2.3 + 4.0, 1e-9);
}

TEST(Proxemics, NoPeopleGivesInfinityAndMinusOneInJson) {
  const EpisodeMetrics m = compute_metrics(make_trajectory(4));
  EXPECT_TRUE(std::isinf(m.min_person_distance_m));
  EXPECT_EQ(m.intimate_time_s, 0.0);
  EXPECT_EQ(metrics_to_json(m).at("min_person_distance_m").get<double>(), -1.0);
}

Trajectory with_partner_distances(const std::vector<double>& distances_m) {
  Trajectory t = make_trajectory(distances_m.size());
  for (std::size_t i = 0; i < distances_m.size(); ++i) {
    t.frames[i].robot.position = {1.0, 1.0};
    t.frames[i].partner.position = Vec2(1.0, 1.0) + distances_m[i] * unit_from_angle(0.7 * i);
  }
  return t;
}

TEST(Partner, DistanceMeanAndComfortShare) {
  const EpisodeMetrics m = compute_metrics(with_partner_distances({2.0, 2.5, 3.0, 1.5, 2.6, 1.0}));
  EXPECT_NEAR(m.partner_distance_mean_m, 12.6 / 6.0, 1e-12);
  EXPECT_NEAR(m.partner_comfort_share, 3.0 / 6.0, 1e-12);  // 2.0, 2.5, 2.6 lie in [1.7, 2.7]
  EXPECT_EQ(m.partner_lost_events, 0);

  // A finished episode: the terminal frame (9 m away) is left out of the time shares but
  // still ends in a lost event.
  Trajectory ended = with_partner_distances({2.0, 2.5, 3.0, 1.5, 2.6, 1.0, 9.0});
  ended.status = EpisodeStatus::partner_lost;
  const EpisodeMetrics e = compute_metrics(ended);
  EXPECT_NEAR(e.partner_distance_mean_m, 12.6 / 6.0, 1e-12);
  EXPECT_NEAR(e.partner_comfort_share, 3.0 / 6.0, 1e-12);
  EXPECT_EQ(e.partner_lost_events, 1);
}

TEST(Partner, LostEventsAreTransitionsPastTheLostDistance) {
  // 1 -> 6, 2 -> 7 and 5 -> 5.5 cross 5 m; 5.0 itself is not lost.
  EXPECT_EQ(compute_metrics(with_partner_distances({1, 6, 6, 2, 7, 3, 5, 5.5})).partner_lost_events, 3);
  // Starting beyond the distance is not an event; coming back and leaving again is.
  EXPECT_EQ(compute_metrics(with_partner_distances({6, 2, 6})).partner_lost_events, 1);
  MetricsConfig c;
  c.partner_lost_m = 6.5;
  EXPECT_EQ(compute_metrics(with_partner_distances({1, 6, 6, 2, 7, 3, 5, 5.5}), c).partner_lost_events, 1);
}

CollisionEvent contact(BodyKind a, BodyKind b, int b_index) {
  CollisionEvent e;
  e.a = {a, 0};
  e.b = {b, b_index};
  return e;
}

TEST(Collisions, CountedByTheKindOfTheOtherBody) {
  Trajectory t = make_trajectory(4);
  t.frames[1].collisions = {contact(BodyKind::robot, BodyKind::obstacle, 3),
                            contact(BodyKind::robot, BodyKind::person, 1)};
  t.frames[2].collisions = {contact(BodyKind::robot, BodyKind::obstacle, 0),
                            contact(BodyKind::person, BodyKind::obstacle, 2)};
  t.frames[3].collisions = {contact(BodyKind::partner, BodyKind::robot, 0)};
  const EpisodeMetrics m = compute_metrics(t);
  const std::map<std::string, int> expected = {{"obstacle", 2}, {"person", 1}, {"partner", 1}};
  EXPECT_EQ(m.collisions_by_kind, expected);
  EXPECT_EQ(m.non_robot_contacts, 1);
  const std::map<std::string, int> none = {{"obstacle", 0}, {"person", 0}, {"partner", 0}};
  EXPECT_EQ(compute_metrics(make_trajectory(2)).collisions_by_kind, none);
}

TEST(Jerk, CubicPositionHasJerkSix) {
  Trajectory t = make_trajectory(30);
  for (std::size_t i = 0; i < 30; ++i) {
    const double s = t.frames[i].time_s;
    t.frames[i].robot.position = {s * s * s, 0.0};
  }
  EXPECT_NEAR(compute_metrics(t).mean_jerk_mps3, 6.0, 1e-9);

  for (std::size_t i = 0; i < 30; ++i) {
    const double s = t.frames[i].time_s;
    t.frames[i].robot.position = {s * s * s, -2.0 * s * s * s + 3.0 * s * s};
  }
  EXPECT_NEAR(compute_metrics(t).mean_jerk_mps3, 6.0 * std::sqrt(5.0), 1e-8);
}

TEST(Jerk, ConstantAccelerationHasNoneAndShortTrajectoriesGiveZero) {
  Trajectory t = make_trajectory(10);
  for (std::size_t i = 0; i < 10; ++i) {
    const double s = t.frames[i].time_s;
    t.frames[i].robot.position = {0.5 * s * s + s, 2.0 * s};
  }
  EXPECT_NEAR(compute_metrics(t).mean_jerk_mps3, 0.0, 1e-9);
  Trajectory short_one = make_trajectory(3);
  short_one.frames[2].robot.position = {5.0, 0.0};
  EXPECT_EQ(compute_metrics(short_one).mean_jerk_mps3, 0.0);
}

TEST(Output, JsonHoldsEveryMetricAndTheTableNamesThem) {
  Trajectory t = with_partner_distances({2.0, 2.5, 3.0, 1.5, 2.6, 1.0});
  t.status = EpisodeStatus::timeout;
  t.end_time_s = 60.0;
  t.frames[2].collisions = {contact(BodyKind::robot, BodyKind::person, 0)};
  const EpisodeMetrics m = compute_metrics(t);
  const nlohmann::json j = metrics_to_json(m);
  for (const char* key : {"success", "status", "time_s", "smoothness", "path_length_m", "min_person_distance_m",
                          "intimate_time_s", "personal_time_s", "partner_distance_mean_m", "partner_comfort_share",
                          "partner_lost_events", "collisions_by_kind", "mean_jerk_mps3"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.at("status"), "timeout");
  EXPECT_EQ(j.at("collisions_by_kind").at("person"), 1);
  // Timed out: the terminal frame (1.0 m) is not an interval, so the mean is 11.6 / 5.
  EXPECT_NEAR(j.at("partner_distance_mean_m").get<double>(), 11.6 / 5.0, 1e-12);

  // Each row is the label, padded to the longest label plus two spaces, then the value; the
  // longest label is "partner within 2.2+-0.5 m [%]" (29 characters), so values start at column 31.
  const std::string table = metrics_table(m);
  auto row = [](const std::string& label, const std::string& value) {
    return "\n" + label + std::string(31 - label.size(), ' ') + value + "\n";
  };
  EXPECT_EQ(table.rfind("status" + std::string(25, ' ') + "timeout\n", 0), 0u) << table;
  EXPECT_NE(table.find(row("episode length [s]", "60.00")), std::string::npos) << table;  // not "time to goal"
  // Comfort share: 2.0, 2.5 and 2.6 m of the 5 intervals lie in [1.7, 2.7] m: 60.0 %.
  EXPECT_NE(table.find(row("partner within 2.2+-0.5 m [%]", "60.0")), std::string::npos) << table;
  EXPECT_NE(table.find(row("collisions with person", "1")), std::string::npos) << table;
  EXPECT_NE(table.find(row("min person distance [m]", "- (no people)")), std::string::npos) << table;
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

// metrics_to_json, the trial codec and summarise walk EpisodeMetrics::members(): the JSON
// holds exactly its fields (less the two secondary heading measures), each once.
TEST(Metrics, TheJsonHoldsEveryMemberOnce) {
  EpisodeMetrics m;
  m.min_person_distance_m = std::numeric_limits<double>::infinity();
  const nlohmann::json j = metrics_to_json(m);
  std::set<std::string> names;
  for_each_metric_field([&](const auto& field) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name;
    EXPECT_EQ(j.contains(field.name), field.in_json) << field.name;
  });
  EXPECT_EQ(names.size(), j.size() + 2);
  EXPECT_EQ(j["min_person_distance_m"], -1.0);  // no people
}

}  // namespace
}  // namespace sfgm
