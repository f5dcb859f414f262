// The crowd's neighbour grid: on random crowds its lists are exactly the brute-force lists of
// every pair within the model's reach, no pair left out has a non-zero term, and the crowd's
// velocities and forces with the grid are bit for bit those summed over everyone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "core/sim/crowd_neighbours.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/pedestrians.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

struct RandomCrowd {
  std::vector<SocialAgent> people;
  std::vector<double> speed_bounds;
  Bounds area;
};

// People in a 30 x 20 m area (some just outside it, some far off as someone who has left),
// walking in every direction at up to `top_speed_mps`, some standing, some on top of each
// other. The slower the crowd, the tighter the grid's search round each person.
RandomCrowd random_crowd(std::uint64_t seed, int count, double top_speed_mps = 2.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-2.0, 32.0), y(-2.0, 22.0), speed(0.0, top_speed_mps), angle(-kPi, kPi),
      radius(0.15, 0.4), unit(0.0, 1.0);
  RandomCrowd c;
  c.area = {{0.0, 0.0}, {30.0, 20.0}};
  for (int i = 0; i < count; ++i) {
    SocialAgent a;
    a.position = {x(rng), y(rng)};
    const double u = unit(rng);
    if (u < 0.05 && i > 0) a.position = c.people[static_cast<std::size_t>(i - 1)].position;  // on top
    if (u > 0.97) a.position = {1030.0 + 10.0 * i, 1020.0};                                  // parked
    a.velocity = unit(rng) < 0.2 ? Vec2(0.0, 0.0) : Vec2(speed(rng) * unit_from_angle(angle(rng)));
    a.radius_m = radius(rng);
    c.people.push_back(a);
    c.speed_bounds.push_back(speed(rng));
  }
  return c;
}

std::vector<int> listed(const CrowdNeighbours& n, std::size_t i) {
  std::vector<int> out;
  for (const CrowdNeighbours::Lower& low : n.lower(i)) out.push_back(low.index);
  for (int j : n.upper(i)) out.push_back(j);
  return out;
}

TEST(CrowdNeighbours, GridListsAreTheBruteForceListsOnRandomCrowds) {
  const PedestrianModel model;
  CrowdNeighbours grid;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const RandomCrowd c = random_crowd(seed, 40 + 15 * static_cast<int>(seed), 0.75 * static_cast<double>(seed % 4));
    grid.build(c.people, c.speed_bounds, model, c.area);  // the same object reused: no stale cells
    std::size_t total = 0;
    for (std::size_t i = 0; i < c.people.size(); ++i) {
      std::vector<int> brute;
      for (std::size_t j = 0; j < c.people.size(); ++j)
        if (j != i && grid.may_interact(i, j)) brute.push_back(static_cast<int>(j));
      ASSERT_EQ(listed(grid, i), brute) << "seed " << seed << " person " << i;
      total += brute.size();
    }
    EXPECT_GT(total, c.people.size());                        // the crowds are dense enough to have neighbours
    EXPECT_LT(total, c.people.size() * c.people.size() / 4);  // and the lists are short
  }
}

// Each pair is found in exactly one cell however many cells the two boxes share: runners whose
// look-ahead boxes span many cells (up to 8 m/s: 32 m in the 4 s horizon), in an area far larger
// than the crowd (coarse cells) and in a small one (people outside the grid on every side).
TEST(CrowdNeighbours, LongLookAheadBoxesAreListedOnceAndExactly) {
  const PedestrianModel model;
  CrowdNeighbours grid;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    RandomCrowd c = random_crowd(50 + seed, 120, 8.0);
    if (seed % 2 == 0) c.area = {{-200.0, -150.0}, {400.0, 300.0}};  // 4 cells per person: coarse
    if (seed % 3 == 0) c.area = {{10.0, 8.0}, {14.0, 11.0}};         // most people outside it
    grid.build(c.people, c.speed_bounds, model, c.area);
    std::size_t total = 0;
    for (std::size_t i = 0; i < c.people.size(); ++i) {
      std::vector<int> brute;
      for (std::size_t j = 0; j < c.people.size(); ++j)
        if (j != i && grid.may_interact(i, j)) brute.push_back(static_cast<int>(j));
      const std::vector<int> l = listed(grid, i);
      ASSERT_EQ(l, brute) << "seed " << seed << " person " << i;  // no pair twice, none missing
      total += l.size();
    }
    EXPECT_EQ(total, 2 * grid.pair_count());
    EXPECT_GT(grid.pair_count(), c.people.size());  // fast runners meet many others
  }
}

