#pragma once
// Planar geometry shared by every core module: Eigen's 2-vector plus the few functions
// the social force equations need.
#include <Eigen/Core>
#include <cmath>

namespace sfgm {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;

inline double wrap_angle(double angle_rad) {
  // Maps to (-pi, pi]; used for every heading difference so PID errors never jump by 2 pi.
  // remainder() returns its argument unchanged up to half the divisor, 2 kPi / 2 = kPi
  // exactly: the common case skips the library call (several times the cost), same bits.
  double wrapped = std::abs(angle_rad) <= kPi ? angle_rad : std::remainder(angle_rad, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

// The direction of v, or the zero vector where v has none (a resting agent, a coincident point).
inline Vec2 unit_or_zero(const Vec2& v) {
  const double n = v.norm();
  return n > 1e-12 ? Vec2(v / n) : Vec2(0.0, 0.0);
}

inline Vec2 unit_from_angle(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

inline double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }

inline Vec2 rotate(const Vec2& v, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

struct Pose {
  Vec2 position{0.0, 0.0};
  double heading_rad = 0.0;
};

}  // namespace sfgm
