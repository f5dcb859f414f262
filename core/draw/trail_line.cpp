#include "core/draw/trail_line.hpp"

#include <algorithm>
#include <cmath>

namespace sfgm {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

// The directions within asin(tolerance / |d|) of d: those whose ray from the anchor passes
// within the tolerance of the point at d.
void TrailLine::open(const Vec2& d) {
  const double norm = d.norm();
  const double s = tolerance_m_ / norm, c = std::sqrt(std::max(0.0, 1.0 - s * s));
  lo_ = Vec2(d.x() * c + d.y() * s, -d.x() * s + d.y() * c);
  hi_ = Vec2(d.x() * c - d.y() * s, d.x() * s + d.y() * c);
  reach_m_ = norm;
}

// The segment may end at d when d's direction is in the cone and no point kept since lies
// beyond d by more than the tolerance (the walker turned back on itself).
bool TrailLine::fits(const Vec2& d, double norm) const {
  return cross(lo_, d) >= 0.0 && cross(d, hi_) >= 0.0 && norm >= reach_m_ - tolerance_m_;
}

void TrailLine::narrow(const Vec2& d, double norm) {
  const double s = tolerance_m_ / norm, c = std::sqrt(std::max(0.0, 1.0 - s * s));
  const Vec2 lo(d.x() * c + d.y() * s, -d.x() * s + d.y() * c);
  const Vec2 hi(d.x() * c - d.y() * s, d.x() * s + d.y() * c);
  if (cross(lo_, lo) > 0.0) lo_ = lo;
  if (cross(hi, hi_) > 0.0) hi_ = hi;
  reach_m_ = std::max(reach_m_, norm);
}

bool TrailLine::add(const Vec2& p, bool last, TrailSegment& done) {
  if (!started_) {
    started_ = true;
    kept_ = anchor_ = p;
    return false;
  }
  if (!last && (p - kept_).squaredNorm() < min_step_m_ * min_step_m_) return false;
  kept_ = p;
  const Vec2 d = p - anchor_;
  const double norm = d.norm();
  if (norm <= tolerance_m_) return false;  // within the tolerance of the anchor: any segment fits it
  if (!open_) {
    open(d);
    open_ = true;
    end_ = p;
    return false;
  }
  if (fits(d, norm)) {
    narrow(d, norm);
    end_ = p;
    return false;
  }
  done = {anchor_, end_};
  anchor_ = end_;
  const Vec2 rest = p - anchor_;
  open_ = rest.norm() > tolerance_m_;
  if (open_) {
    open(rest);
    end_ = p;
  }
  return true;
}

bool TrailLine::finish(TrailSegment& done) const {
  if (!open_) return false;
  done = {anchor_, end_};
  return true;
}

}  // namespace sfgm