// The reach test of docs/MODEL.md ("Neighbours") written out on its own, without any grid,
// box or pretest: each pair (i < j) it passes, with the rounding of the model's test (the
// same operations in the same order), so the lists must match it to the pair.
std::vector<std::vector<int>> reference_upper(const RandomCrowd& c, const PedestrianModel& m) {
  constexpr double kSlack = 1e-6;  // crowd_neighbours.cpp, kRelativeSlack
  struct Agent {
    double x, y, radius, reach, low_x, low_y, high_x, high_y;
  };
  const double clearance = std::max(0.0, m.person_passing_clearance_m);
  const double horizon = std::max(0.0, m.anticipation_horizon_s);
  const double fixed = std::max({0.0, social_detail::kRepulsionCutoffRanges * m.person_range_m, m.face_off_range_m});
  std::vector<Agent> agents;
  double extent = 0.0;
  for (std::size_t i = 0; i < c.people.size(); ++i) {
    const SocialAgent& p = c.people[i];
    const double speed = i < c.speed_bounds.size() ? std::abs(c.speed_bounds[i]) : 0.0;
    const double x = p.position.x(), y = p.position.y();
    const double end_x = x + horizon * p.velocity.x(), end_y = y + horizon * p.velocity.y();
    const Agent a{x,
                  y,
                  std::max(0.0, p.radius_m),
                  std::max(fixed, std::max(0.0, m.headway_time_s) * speed),
                  std::min(x, end_x),
                  std::min(y, end_y),
                  std::max(x, end_x),
                  std::max(y, end_y)};
    extent = std::max({extent, std::abs(x), std::abs(y), std::abs(end_x), std::abs(end_y), a.reach});
    agents.push_back(a);
  }
  const double margin = kSlack * (1.0 + extent);
  std::vector<std::vector<int>> upper(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i)
    for (std::size_t j = i + 1; j < agents.size(); ++j) {
      const Agent& a = agents[i];
      const Agent& b = agents[j];
      const double dx = a.x - b.x, dy = a.y - b.y;
      const double reach = (a.radius + b.radius + std::max(a.reach, b.reach)) * (1.0 + kSlack) + margin;
      const bool near = !(dx * dx + dy * dy > reach * reach);
      const double w = a.radius + b.radius + clearance + margin;
      const bool boxes = !(a.low_x - b.high_x > w) && !(b.low_x - a.high_x > w) && !(a.low_y - b.high_y > w) &&
                         !(b.low_y - a.high_y > w);
      if (near || boxes) upper[i].push_back(static_cast<int>(j));
    }
  return upper;
}

