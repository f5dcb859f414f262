#pragma once
// The constants of the pedestrian model (core/sim/pedestrians.hpp, docs/MODEL.md "People"):
// the social force terms, collision anticipation, headway, free goals and face-offs.

namespace sfgm {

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

}  // namespace sfgm
