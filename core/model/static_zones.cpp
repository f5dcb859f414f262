#include "core/model/static_zones.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/branchless.hpp"
#include "core/model/state.hpp"

namespace sfgm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Far above the rounding differences between the exact zone test (atan2 and wrap of the
// bearing, up to an ulp of the heading) and the bounds' (products in the robot's frame).
constexpr double kSlack = 1e-8;

// The zone of a hit from its approximate position, or "open" when the position's error could
// put it in another zone (near a sector border, a zone's reach, or the heading line).
struct ZoneGuess {
  int zone = -1;
  bool open = false;
};

class ZoneBounder {
 public:
  ZoneBounder(const StateGeometry& g, double tolerance_m, double farthest_m)
      : distance_error_m_(tolerance_m + kSlack),
        // A sector border at angle T: the hit is inside (|bearing| < T) when
        // forward sin T - |left| cos T > 0, a distance to the border's line: off by at most the
        // position's error and the exact test's angle rounding over the distance.
        border_error_m_(tolerance_m + kSlack * (1.0 + farthest_m)),
        squared_error_m2_((2.0 * farthest_m + distance_error_m_) * distance_error_m_) {
    for (std::size_t i = 0; i < 3; ++i) {
      const double t = std::array<double, 3>{g.front_half_rad, g.front_side_rad, g.side_rad}[i];
      sin_[i] = std::sin(t), cos_[i] = std::cos(t);
    }
    const std::array<double, 3> reach{g.static_front_m, g.static_front_side_m, g.static_side_m};
    for (std::size_t i = 0; i < 3; ++i) {
      // Squared reach less and plus the distance error: certainly within below, beyond above.
      low_[i] = std::max(0.0, reach[i] - distance_error_m_) * std::max(0.0, reach[i] - distance_error_m_);
      high_[i] = (reach[i] + distance_error_m_) * (reach[i] + distance_error_m_);
    }
  }

  // Bound of |exact r^2 - approximate r^2| for hits within `farthest_m`.
  double squared_error_m2() const { return squared_error_m2_; }

  // False only for hits certainly in no zone, without a branch: most hits near the robot (walls
  // beside it) are in none, and guess()'s branches on them are unpredictable. A hit can be in
  // a zone only within the side reach, within the front-side reach and not certainly beyond
  // the 60 deg border, or within the front reach and not certainly beyond the 20 deg border.
  bool may_be_in_zone(double f, double l, double d2) const {
    const double side = std::abs(l);
    const bool front_side = f * sin_[1] - side * cos_[1] >= -border_error_m_;
    const bool front = f * sin_[0] - side * cos_[0] >= -border_error_m_;
    return (as_bit(d2 < high_[2]) | (as_bit(d2 < high_[1]) & as_bit(front_side)) |
            (as_bit(d2 < high_[0]) & as_bit(front))) != 0;
  }

  ZoneGuess guess(double f, double l, double d2) const {
    ZoneGuess z;
    const double side = std::abs(l);
    // Sectors from the front outwards: the first border the hit is certainly inside decides,
    // one it is near leaves the zone open.
    for (std::size_t i = 0; i < 3; ++i) {
      const double inside = f * sin_[i] - side * cos_[i];
      if (inside < -border_error_m_) continue;
      if (inside <= border_error_m_) {
        z.open = true;
        return z;
      }
      const double low = low_[i], high = high_[i];
      if (d2 >= high) return z;  // beyond the sector's reach
      if (d2 > low || (i > 0 && side <= border_error_m_)) {
        z.open = true;  // at the reach, or on the heading line (left or right)
        return z;
      }
      z.zone = i == 0 ? 4 : i == 1 ? (l > 0 ? 1 : 2) : (l > 0 ? 0 : 3);
      return z;
    }
    return z;  // behind the side sectors
  }

 private:
  double distance_error_m_, border_error_m_, squared_error_m2_;
  std::array<double, 3> sin_{}, cos_{}, low_{}, high_{};
};

// The beams pass 2 of the exact loop would test, gathered in pass 1: every open hit, and for
// each zone the certain hits that may still be its closest (within the error of the least so
// far). A few at most; past kCapacity the caller runs the second pass over the beams instead.
class ZoneCandidates {
 public:
  explicit ZoneCandidates(double error2) : error2_(error2) {}
  void add_open(std::size_t k) { push(k, -1, 0.0); }
  // A certain hit in `zone` at approximate squared distance d2: it may be the zone's closest
  // unless it is farther, by more than the error, than another certain hit of the zone.
  void add_certain(std::size_t k, int zone, double d2) {
    double& u = upper_[static_cast<std::size_t>(zone)];
    if (d2 - error2_ > u) return;
    if (d2 + error2_ < u) {
      u = d2 + error2_;
      // Drop the zone's candidates the new hit rules out (kept in order).
      std::size_t kept = 0;
      for (std::size_t i = 0; i < count_; ++i)
        if (entries_[i].zone != zone || !(entries_[i].d2 - error2_ > u)) entries_[kept++] = entries_[i];
      count_ = kept;
    }
    push(k, zone, d2);
  }
  bool overflowed() const { return overflowed_; }
  const std::array<double, 5>& upper() const { return upper_; }
  template <class Visit>
  void for_each(Visit&& visit) const {
    for (std::size_t i = 0; i < count_; ++i) visit(entries_[i].beam);
  }

 private:
  static constexpr std::size_t kCapacity = 32;
  struct Entry {
    std::size_t beam;
    int zone;
    double d2;
  };
  void push(std::size_t k, int zone, double d2) {
    if (count_ == kCapacity) {
      overflowed_ = true;
      return;
    }
    entries_[count_++] = {k, zone, d2};
  }
  double error2_;
  std::array<double, 5> upper_{kInf, kInf, kInf, kInf, kInf};
  std::array<Entry, kCapacity> entries_{};
  std::size_t count_ = 0;
  bool overflowed_ = false;
};

}  // namespace

