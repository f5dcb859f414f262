#include "core/trajectory.hpp"

#include <cstring>

namespace sfgm {
namespace {

class Fnv1a {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      hash_ ^= p[i];
      hash_ *= 1099511628211ULL;
    }
  }
  void number(double v) { bytes(&v, sizeof v); }
  void number(std::uint64_t v) { bytes(&v, sizeof v); }
  void vec(const Vec2& v) {
    number(v.x());
    number(v.y());
  }
  void agent(const AgentState& a) {
    vec(a.position);
    vec(a.velocity);
    number(a.heading_rad);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 1469598103934665603ULL;
};

}  // namespace

const char* status_name(EpisodeStatus s) {
  switch (s) {
    case EpisodeStatus::running: return "running";
    case EpisodeStatus::success: return "success";
    case EpisodeStatus::collision: return "collision";
    case EpisodeStatus::partner_lost: return "partner_lost";
    case EpisodeStatus::timeout: return "timeout";
  }
  return "unknown";
}

std::uint64_t trajectory_hash(const Trajectory& t) {
  Fnv1a h;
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
