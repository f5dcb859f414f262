#include "core/sim/lrf_scan.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/sim/world.hpp"

namespace sfgm {
namespace {

// Beams added on each side of a shape's angular interval: the interval is computed in double
// from the shape's float geometry with an approximate atan2 (within 1e-5 rad, 0.3 % of a
// beam), the beams are rotated in double and rounded to float, so the true interval can
// differ from it by far less than one beam (0.35 deg for a URG-04LX). The interval only
// chooses the beams a shape is intersected with, so it needs no more precision than that.
constexpr int kMarginBeams = 2;
// A shape farther than the range by more than this cannot be hit by a beam of that length.
constexpr double kRangeSlack_m = 0.01;

// A beam whose closest hit so far is nearer than `nearest_m` (less a slack far above the
// float error of a fraction) cannot be improved by a shape that far away: skipped, exactly.
float occluded_below(double nearest_m, double max_range_m) {
  return static_cast<float>((nearest_m - 1e-3) / max_range_m);
}

bool is_identity(const b2Transform& xf) { return xf.p.x == 0.0f && xf.p.y == 0.0f && xf.q.s == 0.0f && xf.q.c == 1.0f; }

// Distances decide only what is skipped, with slacks far above a root's rounding: a plain
// root rather than hypot (several times its cost).
double distance_to_segment(double px, double py, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((px - ax) * ex + (py - ay) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = px - (ax + t * ex), dy = py - (ay + t * ey);
  return std::sqrt(dx * dx + dy * dy);
}

// atan2(y, x) within 1e-5 rad (Abramowitz and Stegun 4.4.49 on [0, 1], then the octant), for
// the angular intervals of the shapes: a few multiplications instead of a library call.
double approximate_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y), big = std::max(ax, ay);
  if (big == 0.0) return 0.0;
  const double t = std::min(ax, ay) / big, t2 = t * t;
  double a = t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
  if (ay > ax) a = 0.5 * kPi - a;
  if (x < 0.0) a = kPi - a;
  return y < 0.0 ? -a : a;
}

}  // namespace

namespace lrf_detail {

void beam_fan(const AgentState& r, const LrfModel& model, LrfScan& out, float& p1x, float& p1y, std::vector<float>& p2x,
              std::vector<float>& p2y) {
  out.sensor.heading_rad = r.heading_rad;
  out.sensor.position = r.position + model.mount_offset_m * unit_from_angle(r.heading_rad);
  out.max_range_m = model.max_range_m;
  out.field_of_view_rad = model.field_of_view_rad;
  const int n = model.beam_count;
  out.hit_kinds.assign(static_cast<std::size_t>(n), HitKind::none);
  p2x.resize(static_cast<std::size_t>(n));
  p2y.resize(static_cast<std::size_t>(n));
  const b2Vec2 origin(static_cast<float>(out.sensor.position.x()), static_cast<float>(out.sensor.position.y()));
  p1x = origin.x;
  p1y = origin.y;
  const float range = static_cast<float>(model.max_range_m);
  const double step = n > 1 ? model.field_of_view_rad / (n - 1) : 1.0;
  // Beam directions by successive rotation: one sincos a scan instead of one a beam.
  const Vec2 turn = unit_from_angle(step);
  Vec2 d = unit_from_angle(out.sensor.heading_rad - 0.5 * model.field_of_view_rad);
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    const b2Vec2 p2 = origin + b2Vec2(static_cast<float>(d.x()) * range, static_cast<float>(d.y()) * range);
    p2x[k] = p2.x;
    p2y[k] = p2.y;
    d = Vec2(turn.x() * d.x() - turn.y() * d.y(), turn.y() * d.x() + turn.x() * d.y());
  }
}

}  // namespace lrf_detail

