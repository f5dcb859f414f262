#pragma once
// Other people: the Helbing-Molnar social force model (goal attraction, repulsion from
// other people, walls and the robot) with kinds static, route and free. People also
// anticipate collisions (a time-to-closest-approach look-ahead), so they step aside for
// the robot and for each other instead of walking into them (docs/MODEL.md, "People").
#include <random>
#include <vector>

#include "core/base/mt19937_64.hpp"
#include "core/base/scenario.hpp"
#include "core/sim/agents.hpp"

namespace sfgm {

class World;

struct PedestrianModel {
  double relaxation_time_s = 0.5;
  double person_strength_mps2 = 2.1;  // A, per unit mass
  double person_range_m = 0.3;        // B
  double person_anisotropy = 0.35;    // lambda of the pedestrians
  // Walls: Helbing, Farkas & Vicsek 2000 (A = 2000 N, B = 0.08 m for 80 kg). The longer
  // 0.2 m range held anyone slower than 0.88 m/s before a 1 m door (docs/MODEL.md).
  double wall_strength_mps2 = 25.0;
  double wall_range_m = 0.08;
  double robot_strength_mps2 = 6.0;  // people give the robot a wider berth
  double robot_range_m = 0.5;
  double max_speed_factor = 1.3;  // |v| <= factor * preferred speed
  double waypoint_tolerance_m = 0.3;

  // Collision anticipation (look-ahead to the moment of closest approach).
  double anticipation_horizon_s = 4.0;      // conflicts further ahead are ignored
  double anticipation_gain = 4.0;           // a = gain * missing clearance / t^2
  double anticipation_max_mps2 = 3.0;       // cap of that lateral acceleration
  double person_passing_clearance_m = 0.3;  // wanted gap beyond the radii: people
  double robot_passing_clearance_m = 0.6;   // and the robot (the wider berth)
  double wall_cutoff_m = 2.0;               // walls further than this are ignored
  // Someone standing on the walking line ahead: the desired speed drops to keep a time gap
  // (v0 * clamp(gap / (v0 T), floor, 1)), so nobody pushes into the back of another.
  double headway_time_s = 1.0;
  double headway_floor = 0.25;         // never below this share, so stand-offs still resolve
  double headway_lane_margin_m = 0.1;  // "on the line": lateral offset < r_ij + margin

  // Free-moving people.
  double free_goal_margin_m = 0.5;     // from the scenario bounds
  double free_goal_clearance_m = 0.4;  // from obstacles, beyond the person's radius
  double free_goal_min_distance_m = 1.0;
  double free_goal_slack_s = 5.0;   // timeout = 2 * distance / speed + slack
  double stuck_time_s = 3.0;        // this long below 20 % of the speed: new goal
  double arrival_distance_m = 0.5;  // final goals: slow down within this distance