// The grid's lists, slots and pair count are exactly those of the reach test over every pair,
// on crowds of 25 to 500 people: walkers and runners whose look-ahead boxes span many cells,
// people outside the area (a small area, the parked), people on top of each other (a crowd
// huddled on one spot), speed bounds missing for some; one object reused for all, growing and
// shrinking.
TEST(CrowdNeighbours, GridListsAreThoseOfTheReachTestOverAllPairs) {
  const PedestrianModel model;
  CrowdNeighbours grid;
  int crowds = 0;
  std::size_t pairs = 0, people = 0;
  for (const int count : {25, 30, 60, 120, 250, 500, 40, 300}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      RandomCrowd c = random_crowd(1000 * seed + static_cast<std::uint64_t>(count), count,
                                   seed == 4 ? 8.0 : 0.75 * static_cast<double>(seed));
      if (seed == 2) c.area = {{10.0, 8.0}, {14.0, 11.0}};         // most people outside it
      if (seed == 3) c.area = {{-300.0, -200.0}, {500.0, 400.0}};  // coarse cells
      if (seed == 3)
        for (std::size_t i = 0; i < c.people.size(); i += 3) c.people[i].position = {15.0, 10.0};  // a huddle
      if (seed == 4) c.speed_bounds.resize(c.speed_bounds.size() / 2);
      grid.build(c.people, c.speed_bounds, model, c.area);
      ASSERT_FALSE(grid.lists_everyone());
      const std::vector<std::vector<int>> upper = reference_upper(c, model);
      std::vector<std::vector<CrowdNeighbours::Lower>> lower(upper.size());
      int slot = 0;
      for (std::size_t i = 0; i < upper.size(); ++i) {
        ASSERT_EQ(grid.upper_slot(i), slot) << count << " people, seed " << seed << ", person " << i;
        for (int j : upper[i]) lower[static_cast<std::size_t>(j)].push_back({static_cast<int>(i), slot++});
      }
      ASSERT_EQ(grid.size(), upper.size());
      ASSERT_EQ(grid.pair_count(), static_cast<std::size_t>(slot));
      for (std::size_t i = 0; i < upper.size(); ++i) {
        const auto u = grid.upper(i);
        ASSERT_EQ(std::vector<int>(u.begin(), u.end()), upper[i])
            << count << " people, seed " << seed << ", person " << i;
        const auto l = grid.lower(i);
        ASSERT_EQ(l.size(), lower[i].size()) << count << " people, seed " << seed << ", person " << i;
        for (std::size_t k = 0; k < l.size(); ++k) {
          EXPECT_EQ(l[k].index, lower[i][k].index);
          EXPECT_EQ(l[k].slot, lower[i][k].slot);
        }
      }
      EXPECT_GT(slot, 0);
      pairs += static_cast<std::size_t>(slot);
      people += c.people.size();
      ++crowds;
    }
  }
  EXPECT_EQ(crowds, 32);
  EXPECT_GT(pairs, 2 * people);  // they do meet, several others each
}

TEST(CrowdNeighbours, ASmallCrowdListsEveryoneWithEveryone) {
  const RandomCrowd c = random_crowd(3, 12);
  CrowdNeighbours n;
  for (int step = 0; step < 2; ++step) {  // the second build keeps the lists
    n.build(c.people, c.speed_bounds, PedestrianModel{}, c.area);
    ASSERT_EQ(n.pair_count(), 12u * 11u / 2u);
    for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(listed(n, i).size(), 11u);
  }
}

