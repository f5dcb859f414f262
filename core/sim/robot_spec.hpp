#pragma once
// The Pioneer 3-DX: footprint, mass and drive limits, in one place for the physics body,
// the drive, the motion guard, the scenario checks and the drawing. No Box2D here.
#include "core/base/vec2.hpp"
#include "core/model/constants.hpp"

namespace sfgm {

struct RobotSpec {
  double length_m = 0.455;
  double width_m = 0.381;
  double mass_kg = kRobotMass_kg;
  double max_forward_mps = 1.2;
  double max_turn_rps = 300.0 * kPi / 180.0;
};

}  // namespace sfgm
