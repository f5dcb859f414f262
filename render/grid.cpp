#include "render/grid.hpp"

#include <cmath>

namespace sfgm::render {

double grid_step_m(double pixels_per_m, double min_spacing_px) {
  const double min_step_m = min_spacing_px / pixels_per_m;
  double decade = std::pow(10.0, std::floor(std::log10(min_step_m)));
  for (;;) {
    for (double mantissa : {1.0, 2.0, 5.0})
      if (mantissa * decade >= min_step_m) return mantissa * decade;
    decade *= 10.0;
  }
}

void draw_metric_grid(DebugDraw& draw, const Camera& camera, const Color& minor, const Color& major,
                      const Color& axes) {
  const ScreenRect& vp = camera.viewport();
  const Vec2 a = camera.screen_to_world({vp.x, vp.y + vp.height});
  const Vec2 b = camera.screen_to_world({vp.x + vp.width, vp.y});
  const double step = grid_step_m(camera.pixels_per_m());
  const long first_x = static_cast<long>(std::floor(a.x() / step)), last_x = static_cast<long>(std::ceil(b.x() / step));
  const long first_y = static_cast<long>(std::floor(a.y() / step)), last_y = static_cast<long>(std::ceil(b.y() / step));
  for (long i = first_x; i <= last_x; ++i) {
    const double x = static_cast<double>(i) * step;
    draw.segment({x, a.y()}, {x, b.y()}, i == 0 ? axes : (i % 5 == 0 ? major : minor));
  }
  for (long j = first_y; j <= last_y; ++j) {
    const double y = static_cast<double>(j) * step;
    draw.segment({a.x(), y}, {b.x(), y}, j == 0 ? axes : (j % 5 == 0 ? major : minor));
  }
}

}  // namespace sfgm::render
