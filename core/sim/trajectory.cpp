#include "core/sim/trajectory.hpp"

#include <cstring>

#include "core/base/fnv1a.hpp"

namespace sfgm {
namespace {

// Trajectory hashing: FNV-1a's xor-then-multiply step over 64-bit words rather than bytes.
// Byte-wise FNV-1a costs a dependent multiply per byte, and a frame holds 682 LRF ranges (2.7 kB):
// hashing every episode byte by byte took about an eighth of a decision. A word takes one
// multiply for 8 bytes; two ranges (floats) share a word. Each word is folded (w ^ w >> 32) before
// the step, since a multiply carries bits upwards only: so the high half of a word (a double's
// sign and exponent) reaches the hash's middle bits too, not only its top ones.
class WordHash {
 public:
  void word(std::uint64_t w) { hash_ = (hash_ ^ (w ^ (w >> 32))) * kFnv1aPrime; }
  void number(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    word(bits);
  }
  void number(std::uint64_t v) { word(v); }
  void vec(const Vec2& v) {
    number(v.x());
    number(v.y());
  }
  void agent(const AgentState& a) {
    vec(a.position);
    vec(a.velocity);
    number(a.heading_rad);
  }
  // Their count, then two floats per word (the first in the low half); an odd last one alone,
  // zero-extended (the count tells it from a pair with a zero).
  void floats(const std::vector<float>& values) {
    number(static_cast<std::uint64_t>(values.size()));
    std::size_t i = 0;
    for (; i + 1 < values.size(); i += 2) word(float_bits(values[i]) | std::uint64_t{float_bits(values[i + 1])} << 32);
    if (i < values.size()) word(float_bits(values[i]));
  }
  std::uint64_t value() const { return hash_; }

 private:
  static std::uint32_t float_bits(float f) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
  }
  std::uint64_t hash_ = kFnv1aOffset;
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
  WordHash h;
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
    h.floats(f.scan.ranges_m);
    h.number(static_cast<std::uint64_t>(f.collisions.size()));
  }
  h.number(static_cast<std::uint64_t>(t.status));
  return h.value();
}

}  // namespace sfgm
