#pragma once
// The building blocks the scenario families are drawn from (core/gen/families.cpp): the
// platform-independent random draw, a centre line of right-angle legs, walls, and the
// placement rules for starts and people. Internal to core/gen.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm::generation {

constexpr double kPersonRadius_m = 0.25;
constexpr double kPersonClearance_m = 0.35;  // person start to any obstacle, beyond its radius
constexpr double kStartSpacing_m = 0.9;      // between any two starts (robot, partner, people)

// Centimetres: the files stay readable and the numbers exact in decimal.
inline double cm(double v) { return std::round(v * 100.0) / 100.0; }
inline Vec2 cm(const Vec2& p) { return {cm(p.x()), cm(p.y())}; }

// Uniform draws of our own (not std::uniform_real_distribution, whose output the standard
// leaves to the library), so a generated file is the same on every platform and compiler.
// Never two draws in one call's arguments (Vec2(d.uniform(..), d.uniform(..))): C++ leaves
// their order to the compiler. Each draw is a statement of its own, or point() below.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) { return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1)); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  // A point uniform in [x_lo, x_hi] x [y_lo, y_hi], y drawn first: the order in which the
  // shipped files were made (GCC on x86-64 evaluated Vec2(x, y)'s two draws right to left).
  Vec2 point(double x_lo, double x_hi, double y_lo, double y_hi) {
    const double y = uniform(y_lo, y_hi);
    const double x = uniform(x_lo, x_hi);
    return {x, y};
  }

 private:
  std::mt19937_64 engine_;
};

inline Vec2 left_normal(const Vec2& d) { return {-d.y(), d.x()}; }

// A centre line of straight legs joined at right angles; offsets across it follow the corners.
struct CentreLine {
  std::vector<Vec2> points;
  double length_m() const {
    double l = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) l += (points[i] - points[i - 1]).norm();
    return l;
  }
  Vec2 direction(std::size_t leg) const { return (points[leg + 1] - points[leg]).normalized(); }
  // Offset of vertex i by `lateral` to the left (the mitre of a right-angle corner).
  Vec2 offset_vertex(std::size_t i, double lateral) const {
    if (i == 0) return points[0] + lateral * left_normal(direction(0));
    if (i + 1 == points.size()) return points[i] + lateral * left_normal(direction(i - 1));
    return points[i] + lateral * (left_normal(direction(i - 1)) + left_normal(direction(i)));
  }
  std::size_t leg_at(double s) const {
    double l = 0.0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const double leg = (points[i + 1] - points[i]).norm();
      if (s <= l + leg || i + 2 == points.size()) return i;
      l += leg;
    }
    return 0;
  }
  double leg_start(std::size_t leg) const {
    double l = 0.0;
    for (std::size_t i = 0; i < leg; ++i) l += (points[i + 1] - points[i]).norm();
    return l;
  }
  Vec2 at(double s, double lateral) const {
    const std::size_t leg = leg_at(s);
    const Vec2 d = direction(leg);
    return points[leg] + (s - leg_start(leg)) * d + lateral * left_normal(d);
  }
  double heading_at(double s) const { return angle_of(direction(leg_at(s))); }
  // The route from arc s_from to arc s_to at `lateral` (left of the direction of travel along
  // the line), through every corner in between.
  std::vector<Vec2> route(double s_from, double s_to, double lateral) const {
    std::vector<Vec2> out;
    const bool forward = s_to >= s_from;
    const double side = forward ? lateral : -lateral;
    const std::size_t a = leg_at(s_from), b = leg_at(s_to);
    if (forward)
      for (std::size_t v = a + 1; v <= b; ++v) out.push_back(offset_vertex(v, side));
    else
      for (std::size_t v = a; v > b; --v) out.push_back(offset_vertex(v, side));
    out.push_back(at(s_to, side));
    return out;
  }
};

// A corridor of width w along the line, closed at both ends: one closed wall outline.
WallObstacle corridor_walls(const CentreLine& line, double width_m);
WallObstacle rectangle_walls(const Vec2& min, const Vec2& max);
void fit_bounds(Scenario& s, double margin_m);
// Distance from p to the nearest obstacle or bound (0 inside an obstacle).
double clearance(const Scenario& s, const Vec2& p);
// At least kStartSpacing_m from every start already placed.
bool spaced(const Scenario& s, const Vec2& p);
// A person of kPersonRadius_m may start at p: clear of obstacles and of other starts.
bool free_for_person(const Scenario& s, const Vec2& p);
// A person named after its index (p1, p2, ...), its numbers rounded to centimetres.
PersonSpec person(const Scenario& s, PersonKind kind, const Vec2& start, double speed_mps);
// A walker that goes along `there` and comes back the same way, for ever.
void add_back_and_forth(Scenario& s, PersonSpec p, std::vector<Vec2> there);
// Free persons at random free points of the box [lo, hi].
void add_free_people(Scenario& s, Draw& d, int count, const Vec2& lo, const Vec2& hi);
// Goal, partner and LRF fields every family shares, and the scenario's own seed.
void common_fields(Scenario& s, Draw& d);
// Robot, partner behind it and the goal on a centre line.
void place_on_line(Scenario& s, Draw& d, const CentreLine& line, double width_m);
// `legs` straight legs of random length joined by random left or right right-angle turns.
CentreLine draw_turning_line(Draw& d, int legs, double min_leg_m, double max_leg_m);
// Oncoming walkers on the line: start ahead of the robot, walk to the start end and back.
void add_oncoming(Scenario& s, Draw& d, const CentreLine& line, double width_m, int count, double from_s);

}  // namespace sfgm::generation