LrfScanner::LrfScanner(const World& world, const LrfModel& model) : model_(model) {
  for (const b2Body* body = world.physics().GetBodyList(); body; body = body->GetNext()) {
    if (body->GetType() != b2_staticBody) continue;
    const b2Transform& xf = body->GetTransform();
    if (!is_identity(xf)) throw std::logic_error("LrfScanner: static bodies are expected at the origin");
    for (const b2Fixture* fixture = body->GetFixtureList(); fixture; fixture = fixture->GetNext()) {
      const b2Shape* shape = fixture->GetShape();
      auto add_edge = [this](const b2Vec2& v1, const b2Vec2& v2) {
        Edge e;
        e.v1x = v1.x, e.v1y = v1.y, e.v2x = v2.x, e.v2y = v2.y;
        const b2Vec2 r = v2 - v1;
        b2Vec2 normal(r.y, -r.x);
        normal.Normalize();  // as b2EdgeShape::RayCast does on every call
        e.nx = normal.x, e.ny = normal.y, e.rx = r.x, e.ry = r.y, e.rr = b2Dot(r, r);
        if (e.rr != 0.0f) edges_.push_back(e);  // Box2D never reports a hit on a zero-length edge
      };
      switch (shape->GetType()) {
        case b2Shape::e_circle: {
          const auto* c = static_cast<const b2CircleShape*>(shape);
          const b2Vec2 p = xf.p + b2Mul(xf.q, c->m_p);
          static_circles_.push_back({p.x, p.y, c->m_radius, hit_kind_of(*fixture)});
          break;
        }
        case b2Shape::e_polygon: {
          const auto* s = static_cast<const b2PolygonShape*>(shape);
          Polygon p;
          p.count = s->m_count;
          for (int i = 0; i < s->m_count; ++i) {
            p.vx[i] = s->m_vertices[i].x, p.vy[i] = s->m_vertices[i].y;
            p.nx[i] = s->m_normals[i].x, p.ny[i] = s->m_normals[i].y;
          }
          polygons_.push_back(p);
          break;
        }
        case b2Shape::e_edge: {
          const auto* s = static_cast<const b2EdgeShape*>(shape);
          add_edge(s->m_vertex1, s->m_vertex2);
          break;
        }
        case b2Shape::e_chain: {
          // b2ChainShape::RayCast casts against a default (two-sided) edge per child.
          const auto* s = static_cast<const b2ChainShape*>(shape);
          for (int i = 0; i + 1 < s->m_count; ++i) add_edge(s->m_vertices[i], s->m_vertices[i + 1]);
          break;
        }
        default:
          break;
      }
    }
  }
}

LrfScan LrfScanner::scan(const World& world, double noise_stddev_m, Mt19937_64* rng) {
  LrfScan out;
  scan(world, noise_stddev_m, rng, out);
  return out;
}

void LrfScanner::begin_fan(const World& world, LrfScan& out) {
  lrf_detail::beam_fan(world.robot(), model_, out, p1x_, p1y_, dx_, dy_);
  heading_rad_ = out.sensor.heading_rad;
  const std::size_t n = dx_.size();
  dd_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    // p2 - p1 and its squared length, as each Box2D shape computes them from the segment.
    dx_[k] = dx_[k] - p1x_;
    dy_[k] = dy_[k] - p1y_;
    dd_[k] = dx_[k] * dx_[k] + dy_[k] * dy_[k];
  }
  fraction_.assign(n, 1.0f);
  kind_.assign(n, HitKind::none);
}

void LrfScanner::scan(const World& world, double noise_stddev_m, Mt19937_64* rng, LrfScan& out) {
  begin_fan(world, out);
  // Near things first, so that farther shapes find their beams already short (skipped).
  for (int i = 0; i < world.person_count(); ++i) {
    const AgentState& a = world.person(i);
    sweep_circle({static_cast<float>(a.position.x()), static_cast<float>(a.position.y()),
                  static_cast<float>(a.radius_m), HitKind::person});
  }
  const AgentState& partner = world.partner();
  sweep_circle({static_cast<float>(partner.position.x()), static_cast<float>(partner.position.y()),
                static_cast<float>(partner.radius_m), HitKind::partner});
  for (const Polygon& p : polygons_) sweep_polygon(p);
  for (const Circle& c : static_circles_) sweep_circle(c);
  edge_order_.clear();
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const Edge& e = edges_[i];
    const double distance = distance_to_segment(p1x_, p1y_, e.v1x, e.v1y, e.v2x, e.v2y);
    edge_order_.push_back({static_cast<float>(distance), static_cast<int>(i), distance});
  }
  std::sort(edge_order_.begin(), edge_order_.end());
  for (const auto& [key, i, distance] : edge_order_) sweep_edge(edges_[static_cast<std::size_t>(i)], distance);
  out.hit_kinds = kind_;
  lrf_detail::finish_ranges_batched(model_, fraction_, noise_stddev_m, rng, out, noise_pairs_);
}

// Beam index ranges covering [centre + low, centre + high] (relative to the heading), with a
// margin; up to three pieces, since the interval may wrap past +-180 deg.
void LrfScanner::add_ranges(double centre_rel_rad, double low_rad, double high_rad) {
  range_count_ = 0;
  const int n = model_.beam_count;
  const double step = n > 1 ? model_.field_of_view_rad / (n - 1) : 1.0;
  const double first = -0.5 * model_.field_of_view_rad;
  for (double shift : {0.0, 2.0 * kPi, -2.0 * kPi}) {
    const double a = centre_rel_rad + low_rad + shift, b = centre_rel_rad + high_rad + shift;
    if (b < first - kMarginBeams * step || a > -first + kMarginBeams * step) continue;
    const int lo = std::max(0, static_cast<int>(std::floor((a - first) / step)) - kMarginBeams);
    const int hi = std::min(n - 1, static_cast<int>(std::ceil((b - first) / step)) + kMarginBeams);
    if (lo <= hi) ranges_[static_cast<std::size_t>(range_count_++)] = {lo, hi};
  }
}