std::array<double, 5> static_zone_hits(const LrfScan& scan, const ScanHits& hits, const StateGeometry& g) {
  std::array<double, 5> closest{kInf, kInf, kInf, kInf, kInf};
  const Pose& robot = hits.robot();
  const Vec2& centre = robot.position;
  // A hit farther than the longest zone reach plus the sensor's offset cannot be in a zone.
  const double reach_m =
      std::max({g.static_front_m, g.static_front_side_m, g.static_side_m}) + (scan.sensor.position - centre).norm();
  auto tried = [&](std::size_t k) { return !(scan.ranges_m[k] > reach_m); };
  const ZoneBounder bounder(g, hits.tolerance_m(), reach_m + hits.tolerance_m());
  const double error2 = bounder.squared_error_m2();

  // Only hits nearer than the longest zone reach (and the error) can be in a zone.
  const double longest =
      std::max({g.static_front_m, g.static_front_side_m, g.static_side_m}) + hits.tolerance_m() + kSlack;
  const double longest2 = longest * longest;
  // The exact zone test of one hit, as the loop over every exact hit point makes it.
  auto exact = [&](std::size_t k) {
    const Vec2 rel = scan.hit_point(static_cast<int>(k)) - centre;
    const double r = rel.norm();
    const int zone = obstacle_zone(angle_of(rel) - robot.heading_rad, r, g, g.static_front_m, g.static_front_side_m,
                                   g.static_side_m);
    if (zone >= 0) closest[static_cast<std::size_t>(zone)] = std::min(closest[static_cast<std::size_t>(zone)], r);
  };

  // Pass 1: an upper bound of each zone's least squared distance, from the hits whose zone is
  // certain, and the hits pass 2 must test exactly.
  ZoneCandidates candidates(error2);
  bool any_open = false;
  auto add = [&](std::size_t k) {
    const double d2 = hits.distance2_m2(k);
    const ZoneGuess z = bounder.guess(hits.forward_m(k), hits.left_m(k), d2);
    any_open = any_open || z.open;
    if (z.open)
      candidates.add_open(k);
    else if (z.zone >= 0)
      candidates.add_certain(k, z.zone, d2);
  };
  auto maybe = [&](std::size_t k) {
    const double d2 = hits.distance2_m2(k);
    return (as_bit(tried(k)) & as_bit(d2 < longest2) &
            as_bit(bounder.may_be_in_zone(hits.forward_m(k), hits.left_m(k), d2))) != 0;
  };
  hits.for_each_near_kept(longest, maybe, add);
  const std::array<double, 5>& upper = candidates.upper();
  if (!candidates.overflowed()) {
    // The exact test for the open hits and for those that may be their zone's closest (in beam
    // order; each zone's least is the same in any order).
    candidates.for_each(exact);
    return closest;
  }
  double farthest_upper = -kInf;
  for (double u : upper)
    if (u < kInf) farthest_upper = std::max(farthest_upper, u);
  if (!any_open && farthest_upper == -kInf) return closest;
  // Pass 2 (too many candidates to keep): the exact zone test for the open hits and for those
  // that may be their zone's closest.
  const double pass2_limit2 = any_open ? longest2 : std::min(longest2, farthest_upper + error2);
  hits.for_each_near(std::sqrt(pass2_limit2) * (1.0 + 1e-9), [&](std::size_t k) {
    const double d2 = hits.distance2_m2(k);
    if (!tried(k) || d2 > pass2_limit2) return;
    const ZoneGuess z = bounder.guess(hits.forward_m(k), hits.left_m(k), d2);
    if (!z.open && (z.zone < 0 || d2 - error2 > upper[static_cast<std::size_t>(z.zone)])) return;
    exact(k);
  });
  return closest;
}

}  // namespace sfgm
