#pragma once
// Other people: the Helbing-Molnar social force model (goal attraction, repulsion from
// other people, walls and the robot) with kinds static, route and free. People also
// anticipate collisions (a time-to-closest-approach look-ahead), so they step aside for
// the robot and for each other instead of walking into them (docs/MODEL.md, "People").
#include <limits>
#include <random>
#include <vector>

#include "core/base/mt19937_64.hpp"
#include "core/base/scenario.hpp"
#include "core/sim/agents.hpp"
#include "core/sim/crowd_neighbours.hpp"
#include "core/sim/pedestrian_model.hpp"
#include "core/sim/social_terms.hpp"
#include "core/sim/wall_geometry.hpp"

namespace sfgm {

class World;

class Crowd {
 public:
  Crowd(const Scenario& scenario, PedestrianModel model = {});

  // Once per decision (period_s): the goals, the face-offs and the pair terms among people
  // (repulsion, look-ahead, headway gap), from one snapshot of the world, so the order of
  // people never matters (docs/MODEL.md, "People", the crowd's two rates).
  void begin_decision(const World& world, double period_s, Mt19937_64& rng);
  // Every physics sub-step of dt_s: each moving person's new velocity, from his own terms at
  // the world's present state (goal, robot, partner, walls) and the decision's pair terms.
  // The returned velocities are the crowd's own buffer, valid until the next call.
  const std::vector<Vec2>& substep(const World& world, double dt_s);
  // A decision of one sub-step: begin_decision then substep, both of dt_s.
  const std::vector<Vec2>& update(const World& world, double dt_s, Mt19937_64& rng) {
    begin_decision(world, dt_s, rng);
    return substep(world, dt_s);
  }

  int size() const { return static_cast<int>(states_.size()); }  // the world's first people
  Vec2 current_goal(int person) const;
  int waypoint_index(int person) const;  // route kind: next waypoint
  // Route persons with leave_at_end who reached their last waypoint: the episode removes them
  // from the world (World::remove_person).
  bool has_left(int person) const { return states_.at(static_cast<std::size_t>(person)).left; }
  // Every person's social-force terms at the world's present state (with the goals now in
  // force), as update() would sum them; zero for those who stand, wait or have left.
  std::vector<PersonForces> forces_now(const World& world) const;
  const PedestrianModel& model() const { return model_; }
  // When the route person first reached his last waypoint (the end of his route, or of his
  // first lap on a loop); +infinity until then and for everyone else. ped_extra_time_s
  // compares it with the same seed's rerun without the robot and the partner.
  double route_end_time_s(int person) const { return states_.at(static_cast<std::size_t>(person)).route_end_s; }
  // Activations of the give-way and step-aside rules (resolve_face_offs) whose cause was the
  // robot or the partner; the give_ways measure. Counting changes nothing in the motion.
  int give_ways_to_guide() const { return give_ways_to_guide_; }
  // How each person finds the others his pair terms act on (the trajectories are the same
  // either way; all_pairs is the slow reference the tests compare with).
  void set_neighbour_search(NeighbourSearch search) { search_ = search; }

 private:
  struct PersonState {
    Vec2 goal{0, 0};
    int next_waypoint = 0;
    bool route_finished = false;
    bool left = false;  // left the scene at the end of its route
    double time_towards_goal_s = 0.0;
    double goal_timeout_s = 0.0;  // free kind: give up on the goal after this
    double slow_time_s = 0.0;     // free kind: time spent nearly stuck
    double stalled_s = 0.0;       // walking, held below 20 % of the speed this long
    double yield_left_s = 0.0;    // giving way: backing off along yield_direction
    Vec2 yield_direction{0, 0};
    double blocking_s = 0.0;  // standing at the route's end in someone's way this long
    double route_end_s = std::numeric_limits<double>::infinity();
  };
  // Who is facing whom: every agent's position, disc and the way it wants to go.
  struct Intent {
    SocialAgent agent;
    Vec2 direction{0, 0};  // unit, zero if it wants to go nowhere
    int rank = 0;          // the lower rank has the right of way
    bool guided = false;   // the robot or its partner (impassive walkers ignore them)
    bool present = true;   // false for one who has left the scene
  };
  void fill_intents(const World& world, std::vector<Intent>& all) const;
  void resolve_face_offs(const World& world, double dt_s);
  bool walking_to_goal(int index) const;
  Vec2 draw_free_goal(const World& world, const PersonSpec& spec, const Vec2& position, Mt19937_64& rng) const;
  void advance_goal(int index, const World& world, const Vec2& position, double dt_s, Mt19937_64& rng);
  void set_free_goal(int index, const World& world, const Vec2& position, Mt19937_64& rng);
  // Everyone as the social terms see them at one moment.
  struct Snapshot {
    double time_s = 0.0;
    std::vector<SocialAgent> people;
    std::vector<char> moving;  // moves_now(i, time_s)
    SocialAgent robot, partner;
    CrowdNeighbours near;  // who may act on whom (crowd_neighbours.hpp)
  };
  void take_snapshot(const World& world, Snapshot& now) const;
  bool moves_now(int index, double time_s) const;
  // What two people share of their terms (social_terms.hpp).
  struct PairTerms {
    RepulsionPair repulsion;
    AnticipationPair anticipation;
  };
  // A person's part of one decision's pair terms: his goal direction and speed, the heading his
  // anisotropy looks along, the smallest headway gap among people, and the pushes of people.
  struct PairPart {
    Vec2 e{0, 0};
    double v0 = 0.0;
    Vec2 heading{0, 0};
    double gap_m = std::numeric_limits<double>::infinity();
    Vec2 people{0, 0}, anticipation{0, 0};
  };
  // `pairs` (now.near.pair_count() long) carries each pair's terms from the first of two moving
  // people to the second: the callers go through the moving people in order.
  PairPart pair_part(std::size_t index, const Snapshot& now, std::vector<PairTerms>& pairs) const;
  // The acceleration from the pair part and the own terms of `self` now; with kTerms, each
  // term also on its own into `terms` (the sum is unchanged).
  template <bool kTerms>
  Vec2 own_part(std::size_t index, const PairPart& part, const SocialAgent& self, const SocialAgent& robot,
                const SocialAgent& partner, PersonForces& terms) const;
  std::vector<PersonSpec> people_;  // a copy: the crowd never dangles on a moved scenario
  WallGeometry walls_;
  Bounds area_;                          // where the neighbour grid lies
  std::vector<double> speed_bound_mps_;  // each person's largest desired speed
  NeighbourSearch search_ = NeighbourSearch::grid;
  // This step's snapshot of everyone, taken before any velocity is computed.
  Snapshot now_;
  PedestrianModel model_;
  std::vector<PersonState> states_;
  std::vector<Intent> intents_;  // this step's, kept so no step allocates
  std::vector<Vec2> velocities_;
  std::vector<PairTerms> pairs_;      // this decision's, kept so no decision allocates
  std::vector<PairPart> pair_parts_;  // this decision's, by person
  bool initialised_ = false;
  int give_ways_to_guide_ = 0;
};

}  // namespace sfgm
