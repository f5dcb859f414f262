// The people's own social forces (the people-forces layer): each person's terms of the
// pedestrian model (Frame::people_forces, core/sim/pedestrians.hpp) as arrows from the
// person, log length by default like the robot's forces; and the hand of drag to perturb.
#include <algorithm>
#include <cmath>

#include "core/draw/scene_draw_detail.hpp"

namespace sfgm {

using scene_detail::kMaxArrow_m;

const char* person_force_name(PersonForceTerm term) {
  switch (term) {
    case PersonForceTerm::goal:
      return "goal";
    case PersonForceTerm::people:
      return "people";
    case PersonForceTerm::robot:
      return "robot";
    case PersonForceTerm::anticipation:
      return "avoid";
    case PersonForceTerm::walls:
      return "walls";
  }
  return "?";
}

Vec2 person_force_vector(const PersonForces& f, PersonForceTerm term) {
  switch (term) {
    case PersonForceTerm::goal:
      return f.goal;
    case PersonForceTerm::people:
      return f.people;
    case PersonForceTerm::robot:
      return f.robot;
    case PersonForceTerm::anticipation:
      return f.anticipation;
    case PersonForceTerm::walls:
      return f.walls;
  }
  return {0, 0};
}

std::vector<PersonForceArrow> people_force_arrows(const Frame& frame, const SceneView& view) {
  std::vector<PersonForceArrow> out;
  const double px = view.metres_per_pixel;
  const std::size_t n = std::min(frame.people.size(), frame.people_forces.size());
  for (std::size_t person = 0; person < n; ++person) {
    for (std::size_t i = 0; i < kPersonForceTermCount; ++i) {
      const auto term = static_cast<PersonForceTerm>(i);
      const Vec2 a = person_force_vector(frame.people_forces[person], term);
      const double magnitude = a.norm();
      if (magnitude < 1e-9) continue;
      // Per unit mass: log length 0.6 m x log10(1 + a / 1 m/s^2), as the robot's newtons;
      // linear: the robot's metres per newton times an 80 kg person.
      const double length_m = view.force_length == ForceLength::logarithmic
                                  ? view.log_scale_m * std::log10(1.0 + magnitude)
                                  : magnitude * 80.0 * view.force_scale_m_per_N;
      if (length_m < 2.0 * px) continue;
      PersonForceArrow arrow;
      arrow.person = person;
      arrow.term = term;
      // From the disc's edge: the body would hide the first quarter metre of every arrow.
      const Vec2 u = a / magnitude;
      arrow.from = frame.people[person].position + frame.people[person].radius_m * u;
      arrow.mps2 = magnitude;
      arrow.cut = length_m > kMaxArrow_m;
      arrow.tip = arrow.from + std::min(length_m, kMaxArrow_m) * u;
      out.push_back(arrow);
    }
  }
  return out;
}

void draw_people_forces(DebugDraw& draw, const Frame& frame, const SceneView& view, const ScenePalette& palette) {
  const double width = 2.0 * view.metres_per_pixel;
  for (const PersonForceArrow& a : people_force_arrows(frame, view))
    draw_arrow(draw, a.from, a.tip, width, palette.people_forces[static_cast<std::size_t>(a.term)]);
}

void draw_hand(DebugDraw& draw, const Frame& frame, double metres_per_pixel, const ScenePalette& palette) {
  if (!frame.hand) return;
  const Hand& hand = *frame.hand;
  const bool person = hand.agent == Hand::Agent::person;
  if (person && (hand.person < 0 || static_cast<std::size_t>(hand.person) >= frame.people.size())) return;
  const Vec2 at = person ? frame.people[static_cast<std::size_t>(hand.person)].position : frame.partner.position;
  const double px = metres_per_pixel;
  draw_thick_segment(draw, at, hand.target_m, 2.0 * px, palette.hand);
  draw.circle(hand.target_m, 4.0 * px, palette.hand, palette.hand);
  draw.circle(at, 9.0 * px, scene_detail::kNone, palette.hand);
}

}  // namespace sfgm
