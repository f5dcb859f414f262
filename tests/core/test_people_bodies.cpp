// The people's bodies outside Box2D (core/sim/people_bodies.cpp): moves, overlaps undone on
// positions against hand-computed values, the velocity the motion made, and the contacts
// that begin, through World as the episodes use it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/sim/world.hpp"

namespace sfgm {
namespace {

constexpr double kDt = 0.05;

// An empty 20 m x 12 m hall; the robot and the partner in a far corner unless a test moves them.
Scenario hall() {
  Scenario s;
  s.name = "hall";
  s.bounds.min = {0.0, 0.0};
  s.bounds.max = {20.0, 12.0};
  s.robot_start.position = {19.0, 11.0};
  s.goal.position = {1.0, 1.0};
  s.partner.start = {17.5, 11.0};
  return s;
}

PersonSpec standing_at(const Vec2& at, double radius_m = 0.25) {
  PersonSpec p;
  p.name = "p";
  p.kind = PersonKind::static_person;
  p.start = at;
  p.radius_m = radius_m;
  return p;
}

int contacts_between(const World& world, BodyKind a, BodyKind b) {
  int n = 0;
  for (const CollisionEvent& e : world.collisions()) n += e.a.kind == a && e.b.kind == b;
  return n;
}

// Free people move by their velocity exactly (no engine between).
TEST(PeopleBodies, AFreePersonMovesByHisVelocityTimesTheStep) {
  Scenario s = hall();
  s.people.push_back(standing_at({5.0, 5.0}));
  World world(s);
  world.command_person(0, {1.2, -0.4});
  world.step(kDt);
  EXPECT_EQ(world.person(0).position, Vec2(5.0 + kDt * 1.2, 5.0 + kDt * -0.4));
  EXPECT_NEAR((world.person(0).velocity - Vec2(1.2, -0.4)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(world.collisions().empty());
}

// Two people who overlap by 0.1 m along x, standing: each moves back 0.05 m along the line of
// centres, and their contact begins once (person of lower index first).
TEST(PeopleBodies, AnOverlapIsSharedHalfEachAlongTheLineOfCentres) {
  Scenario s = hall();
  s.people.push_back(standing_at({5.0, 5.0}));
  s.people.push_back(standing_at({5.4, 5.0}));  // 0.4 m apart, radii 0.25 + 0.25
  World world(s);
  world.step(kDt);
  EXPECT_NEAR(world.person(0).position.x(), 4.95, 1e-12);
  EXPECT_NEAR(world.person(1).position.x(), 5.45, 1e-12);
  EXPECT_NEAR(world.person(0).position.y(), 5.0, 1e-12);
  // The push is the motion made: 0.05 m in 0.05 s.
  EXPECT_NEAR(world.person(0).velocity.x(), -1.0, 1e-9);
  ASSERT_EQ(contacts_between(world, BodyKind::person, BodyKind::person), 1);
  EXPECT_EQ(world.collisions()[0].a.index, 0);
  EXPECT_EQ(world.collisions()[0].b.index, 1);
  // Standing (the velocity kept is the push), touching still (0.5 m apart, within the 5 mm
  // slop): no new contact.
  world.command_person(0, {0.0, 0.0});
  world.command_person(1, {0.0, 0.0});
  world.step(kDt);
  EXPECT_EQ(contacts_between(world, BodyKind::person, BodyKind::person), 1);
  // Apart, then together again: a second contact.
  world.command_person(0, {-2.0, 0.0});
  world.step(kDt);
  world.command_person(0, {4.0, 0.0});
  world.command_person(1, {0.0, 0.0});
  world.step(kDt);
  EXPECT_EQ(contacts_between(world, BodyKind::person, BodyKind::person), 2);
}

// Walking into a wall at 1 m/s from 0.27 m: he ends at his radius from it, and his velocity
// keeps only its part along the wall.
TEST(PeopleBodies, AWallStopsAPersonAtHisRadiusAndTakesTheVelocityIntoIt) {
  Scenario s = hall();
  s.obstacles.push_back(WallObstacle{{{2.0, 5.0}, {18.0, 5.0}}});
  s.people.push_back(standing_at({8.0, 5.27}));
  World world(s);
  world.command_person(0, {0.6, -1.0});
  world.step(kDt);
  EXPECT_NEAR(world.person(0).position.y(), 5.25, 1e-12);
  EXPECT_NEAR(world.person(0).position.x(), 8.03, 1e-12);
  EXPECT_NEAR(world.person(0).velocity.x(), 0.6, 1e-9);
  EXPECT_NEAR(world.person(0).velocity.y(), -0.4, 1e-9);  // 0.02 m of the 0.05 m made
  ASSERT_EQ(contacts_between(world, BodyKind::person, BodyKind::obstacle), 1);
  EXPECT_EQ(world.collisions()[0].b.index, 0);
  EXPECT_NEAR(world.collisions()[0].point.y(), 5.0, 1e-12);
}

// A solid box: a person whose centre is pushed inside comes out through the nearest face.
TEST(PeopleBodies, APersonInsideASolidComesOutThroughTheNearestFace) {
  Scenario s = hall();
  s.obstacles.push_back(BoxObstacle{{10.0, 6.0}, {1.0, 1.0}, 0.0});  // x 9..11, y 5..7
  s.people.push_back(standing_at({10.0, 4.8}));
  World world(s);
  world.command_person(0, {0.0, 8.0});  // 0.4 m in one step: the centre ends at y 5.2, inside
  world.step(kDt);
  EXPECT_NEAR(world.person(0).position.y(), 5.0 - 0.25, 1e-12);
  EXPECT_NEAR(world.person(0).position.x(), 10.0, 1e-12);
}

// The robot does not give way to a person: the person is pushed out of its box, and the contact
// is the robot's (a = robot), which ends an episode.
TEST(PeopleBodies, APersonIsPushedOutOfTheRobotAndTheContactIsTheRobots) {
  Scenario s = hall();
  s.robot_start = {{10.0, 6.0}, 0.0};  // a 0.455 x 0.381 m box: x up to 10.2275
  s.people.push_back(standing_at({10.5, 6.0}));
  World world(s);
  world.command_person(0, {-1.0, 0.0});  // to 10.45: 0.2225 m from the front face
  world.step(kDt);
  EXPECT_NEAR(world.person(0).position.x(), 10.0 + 0.5 * RobotSpec{}.length_m + 0.25, 1e-6);
  EXPECT_NEAR(world.robot().position.x(), 10.0, 1e-6);
  ASSERT_EQ(contacts_between(world, BodyKind::robot, BodyKind::person), 1);
}

// A replayed (kinematic) person goes where his track says; the walker he meets takes all of the
// overlap.
TEST(PeopleBodies, AReplayedPersonIsNotPushedTheOtherTakesAllOfTheOverlap) {
  Scenario s = hall();
  CrowdTracks tracks;
  tracks.radius_m = 0.25;
  tracks.replay = std::make_shared<const std::vector<ReplayTrack>>(1);  // one replayed person
  s.crowd_tracks.push_back(tracks);
  s.people.push_back(standing_at({5.0, 5.0}));
  World world(s);
  const int replayed = world.replayed_begin();
  world.set_person_present(replayed, true, {5.3, 5.0});
  world.move_kinematic(replayed, {5.3, 5.0}, kDt);
  world.step(kDt);
  EXPECT_EQ(world.person(replayed).position, Vec2(5.3, 5.0));
  EXPECT_NEAR(world.person(0).position.x(), 4.8, 1e-12);
}

// The reference scan's and World::ray_cast's people are Box2D's own circle cast: a ray along
// y = 5 from x = 1 meets a 0.25 m person centred at x = 5 at x = 4.75.
TEST(PeopleBodies, RayCastsSeeThePeopleAsBox2DCirclesWould) {
  Scenario s = hall();
  s.people.push_back(standing_at({5.0, 5.0}));
  World world(s);
  const RayHit hit = world.ray_cast({1.0, 5.0}, {9.0, 5.0});
  EXPECT_EQ(hit.kind, HitKind::person);
  EXPECT_NEAR(1.0 + 8.0 * hit.fraction, 4.75, 1e-5);
  world.remove_person(0);  // parked: out of every cast
  EXPECT_EQ(world.ray_cast({1.0, 5.0}, {9.0, 5.0}).kind, HitKind::none);
}

}  // namespace
}  // namespace sfgm