  // Face-offs in doors and corridors (docs/MODEL.md, "People give way"). A walker held below
  // 20 % of his speed this long by an oncoming agent on his walking line gives way: he backs
  // off to his right for the yield time at a share of his speed.
  double face_off_time_s = 1.5;
  double face_off_range_m = 1.0;        // edge-to-edge distance of the oncoming agent
  double face_off_lane_margin_m = 0.3;  // "on the line": lateral offset < r_ij + margin
  double face_off_opposed_cos = -0.5;   // oncoming: its way and mine differ by > 120 deg
  double yield_time_s = 2.5;
  double yield_speed_share = 0.5;
  double step_aside_m = 0.8;  // a walker standing at the end of his route steps this far aside
};

// A moving disc as the social force terms see it.
struct SocialAgent {
  Vec2 position{0, 0};
  Vec2 velocity{0, 0};
  double radius_m = 0.25;
};

// Social force terms per unit mass (m/s^2), shared by the crowd and the partner.
// Repulsion A exp((r_ij - d_ij)/B) n_ij (lambda + (1 - lambda)(1 + cos phi)/2), with phi the
// angle between `heading` (unit, or zero for isotropic) and the direction to `other`.
Vec2 agent_repulsion(const SocialAgent& self, const Vec2& heading, const SocialAgent& other, double strength_mps2,
                     double range_m, double lambda);
// Look-ahead: if self and other keep their velocities and come closer than their radii plus
// `clearance_m` within the horizon, push self sideways (away from other's predicted
// position, to the right when exactly head-on) by gain * missing / t^2, capped.
Vec2 collision_anticipation(const SocialAgent& self, const Vec2& heading, const SocialAgent& other, double clearance_m,
                            const PedestrianModel& model);

// The static obstacles as the wall term sees them: segments of every outline (a shared
// corner belongs to one segment only, so it pushes once; the far faces of a solid shape do
// not push through it) and exact circles. Built once.
struct WallGeometry {
  struct Segment {
    Vec2 a{0, 0}, b{0, 0};
    bool skip_a = false;  // a is the previous segment's b
    bool skip_b = false;  // b is the first segment's a (closing edge)
    Vec2 outward{0, 0};   // solid outlines: faces push only to their outer side; zero for walls
  };
  std::vector<Segment> segments;
  std::vector<CircleObstacle> circles;
};
WallGeometry wall_geometry(const Scenario& scenario);
// Sum over the wall segments and circles within the cutoff of W exp((r_i - d_iW)/B_W) n_iW,
// each from its nearest point (so both sides of a corridor act).
Vec2 wall_repulsion(const WallGeometry& walls, const Vec2& position, double radius_m, const PedestrianModel& model);
Vec2 wall_repulsion(const Scenario& scenario, const Vec2& position, double radius_m, const PedestrianModel& model);
// The share of the desired speed left by `other` standing on self's walking line (1 if not).
double headway_factor(const SocialAgent& self, const Vec2& heading, double v0_mps, const SocialAgent& other,
                      const PedestrianModel& model);

class Crowd {
 public:
  Crowd(const Scenario& scenario, PedestrianModel model = {});

  // Two-phase update: every person's new velocity from the old state, then World applies
  // them; so the order of people never matters.
  std::vector<Vec2> update(const World& world, double dt_s, Mt19937_64& rng);

  Vec2 current_goal(int person) const;
  int waypoint_index(int person) const;  // route kind: next waypoint
  // Route persons with leave_at_end who reached their last waypoint: the episode removes them
  // from the world (World::remove_person).
  bool has_left(int person) const { return states_.at(static_cast<std::size_t>(person)).left; }
  // Every person's social-force terms at the world's present state (with the goals now in
  // force), as update() would sum them; zero for those who stand, wait or have left.
  std::vector<PersonForces> forces_now(const World& world) const;
  const PedestrianModel& model() const { return model_; }

 private:
  struct PersonState {
    Vec2 goal{0, 0};
    Vec2 velocity{0, 0};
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
  };
  // Who is facing whom: every agent's position, disc and the way it wants to go.
  struct Intent {
    SocialAgent agent;
    Vec2 direction{0, 0};  // unit, zero if it wants to go nowhere
    int rank = 0;          // the lower rank has the right of way
  };
  std::vector<Intent> intents(const World& world) const;
  void resolve_face_offs(const World& world, double dt_s);
  bool walking_to_goal(int index) const;
  Vec2 draw_free_goal(const World& world, const PersonSpec& spec, const Vec2& position, Mt19937_64& rng) const;
  void advance_goal(int index, const World& world, const Vec2& position, double dt_s, Mt19937_64& rng);
  void set_free_goal(int index, const World& world, const Vec2& position, Mt19937_64& rng);
  // Everyone as the social terms see them at one moment.
  struct Snapshot {
    std::vector<SocialAgent> people;
    SocialAgent robot, partner;
  };
  static void take_snapshot(const World& world, Snapshot& now);
  bool moves_now(int index, double time_s) const;
  // The sum update() applies; with `terms`, each term also on its own (the sum is unchanged).
  Vec2 social_acceleration(int index, const Snapshot& now, PersonForces* terms = nullptr) const;
  std::vector<PersonSpec> people_;  // a copy: the crowd never dangles on a moved scenario
  WallGeometry walls_;
  // This step's snapshot of everyone, taken before any velocity is computed.
  Snapshot now_;
  PedestrianModel model_;
  std::vector<PersonState> states_;
  bool initialised_ = false;
};

}  // namespace sfgm
