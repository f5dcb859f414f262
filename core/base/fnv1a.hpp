#pragma once
// FNV-1a 64: the one hash behind trajectory hashes, scenario fingerprints, trial seeds and
// the policy file's checksum. Bit patterns are hashed, so equal hashes mean equal bits.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/vec2.hpp"

namespace sfgm {

// The published offset basis and prime (Fowler, Noll, Vo; draft-eastlake-fnv).
constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;
constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ULL;
// Builds before 2026-12-16 used 1469598103934665603 (the basis with its last digit lost);
// kept only so that policy files they wrote are recognised and refused with a clear message.
constexpr std::uint64_t kLegacyFnv1aOffset = 1469598103934665603ULL;

inline std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t hash = kFnv1aOffset) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= p[i];
    hash *= kFnv1aPrime;
  }
  return hash;
}

// A hash as 16 lower-case hex digits, as policy files and messages show it.
inline std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

class Fnv1a {
 public:
  void bytes(const void* data, std::size_t n) { hash_ = fnv1a64(data, n, hash_); }
  void number(double v) { bytes(&v, sizeof v); }
  void integer(std::uint64_t v) { bytes(&v, sizeof v); }
  void text(std::string_view s) {
    integer(s.size());
    bytes(s.data(), s.size());
  }
  void vec(const Vec2& v) {
    number(v.x());
    number(v.y());
  }
  void points(const std::vector<Vec2>& ps) {
    integer(ps.size());
    for (const Vec2& p : ps) vec(p);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = kFnv1aOffset;
};

}  // namespace sfgm