namespace {
double relative_angle(double x, double y, double ox, double oy, double reference_rad) {
  return wrap_angle(approximate_atan2(y - oy, x - ox) - reference_rad);
}
}  // namespace

void LrfScanner::sweep_polygon(const Polygon& p) {
  // b2PolygonShape::RayCast with the ray in the polygon's frame (the identity for static bodies).
  std::array<float, 8> numerator{};
  bool outside = false;
  for (int i = 0; i < p.count; ++i) {
    numerator[i] = p.nx[i] * (p.vx[i] - p1x_) + p.ny[i] * (p.vy[i] - p1y_);
    outside = outside || numerator[i] < 0.0f;
  }
  // With the start inside (every numerator >= 0) Box2D's lower bound never leaves 0: no hit.
  if (!outside) return;
  const double ox = p1x_, oy = p1y_;
  double cx = 0, cy = 0, nearest = 1e300;
  for (int i = 0; i < p.count; ++i) {
    cx += p.vx[i], cy += p.vy[i];
    const int j = (i + 1) % p.count;
    nearest = std::min(nearest, distance_to_segment(ox, oy, p.vx[i], p.vy[i], p.vx[j], p.vy[j]));
  }
  if (nearest > model_.max_range_m + kRangeSlack_m) return;
  cx /= p.count, cy /= p.count;
  const float occluded = occluded_below(nearest, model_.max_range_m);
  const double centre = relative_angle(cx, cy, ox, oy, heading_rad_);
  double low = 0, high = 0;
  for (int i = 0; i < p.count; ++i) {
    const double a = relative_angle(p.vx[i], p.vy[i], ox, oy, heading_rad_ + centre);
    low = std::min(low, a), high = std::max(high, a);
  }
  add_ranges(centre, low, high);
  for (int r = 0; r < range_count_; ++r)
    polygon_beams(p, numerator, occluded, ranges_[static_cast<std::size_t>(r)].first,
                  ranges_[static_cast<std::size_t>(r)].second);
}

void LrfScanner::sweep_edge(const Edge& e, double distance) {
  // b2EdgeShape::RayCast, two-sided.
  const double ox = p1x_, oy = p1y_;
  if (distance > model_.max_range_m + kRangeSlack_m) return;
  if (distance < 1e-6) {
    range_count_ = 1;  // the ray starts on the edge: every beam may report it
    ranges_[0] = {0, model_.beam_count - 1};
  } else {
    const double centre =
        relative_angle(0.5 * (double(e.v1x) + e.v2x), 0.5 * (double(e.v1y) + e.v2y), ox, oy, heading_rad_);
    const double a1 = relative_angle(e.v1x, e.v1y, ox, oy, heading_rad_ + centre);
    const double a2 = relative_angle(e.v2x, e.v2y, ox, oy, heading_rad_ + centre);
    add_ranges(centre, std::min(a1, a2), std::max(a1, a2));
  }
  const float numerator = e.nx * (e.v1x - p1x_) + e.ny * (e.v1y - p1y_);
  const float occluded = occluded_below(distance, model_.max_range_m);
  for (int r = 0; r < range_count_; ++r)
    edge_beams(e, numerator, occluded, ranges_[static_cast<std::size_t>(r)].first,
               ranges_[static_cast<std::size_t>(r)].second);
}

void LrfScanner::sweep_circle(const Circle& c) {
  // b2CircleShape::RayCast.
  const float sx = p1x_ - c.x, sy = p1y_ - c.y;
  const float b = (sx * sx + sy * sy) - c.radius * c.radius;
  const double distance = std::sqrt(double(sx) * sx + double(sy) * sy);  // for the skips only
  if (distance - c.radius > model_.max_range_m + kRangeSlack_m) return;
  const float occluded = occluded_below(distance - c.radius, model_.max_range_m);
  if (b <= 0.0f) {
    range_count_ = 1;  // the ray starts inside or on the circle: let the formula decide per beam
    ranges_[0] = {0, model_.beam_count - 1};
  } else {
    const double half = std::asin(std::min(1.0, c.radius / distance));
    add_ranges(relative_angle(c.x, c.y, p1x_, p1y_, heading_rad_), -half, half);
  }
  for (int r = 0; r < range_count_; ++r)
    circle_beams(c, sx, sy, b, occluded, ranges_[static_cast<std::size_t>(r)].first,
                 ranges_[static_cast<std::size_t>(r)].second);
}

}  // namespace sfgm
