#pragma once
// The state of eq. (16)-(17) and Table I: six features coded as a mixed-radix index in
// [0, 43200). The zone geometry of Fig. 3 is defined in state.cpp and docs/MODEL.md.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/model/constants.hpp"
#include "core/model/forces.hpp"
#include "core/model/lrf.hpp"
#include "core/model/scan_hits.hpp"

namespace sfgm {

constexpr std::uint32_t kStateCount = 43200;

// Each feature's active segment; -1 means "no segment" (the zero code of eq. 16).
struct StateFeatures {
  int partner_zone = -1;           // p0..p3, x1 weights 1..4
  int partner_movement = -1;       // b0..b2, x2 weights 5, 10, 15
  int partner_head = -1;           // f0..f3, x3 weights 20..80
  int robot_heading = -1;          // h0..h2, x4 weights 0, 100, 200 (h0 codes as 0)
  std::vector<int> static_zones;   // subset of s0..s4 after mapping (Table I combos)
  std::vector<int> dynamic_zones;  // subset of d0..d4 after mapping
};

struct StateCode {
  std::uint32_t index = 0;               // x of eq. (17)
  std::array<std::uint32_t, 6> parts{};  // x1..x6
};

struct StateInputs {
  Pose robot;
  Vec2 goal;
  std::optional<PartnerObservation> partner;  // absent: partner not observed
  double partner_speed_mps = 0.0;
  const LrfScan* scan = nullptr;        // static obstacles come from the scan
  const ScanHits* hits = nullptr;       // the scan's obstacle hits seen from `robot`, if prepared
  std::vector<DynamicObstacle> people;  // dynamic obstacles, from the simulator
};

// Zone geometry of Fig. 3 (docs/LEARNING.md, "State"). Bearings are measured from the
// robot's heading (positive = left), ranges from the robot's centre.
struct StateGeometry {
  double partner_near_m = kComfortBandNear_m;        // p0 below, comfort band [near, far] around mu_rho
  double partner_far_m = kComfortBandFar_m;          // p2 above
  double partner_behind_rad = 90.0 * kPi / 180.0;    // p1: comfort band and |bearing| > this
  double partner_still_mps = 0.05;                   // movement b: none below this speed
  double movement_towards_rad = 45.0 * kPi / 180.0;  // b0 |alpha| < 45, b1 < 135, b2 beyond
  double movement_away_rad = 135.0 * kPi / 180.0;
  double head_at_robot_rad = 30.0 * kPi / 180.0;  // f0 |beta| < 30, f1/f2 < 90, f3 beyond
  double head_side_rad = 90.0 * kPi / 180.0;
  double heading_tolerance_rad = 15.0 * kPi / 180.0;  // h0 |goal - heading| <= 15 deg
  // Obstacle sectors: front |b| < 20 deg (s4/d4), front-left/right 20..60 (s1/s2, d1/d2),
  // left/right 60..120 (s0/s3, d0/d3).
  double front_half_rad = 20.0 * kPi / 180.0;
  double front_side_rad = 60.0 * kPi / 180.0;
  double side_rad = 120.0 * kPi / 180.0;
  double static_front_m = 1.8, static_front_side_m = 1.2, static_side_m = 0.8;
  double dynamic_front_m = 2.5, dynamic_front_side_m = 1.8, dynamic_side_m = 1.2;
};

StateFeatures classify_state(const StateInputs& in, const RobotConstants& c = {});
StateFeatures classify_state(const StateInputs& in, const RobotConstants& c, const StateGeometry& g);

// Obstacle zone of a point at bearing `bearing_rad` (from the heading) and range `range_m`
// from the robot centre: 0..4 for s0..s4 (d0..d4), -1 outside every zone. `ranges_m` are the
// (front, front-side, side) reaches.
int obstacle_zone(double bearing_rad, double range_m, const StateGeometry& g, double front_m, double front_side_m,
                  double side_m);

// Maps a set of active zones with their closest hits (range per zone, +inf when inactive)
// onto the Table I combination the state can hold: none, one zone, {1,4} or {2,4}. Ahead
// zones win over lateral ones; between two rivals the closer hit wins (ties: lower index).
std::vector<int> map_zone_combination(const std::array<double, 5>& closest_hit_m);

// The 12 codes x5/300 (x6/3600) can take, each with its unique zone set; codes 5, 6, 7 and
// 9 ({0,3}, {1,3}, {2,3}, {0,4}) are never produced by classify_state but decode cleanly.
const std::vector<int>& zone_set_of_code(int code);
int code_of_zone_set(const std::vector<int>& zones);  // -1 when not one of the 12 sets
StateCode encode_state(const StateFeatures& f);       // throws std::invalid_argument on a set
                                                      // that no Table I code holds
StateFeatures decode_state(std::uint32_t index);      // inverse of encode_state
StateCode state_code(std::uint32_t index);            // parts of an index

// Regions the reward of eq. (20) tests: s1, s2, s4, s1+s4, s2+s4 (likewise for d).
bool static_region_ahead(const StateFeatures& f);
bool dynamic_region_ahead(const StateFeatures& f);
bool partner_in_comfort_region(const StateFeatures& f);  // P = p1 or p3

}  // namespace sfgm
