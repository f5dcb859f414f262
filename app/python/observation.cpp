#include "app/python/observation.hpp"

#include <algorithm>
#include <limits>

#include "core/model/constants.hpp"
#include "core/model/state.hpp"

namespace sfgm::py {
namespace {

std::int64_t zone_bits(const std::vector<int>& zones) {
  std::int64_t bits = 0;
  for (int z : zones) bits |= std::int64_t{1} << z;
  return bits;
}

}  // namespace

std::vector<ObsField> observation_fields(int beams, double max_range_m) {
  const double inf = std::numeric_limits<double>::infinity();
  return {{"state", ObsType::int64, 1, 0, kStateCount - 1},
          {"features", ObsType::int64, 12, -1, kStateCount - 1},
          {"lrf", ObsType::float32, beams, 0, max_range_m},
          {"partner", ObsType::float64, 4, -inf, inf},
          {"robot", ObsType::float64, 7, -inf, inf}};
}

void fill_observation(const Observation& o, const ObsBuffers& out) {
  auto* state = static_cast<std::int64_t*>(out.fields[0]);
  state[0] = o.state.index;
  auto* features = static_cast<std::int64_t*>(out.fields[1]);
  for (std::size_t i = 0; i < o.state.parts.size(); ++i) features[i] = o.state.parts[i];
  const StateFeatures& f = o.features;
  features[6] = f.partner_zone;
  features[7] = f.partner_movement;
  features[8] = f.partner_head;
  features[9] = f.robot_heading;
  features[10] = zone_bits(f.static_zones);
  features[11] = zone_bits(f.dynamic_zones);
  std::copy(o.scan.ranges_m.begin(), o.scan.ranges_m.end(), static_cast<float*>(out.fields[2]));
  auto* partner = static_cast<double*>(out.fields[3]);
  partner[0] = o.partner.rho_m;
  partner[1] = o.partner.alpha_rad;
  partner[2] = o.partner.beta_rad;
  partner[3] = o.partner.speed_mps;
  auto* robot = static_cast<double*>(out.fields[4]);
  const ForceInputs& in = o.force_inputs;
  robot[0] = in.robot.position.x();
  robot[1] = in.robot.position.y();
  robot[2] = in.robot.heading_rad;
  robot[3] = in.robot_velocity.x();
  robot[4] = in.robot_velocity.y();
  robot[5] = in.goal.x();
  robot[6] = in.goal.y();
}

}  // namespace sfgm::py
