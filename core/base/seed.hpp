#pragma once
// The seeds that make every run reproducible, and the fingerprint that tells scenarios apart.
// Every random draw comes from an engine seeded from (run seed, what, which) by mix_seed, never
// from a shared engine, so results do not depend on the order or the thread that runs them.
#include <cstdint>

#include "core/base/scenario.hpp"

namespace sfgm {

// Deterministic seed streams: splitmix64(splitmix64(splitmix64(seed) ^ a) ^ b). Every episode
// and every trial draws its randomness from (training seed, episode, stream), never from a
// shared engine, so resuming or reordering gives the very same runs.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0);
// FNV-1a 64 over every field of a scenario: resuming refuses other scenarios.
std::uint64_t scenario_fingerprint(const Scenario& scenario);

}  // namespace sfgm
