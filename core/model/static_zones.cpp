#include "core/model/static_zones.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/state.hpp"

namespace sfgm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Far above the rounding differences between the exact zone test (atan2 and wrap of the
// bearing, up to an ulp of the heading) and the bounds' (cosine and sine from products).
constexpr double kSlack = 1e-8;

// The zone of a hit from its approximate point, or "open" when the point's error could put it
// in another zone (near a sector border, a reach, or the heading line between left and right).
struct ZoneGuess {
  int zone = -1;
  bool open = false;
  double distance_m = kInf;  // approximate distance from the robot's centre
};

class ZoneBounder {
 public:
  ZoneBounder(const Pose& robot, const StateGeometry& g, double tolerance_m)
      : robot_(robot.position),
        heading_(unit_from_angle(robot.heading_rad)),
        g_(g),
        tolerance_m_(tolerance_m),
        cos_front_(std::cos(g.front_half_rad)),
        cos_front_side_(std::cos(g.front_side_rad)),
        cos_side_(std::cos(g.side_rad)) {}

  double distance_error_m() const { return tolerance_m_ + kSlack; }

  ZoneGuess guess(const Vec2& approx_point) const {
    ZoneGuess z;
    const Vec2 d = approx_point - robot_;
    const double n = d.norm();
    z.distance_m = n;
    if (!(n > 1e-3 + 2.0 * tolerance_m_)) return open(z);
    // The bearing is off by at most asin(tolerance / exact distance); so is its cosine.
    const double bearing_error = tolerance_m_ / (n - tolerance_m_) + kSlack;
    const double cs = heading_.dot(d) / n, sn = (heading_.x() * d.y() - heading_.y() * d.x()) / n;
    auto near = [](double v, double border, double error) { return std::abs(v - border) <= error; };
    if (near(cs, cos_front_, bearing_error) || near(cs, cos_front_side_, bearing_error) ||
        near(cs, cos_side_, bearing_error))
      return open(z);
    auto within = [&](double reach_m) {
      if (near(n, reach_m, distance_error_m())) z.open = true;
      return n < reach_m;
    };
    if (cs > cos_front_) {
      z.zone = within(g_.static_front_m) ? 4 : -1;
    } else if (cs > cos_front_side_ || cs > cos_side_) {
      const bool front_side = cs > cos_front_side_;
      if (within(front_side ? g_.static_front_side_m : g_.static_side_m)) {
        if (near(sn, 0.0, bearing_error)) return open(z);
        z.zone = front_side ? (sn > 0 ? 1 : 2) : (sn > 0 ? 0 : 3);
      }
    }
    return z;
  }

 private:
  static ZoneGuess open(ZoneGuess z) {
    z.open = true;
    return z;
  }
  Vec2 robot_, heading_;
  const StateGeometry& g_;
  double tolerance_m_, cos_front_, cos_front_side_, cos_side_;
};

}  // namespace

std::array<double, 5> static_zone_hits(const LrfScan& scan, const ScanHits& hits, const Pose& robot,
                                       const StateGeometry& g) {
  std::array<double, 5> closest{kInf, kInf, kInf, kInf, kInf};
  const Vec2& centre = robot.position;
  // A hit farther than the longest zone reach plus the sensor's offset cannot be in a zone.
  const double reach_m =
      std::max({g.static_front_m, g.static_front_side_m, g.static_side_m}) + (scan.sensor.position - centre).norm();
  auto in_reach = [&](std::size_t j) { return !(scan.ranges_m[static_cast<std::size_t>(hits.beam(j))] > reach_m); };
  const ZoneBounder bounder(robot, g, hits.tolerance_m());

  // Pass 1: an upper bound of each zone's least distance from the hits whose zone is certain.
  std::array<double, 5> upper{kInf, kInf, kInf, kInf, kInf};
  for (std::size_t j = 0; j < hits.size(); ++j) {
    if (!in_reach(j)) continue;
    const ZoneGuess z = bounder.guess(hits.approx_point(j));
    if (!z.open && z.zone >= 0) {
      double& u = upper[static_cast<std::size_t>(z.zone)];
      u = std::min(u, z.distance_m + bounder.distance_error_m());
    }
  }
  // Pass 2: the exact zone test for the open hits and for those that may be their zone's closest.
  for (std::size_t j = 0; j < hits.size(); ++j) {
    if (!in_reach(j)) continue;
    const ZoneGuess z = bounder.guess(hits.approx_point(j));
    if (!z.open && (z.zone < 0 || z.distance_m - bounder.distance_error_m() > upper[static_cast<std::size_t>(z.zone)]))
      continue;
    const Vec2 rel = scan.hit_point(hits.beam(j)) - centre;
    const double r = rel.norm();
    const int zone = obstacle_zone(angle_of(rel) - robot.heading_rad, r, g, g.static_front_m, g.static_front_side_m,
                                   g.static_side_m);
    if (zone >= 0) closest[static_cast<std::size_t>(zone)] = std::min(closest[static_cast<std::size_t>(zone)], r);
  }
  return closest;
}

}  // namespace sfgm
