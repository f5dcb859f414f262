#pragma once
// The observation of sfgm.GuideEnv as flat numbers, written into caller-owned buffers (one
// episode's arrays, or one row of VectorEnv's batched arrays) without Python, so batched
// episodes fill them from their own threads.
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/episode.hpp"

namespace sfgm::py {

// One entry of the observation dict: its name, its element type and its length per episode.
enum class ObsType : std::uint8_t { int64, float32, float64 };
struct ObsField {
  std::string name;
  ObsType type;
  int length;
  double low, high;  // bounds of every element (the Box space)
};
// The fields, in dict order, for an LRF of `beams` beams reaching `max_range_m`:
//   state     x of eq. (17), Table I
//   features  x1..x6 of eq. (16), then the partner zone, movement and head and the robot heading
//             (segment index, -1 none), the static and dynamic zones (bit k: s_k / d_k active)
//   lrf       the ranges, m
//   partner   rho m, alpha rad, beta rad (eq. 8-13), partner speed m/s
//   robot     x m, y m, heading rad, vx m/s, vy m/s, and the goal's x m, y m
std::vector<ObsField> observation_fields(int beams, double max_range_m);

// Where each field's numbers go, in observation_fields order.
struct ObsBuffers {
  std::vector<void*> fields;
};
void fill_observation(const Observation& o, const ObsBuffers& out);

}  // namespace sfgm::py