TEST(CrowdNeighbours, ListsAreAscendingSymmetricAndShareOneSlotPerPair) {
  const RandomCrowd c = random_crowd(7, 200);
  CrowdNeighbours n;
  n.build(c.people, c.speed_bounds, PedestrianModel{}, c.area);
  std::vector<int> seen(n.pair_count(), 0);
  for (std::size_t i = 0; i < c.people.size(); ++i) {
    const std::vector<int> l = listed(n, i);
    EXPECT_TRUE(std::is_sorted(l.begin(), l.end()));
    EXPECT_TRUE(std::adjacent_find(l.begin(), l.end()) == l.end());
    for (std::size_t k = 0; k < n.upper(i).size(); ++k) {
      const auto j = static_cast<std::size_t>(n.upper(i)[k]);
      ASSERT_GT(j, i);
      const int slot = n.upper_slot(i) + static_cast<int>(k);
      ++seen[static_cast<std::size_t>(slot)];
      // j lists i below him, with the same slot.
      const auto lower = n.lower(j);
      const auto* it = std::find_if(lower.begin(), lower.end(),
                                    [&](const CrowdNeighbours::Lower& x) { return x.index == static_cast<int>(i); });
      ASSERT_NE(it, lower.end());
      EXPECT_EQ(it->slot, slot);
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
}

// The claim the crowd relies on: a pair the grid leaves out has every pair term exactly zero
// (no repulsion, no look-ahead, a headway factor of 1, no face-off) whichever way round.
TEST(CrowdNeighbours, EveryPairLeftOutHasNoTermAtAll) {
  const PedestrianModel m;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::size_t left_out = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const RandomCrowd c = random_crowd(100 + seed, 150, 0.5 * static_cast<double>(seed % 5));
    CrowdNeighbours n;
    n.build(c.people, c.speed_bounds, m, c.area);
    for (std::size_t i = 0; i < c.people.size(); ++i) {
      const std::vector<int> l = listed(n, i);
      for (std::size_t j = 0; j < c.people.size(); ++j) {
        if (j == i || std::binary_search(l.begin(), l.end(), static_cast<int>(j))) continue;
        ++left_out;
        const SocialAgent& a = c.people[i];
        const SocialAgent& b = c.people[j];
        const Vec2 r = a.position - b.position, u = a.velocity - b.velocity;
        const double r_ij = a.radius_m + b.radius_m;
        EXPECT_LT(repulsion_pair(r, r_ij, m.person_strength_mps2, m.person_range_m).distance_m, 0.0);
        EXPECT_LE(anticipation_pair(r, u, r_ij + m.person_passing_clearance_m, m).missing_m, 0.0);
        EXPECT_LE(anticipation_pair(Vec2(-r), Vec2(-u), r_ij + m.person_passing_clearance_m, m).missing_m, 0.0);
        // The headway at his largest desired speed, the way he walks and any other way.
        for (const Vec2& heading : {unit_or_zero(a.velocity), unit_from_angle(angle(rng)), unit_or_zero(Vec2(-r))})
          EXPECT_EQ(headway_factor(a, heading, c.speed_bounds[i], b, m), 1.0);
        EXPECT_GE((b.position - a.position).norm() - r_ij, m.face_off_range_m);
      }
    }
  }
  EXPECT_GT(left_out, 10000u);
}

// A plaza of walkers, standing people and route walkers, with a pillar.
Scenario crowded_plaza(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(1.0, 24.0), y(1.0, 19.0), speed(0.6, 1.5);
  Scenario s;
  s.name = "plaza";
  s.bounds = {{0.0, 0.0}, {25.0, 20.0}};
  s.robot_start.position = {2.0, 10.0};
  s.goal.position = {20.0, 10.0};
  s.partner.start = {0.8, 10.0};
  s.obstacles.push_back(CircleObstacle{{12.0, 6.0}, 0.4});
  for (int i = 0; i < count; ++i) {
    PersonSpec p;
    p.name = "p" + std::to_string(i);
    p.start = {x(rng), y(rng)};
    p.speed_mps = speed(rng);
    p.kind = i % 7 == 0 ? PersonKind::static_person : i % 5 == 0 ? PersonKind::route : PersonKind::free;
    if (p.kind == PersonKind::route) p.waypoints = {{x(rng), y(rng)}, {x(rng), y(rng)}};
    if (p.start.x() < 4.0 && std::abs(p.start.y() - 10.0) < 2.0) p.start.x() += 5.0;  // off the robot
    if ((p.start - Vec2(12.0, 6.0)).norm() < 1.0) p.start.y() += 2.0;                 // off the pillar
    s.people.push_back(p);
  }
  return s;
}

bool same_bits(const Vec2& a, const Vec2& b) { return std::memcmp(a.data(), b.data(), 2 * sizeof(double)) == 0; }

TEST(CrowdNeighbours, VelocitiesAndForcesWithTheGridAreBitIdenticalToAllPairs) {
  const double dt = EpisodeConfig{}.physics_step_s;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scenario s = crowded_plaza(seed, 60);
    World world(s);
    Crowd grid(s), all(s);
    all.set_neighbour_search(NeighbourSearch::all_pairs);
    Mt19937_64 rng_grid(seed), rng_all(seed);
    for (int step = 0; step < 300; ++step) {
      if (step % 50 == 0) {  // the terms one by one, too
        const std::vector<PersonForces> fg = grid.forces_now(world), fa = all.forces_now(world);
        for (std::size_t i = 0; i < fg.size(); ++i) {
          EXPECT_TRUE(same_bits(fg[i].goal, fa[i].goal) && same_bits(fg[i].people, fa[i].people) &&
                      same_bits(fg[i].anticipation, fa[i].anticipation) && same_bits(fg[i].robot, fa[i].robot) &&
                      same_bits(fg[i].walls, fa[i].walls))
              << "seed " << seed << " step " << step << " person " << i;
        }
      }
      const std::vector<Vec2> vg = grid.update(world, dt, rng_grid);
      const std::vector<Vec2> va = all.update(world, dt, rng_all);
      ASSERT_EQ(vg.size(), va.size());
      for (std::size_t i = 0; i < vg.size(); ++i)
        ASSERT_TRUE(same_bits(vg[i], va[i])) << "seed " << seed << " step " << step << " person " << i;
      for (int i = 0; i < world.person_count(); ++i) world.command_person(i, vg[static_cast<std::size_t>(i)]);
      world.command_robot(0.4, 0.1);  // the robot walks through them
      world.step(dt);
    }
  }
}

}  // namespace
}  // namespace sfgm
