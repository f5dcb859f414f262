#include "core/sim/trajectory.hpp"

#include <cstring>

#include "core/base/fnv1a.hpp"

namespace sfgm {
namespace {

// Trajectory hashing on top of the shared FNV-1a.
class Fnv1aHash : public Fnv1a {
 public:
  using Fnv1a::number;
  void number(std::uint64_t v) { integer(v); }
  void agent(const AgentState& a) {
    vec(a.position);
    vec(a.velocity);
    number(a.heading_rad);
  }
};

}  // namespace

const char* status_name(EpisodeStatus s) {
  switch (s) {
    case EpisodeStatus::running:
      return "running";
    case EpisodeStatus::success:
      return "success";
    case EpisodeStatus::collision:
      return "collision";
    case EpisodeStatus::partner_lost:
      return "partner_lost";
    case EpisodeStatus::timeout:
      return "timeout";
  }
  return "unknown";
}

const char* body_kind_label(BodyKind k) {
  switch (k) {
    case BodyKind::robot:
      return "robot";
    case BodyKind::partner:
      return "partner";
    case BodyKind::person:
      return "person";
    case BodyKind::obstacle:
      return "obstacle";
  }
  return "obstacle";
}

std::uint64_t trajectory_hash(const Trajectory& t) {
  Fnv1aHash h;
  h.number(t.seed);
  h.number(static_cast<std::uint64_t>(t.frames.size()));
  for (const Frame& f : t.frames) {
    h.number(f.time_s);
    h.agent(f.robot);
    h.agent(f.partner);
    for (const AgentState& p : f.people) h.agent(p);
    h.number(f.robot_forward_mps);
    h.number(f.robot_turn_rps);
    h.vec(f.forces.F_guide);
    h.vec(f.desired_velocity);
    h.number(static_cast<std::uint64_t>(f.state_index));
    h.number(f.reward.total());
    h.number(f.partner_features.head_direction_rad);
    for (float r : f.scan.ranges_m) h.bytes(&r, sizeof r);
    h.number(static_cast<std::uint64_t>(f.collisions.size()));
  }
  h.number(static_cast<std::uint64_t>(t.status));
  return h.value();
}

}  // namespace sfgm
