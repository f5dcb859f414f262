#include "core/model/state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/model/static_zones.hpp"

namespace sfgm {
namespace {

// Table I segment identities w_i.
constexpr std::array<std::uint32_t, 4> kPartnerWeights = {1, 2, 3, 4};
constexpr std::array<std::uint32_t, 3> kMovementWeights = {5, 10, 15};
constexpr std::array<std::uint32_t, 4> kHeadWeights = {20, 40, 60, 80};
constexpr std::array<std::uint32_t, 3> kHeadingWeights = {0, 100, 200};
constexpr std::uint32_t kStaticUnit = 300;    // s0..s4 = 300, 600, 900, 1200, 2400
constexpr std::uint32_t kDynamicUnit = 3600;  // d0..d4 = 3600, ..., 28800
constexpr int kZoneCodeCount = 12;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Mixed radix of eq. (17): x1 < 5 <= x2 step 5 < 20 <= x3 step 20 < 100 <= x4 step 100 <
// 300 <= x5 step 300 < 3600 <= x6 step 3600 < 43200.
void check_segment(int value, int count, const char* what) {
  if (value < -1 || value >= count)
    throw std::invalid_argument(std::string("state feature ") + what + " out of range: " + std::to_string(value));
}

std::uint32_t zone_code(const std::vector<int>& zones, const char* what) {
  const int code = code_of_zone_set(zones);
  if (code < 0) throw std::invalid_argument(std::string(what) + " zones form no Table I combination (map them first)");
  return static_cast<std::uint32_t>(code);
}

}  // namespace

const std::vector<int>& zone_set_of_code(int code) {
  static const std::array<std::vector<int>, kZoneCodeCount> kSets = {
      {{}, {0}, {1}, {2}, {3}, {0, 3}, {1, 3}, {2, 3}, {4}, {0, 4}, {1, 4}, {2, 4}}};
  if (code < 0 || code >= kZoneCodeCount)
    throw std::out_of_range("obstacle zone code out of range: " + std::to_string(code));
  return kSets[static_cast<std::size_t>(code)];
}

int code_of_zone_set(const std::vector<int>& zones) {
  // map_zone_combination's sets come sorted: only others are copied to be sorted (no
  // allocation per state).
  if (!std::is_sorted(zones.begin(), zones.end())) {
    std::vector<int> sorted = zones;
    std::sort(sorted.begin(), sorted.end());
    return code_of_zone_set(sorted);
  }
  for (int code = 0; code < kZoneCodeCount; ++code)
    if (zone_set_of_code(code) == zones) return code;
  return -1;
}

int obstacle_zone(double bearing_rad, double range_m, const StateGeometry& g, double front_m, double front_side_m,
                  double side_m) {
  const double b = wrap_angle(bearing_rad);
  const double a = std::abs(b);
  if (a < g.front_half_rad) return range_m < front_m ? 4 : -1;
  if (a < g.front_side_rad) return range_m < front_side_m ? (b > 0 ? 1 : 2) : -1;
  if (a < g.side_rad) return range_m < side_m ? (b > 0 ? 0 : 3) : -1;
  return -1;
}

std::vector<int> map_zone_combination(const std::array<double, 5>& closest_hit_m) {
  auto active = [&](int z) { return closest_hit_m[static_cast<std::size_t>(z)] < kInf; };
  auto closer = [&](int a, int b) {
    if (active(a) && active(b))
      return closest_hit_m[static_cast<std::size_t>(b)] < closest_hit_m[static_cast<std::size_t>(a)] ? b : a;
    return active(a) ? a : b;
  };
  // Ahead zones (s4, then s1/s2) dominate the lateral ones (s0/s3).
  if (active(4)) {
    if (active(1) || active(2)) return {closer(1, 2), 4};
    return {4};
  }
  if (active(1) || active(2)) return {closer(1, 2)};
  if (active(0) || active(3)) return {closer(0, 3)};
  return {};
}

StateFeatures classify_state(const StateInputs& in, const RobotConstants& c) {
  return classify_state(in, c, StateGeometry{});
}

StateFeatures classify_state(const StateInputs& in, const RobotConstants& c, const StateGeometry& g) {
  (void)c;  // mu_rho (kPartnerComfort_m) sits in the middle of g's comfort band
  StateFeatures f;
  const Vec2& robot = in.robot.position;
  const double heading = in.robot.heading_rad;

  // x1..x3: the partner (Fig. 3a-c).
  if (in.partner) {
    const Vec2 to_partner = in.partner->position - robot;
    const double distance = to_partner.norm();
    const double bearing = wrap_angle(angle_of(to_partner) - heading);
    if (distance < g.partner_near_m)
      f.partner_zone = 0;
    else if (distance > g.partner_far_m)
      f.partner_zone = 2;
    else
      f.partner_zone = std::abs(bearing) > g.partner_behind_rad ? 1 : 3;

    const double to_robot = angle_of(robot - in.partner->position);
    if (in.partner_speed_mps >= g.partner_still_mps) {
      const double alpha = std::abs(wrap_angle(in.partner->movement_direction_rad - to_robot));
      f.partner_movement = alpha < g.movement_towards_rad ? 0 : alpha <= g.movement_away_rad ? 1 : 2;
    }
    const double beta = wrap_angle(in.partner->head_direction_rad - to_robot);
    if (std::abs(beta) < g.head_at_robot_rad)
      f.partner_head = 0;
    else if (std::abs(beta) > g.head_side_rad)
      f.partner_head = 3;
    else
      f.partner_head = beta > 0 ? 1 : 2;
  }

  // x4: robot heading vs goal direction (Fig. 3d).
  const double heading_error = wrap_angle(angle_of(in.goal - robot) - heading);
  if (std::abs(heading_error) <= g.heading_tolerance_rad)
    f.robot_heading = 0;
  else
    f.robot_heading = heading_error > 0 ? 1 : 2;

  // x5: static zones from the LRF beams that hit obstacles (Fig. 3e).
  std::array<double, 5> static_hits{kInf, kInf, kInf, kInf, kInf};
  if (in.scan) {
    const bool prepared = in.hits && in.hits->robot().position == in.robot.position &&
                          in.hits->robot().heading_rad == in.robot.heading_rad;
    ScanHits own;
    if (!prepared) own.assign(*in.scan, in.robot);
    static_hits = static_zone_hits(*in.scan, prepared ? *in.hits : own, g);
  }
  f.static_zones = map_zone_combination(static_hits);

  // x6: dynamic zones from the people (simulator-given, Fig. 3f), surface distance.
  std::array<double, 5> dynamic_hits{kInf, kInf, kInf, kInf, kInf};
  // At or beyond every zone's reach a person is in none, whatever his bearing: its atan2 is
  // skipped (most of a crowd is that far).
  const double dynamic_reach_m = std::max({g.dynamic_front_m, g.dynamic_front_side_m, g.dynamic_side_m});
  for (const DynamicObstacle& person : in.people) {
    const Vec2 rel = person.position - robot;
    const double r = std::max(0.0, rel.norm() - person.radius_m);
    if (r >= dynamic_reach_m) continue;
    const int z =
        obstacle_zone(angle_of(rel) - heading, r, g, g.dynamic_front_m, g.dynamic_front_side_m, g.dynamic_side_m);
    if (z >= 0) dynamic_hits[static_cast<std::size_t>(z)] = std::min(dynamic_hits[static_cast<std::size_t>(z)], r);
  }
  f.dynamic_zones = map_zone_combination(dynamic_hits);
  return f;
}

StateCode encode_state(const StateFeatures& f) {
  check_segment(f.partner_zone, 4, "partner_zone");
  check_segment(f.partner_movement, 3, "partner_movement");
  check_segment(f.partner_head, 4, "partner_head");
  check_segment(f.robot_heading, 3, "robot_heading");
  auto weight = [](auto& weights, int segment) -> std::uint32_t {
    return segment < 0 ? 0u : weights[static_cast<std::size_t>(segment)];
  };
  StateCode s;
  s.parts[0] = weight(kPartnerWeights, f.partner_zone);               // eq. (16) x1
  s.parts[1] = weight(kMovementWeights, f.partner_movement);          // x2
  s.parts[2] = weight(kHeadWeights, f.partner_head);                  // x3
  s.parts[3] = weight(kHeadingWeights, f.robot_heading);              // x4
  s.parts[4] = kStaticUnit * zone_code(f.static_zones, "static");     // x5
  s.parts[5] = kDynamicUnit * zone_code(f.dynamic_zones, "dynamic");  // x6
  s.index = 0;
  for (std::uint32_t part : s.parts) s.index += part;  // eq. (17)
  return s;
}

StateCode state_code(std::uint32_t index) {
  if (index >= kStateCount) throw std::out_of_range("state index " + std::to_string(index) + " >= 43200");
  StateCode s;
  s.index = index;
  s.parts[5] = index / kDynamicUnit * kDynamicUnit;
  index -= s.parts[5];
  s.parts[4] = index / kStaticUnit * kStaticUnit;
  index -= s.parts[4];
  s.parts[3] = index / 100 * 100;
  index -= s.parts[3];
  s.parts[2] = index / 20 * 20;
  index -= s.parts[2];
  s.parts[1] = index / 5 * 5;
  s.parts[0] = index - s.parts[1];
  return s;
}

StateFeatures decode_state(std::uint32_t index) {
  const StateCode s = state_code(index);
  StateFeatures f;
  f.partner_zone = static_cast<int>(s.parts[0]) - 1;
  f.partner_movement = static_cast<int>(s.parts[1] / 5) - 1;
  f.partner_head = static_cast<int>(s.parts[2] / 20) - 1;
  f.robot_heading = static_cast<int>(s.parts[3] / 100);  // h0 and "none" share code 0
  f.static_zones = zone_set_of_code(static_cast<int>(s.parts[4] / kStaticUnit));
  f.dynamic_zones = zone_set_of_code(static_cast<int>(s.parts[5] / kDynamicUnit));
  return f;
}

namespace {
// S (or D) in {z1, z2, z4, z1+z4, z2+z4}: a non-empty set of ahead zones only.
bool region_ahead(const std::vector<int>& zones) {
  if (zones.empty()) return false;
  return std::all_of(zones.begin(), zones.end(), [](int z) { return z == 1 || z == 2 || z == 4; });
}
}  // namespace

bool static_region_ahead(const StateFeatures& f) { return region_ahead(f.static_zones); }
bool dynamic_region_ahead(const StateFeatures& f) { return region_ahead(f.dynamic_zones); }
bool partner_in_comfort_region(const StateFeatures& f) { return f.partner_zone == 1 || f.partner_zone == 3; }

}  // namespace sfgm
