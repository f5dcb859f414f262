#include "app/studio/core/ruler.hpp"

#include <cmath>

namespace sfgm::studio {

double Measure::angle_deg() const {
  const Vec2 d = to - from;
  return std::atan2(d.y(), d.x()) * 180.0 / kPi;
}

void Ruler::set_active(bool on) {
  active_ = on;
  dragging_ = false;
  if (!on) measure_.reset();
}

void Ruler::frame(const Vec2& mouse_m, bool pressed, bool down, bool in_viewport) {
  if (!active_) return;
  if (pressed && in_viewport) {
    measure_ = Measure{mouse_m, mouse_m};
    dragging_ = true;
    return;
  }
  if (!dragging_) return;
  measure_->to = mouse_m;
  if (!down) dragging_ = false;
}

nlohmann::json ruler_json(const Ruler& ruler) {
  if (!ruler.active()) return nullptr;
  nlohmann::json out = {{"active", true}, {"dragging", ruler.dragging()}};
  const std::optional<Measure>& m = ruler.measure();
  out["from_m"] = m ? nlohmann::json{m->from.x(), m->from.y()} : nlohmann::json(nullptr);
  out["to_m"] = m ? nlohmann::json{m->to.x(), m->to.y()} : nlohmann::json(nullptr);
  out["length_m"] = m ? nlohmann::json(m->length_m()) : nlohmann::json(nullptr);
  out["angle_deg"] = m ? nlohmann::json(m->angle_deg()) : nlohmann::json(nullptr);
  return out;
}

}  // namespace sfgm::studio
