#pragma once
// The obstacle hits of one scan in the world frame, cheaply and with a certified error bound,
// so that whoever looks for an extreme hit (the nearest one, the one reaching furthest into the
// interaction ellipse, the closest in each state zone) computes the exact LrfScan::hit_point -
// one sincos each - only for the few beams that can still win. The result is the one a loop
// over every exact hit point gives, bit for bit: a beam is skipped only when its bound proves
// it cannot change that loop's answer.
//
// The approximate point of a beam is the sensor position plus its range along a direction got
// by rotating an exactly computed direction (every kReseedBeams beams) by the beam step; its
// distance to the exact hit point stays below tolerance_m() (far above the rounding of either:
// about 1e-12 m for a 30 m range at headings of thousands of radians).
#include <cstddef>
#include <vector>

#include "core/base/vec2.hpp"
#include "core/sim/lrf.hpp"

namespace sfgm {

class ScanHits {
 public:
  // The obstacle beams of `scan`, reusing this object's buffers (no allocation once it has
  // held one scan of that size).
  void assign(const LrfScan& scan);

  std::size_t size() const { return beams_.size(); }
  int beam(std::size_t j) const { return beams_[j]; }
  // Within tolerance_m() of scan.hit_point(beam(j)).
  const Vec2& approx_point(std::size_t j) const { return points_[j]; }
  // 0 when the points are exact (a heading so large that rotation could not be bounded).
  double tolerance_m() const { return tolerance_m_; }

  static constexpr double kTolerance_m = 1e-7;
  static constexpr int kReseedBeams = 32;

 private:
  std::vector<int> beams_;
  std::vector<Vec2> points_;
  double tolerance_m_ = kTolerance_m;
};

}  // namespace sfgm
