#pragma once
// The beams of one scan seen from the robot's centre, cheaply and with a certified error bound,
// so that whoever looks for an extreme obstacle hit (the nearest one, the one reaching furthest
// into the interaction ellipse, the closest in each state zone, those near the footprint)
// computes the exact LrfScan::hit_point - one sincos each - only for the few beams that can
// still matter. The results are the ones a loop over every exact hit point gives, bit for bit:
// a beam is skipped only when its bound proves it cannot change that loop's answer.
//
// A beam's approximate hit is the sensor's offset from the robot plus the range along the
// beam's direction, both in the robot's frame (forward, left), the directions from a table
// made once per beam layout: no trigonometry per beam. It stays within tolerance_m() of the
// exact hit point's offset from the robot, turned into the robot's frame; the difference is
// rounding, about 1e-12 m for a 30 m range at headings of thousands of radians.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "core/base/branchless.hpp"
#include "core/base/vec2.hpp"
#include "core/model/lrf.hpp"

namespace sfgm {

class ScanHits {
 public:
  // The beams of `scan` seen from `robot` (the pose the scan was taken from), reusing this
  // object's buffers: no allocation once it has held one scan of that size. The obstacle hits
  // within `near_m` of the robot's centre are also listed, for for_each_near().
  void assign(const LrfScan& scan, const Pose& robot, double near_m = kNear_m);

  const Pose& robot() const { return robot_; }
  std::size_t size() const { return forward_.size(); }
  bool obstacle(std::size_t k) const { return kinds_[k] == HitKind::obstacle; }
  // Beam k's hit in the robot's frame: ahead of the centre and to its left (metres).
  double forward_m(std::size_t k) const { return forward_[k]; }
  double left_m(std::size_t k) const { return left_[k]; }
  double distance2_m2(std::size_t k) const { return forward_[k] * forward_[k] + left_[k] * left_[k]; }
  // Calls visit(k), in beam order, for every obstacle beam k whose approximate hit is within
  // `radius_m` of the robot's centre (callers add the tolerance to be sure of the exact hits).
  template <class Visit>
  void for_each_near(double radius_m, Visit&& visit) const {
    const double r2 = radius_m * radius_m;
    if (radius_m <= near_m_) {
      for (std::size_t j = 0; j < near_count_; ++j) {
        const std::size_t k = static_cast<std::size_t>(near_[j]);
        if (distance2_m2(k) <= r2) visit(k);
      }
    } else {
      for (std::size_t k = 0; k < size(); ++k)
        if (obstacle(k) && distance2_m2(k) <= r2) visit(k);
    }
  }
  // for_each_near() for the beams that `keep(k)` also holds for: keep is evaluated on every
  // beam within the radius and its result is not branched on (callers' filters reject most
  // near hits, unpredictably); the kept beams are listed in chunks and visited in beam order.
  template <class Keep, class Visit>
  void for_each_near_kept(double radius_m, Keep&& keep, Visit&& visit) const {
    const double r2 = radius_m * radius_m;
    const bool listed = radius_m <= near_m_;
    const std::size_t total = listed ? near_count_ : size();
    std::array<std::size_t, 64> chunk{};
    for (std::size_t start = 0; start < total; start += chunk.size()) {
      const std::size_t end = std::min(total, start + chunk.size());
      std::size_t kept = 0;
      for (std::size_t j = start; j < end; ++j) {
        const std::size_t k = listed ? static_cast<std::size_t>(near_[j]) : j;
        chunk[kept] = k;
        kept += (as_bit(listed) | as_bit(obstacle(k))) & as_bit(distance2_m2(k) <= r2) & as_bit(keep(k));
      }
      for (std::size_t i = 0; i < kept; ++i) visit(chunk[i]);
    }
  }
  // The least approximate squared distance of an obstacle hit (+inf without one).
  double least_distance2_m2() const { return least_distance2_m2_; }

  // 0 when the hits are exact (a heading so large that its rounding could not be bounded).
  double tolerance_m() const { return tolerance_m_; }

  static constexpr double kTolerance_m = 1e-7;
  // Beyond the interaction ellipse's major semi-axis and the state's zones (1.8 m each).
  static constexpr double kNear_m = 2.0;

 private:
  void list_near();

  Pose robot_;
  std::vector<HitKind> kinds_;
  std::vector<double> forward_, left_;
  // The near beams are near_[0, near_count_): the buffer keeps its size, so no assign()
  // value-initialises it again.
  std::vector<int> near_;
  std::size_t near_count_ = 0;
  double near_m_ = kNear_m, least_distance2_m2_ = 0.0;
  double tolerance_m_ = kTolerance_m;
  // Beam directions relative to the heading, for the layout they were made for.
  std::vector<double> beam_cos_, beam_sin_;
  double table_fov_rad_ = -1.0;
};

}  // namespace sfgm
