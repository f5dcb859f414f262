// Golden trajectories: the FNV-1a hash of a recorded episode per shipped scenario, with the
// fixed mid levels and with the shipped policy, written here. Any change of behaviour - a
// model change, a scan that differs in the last bit, a new random draw - changes a hash and
// fails this test. That is the point: a change of behaviour must be deliberate. When it is,
// run `scripts/golden` (it prints the new table), paste it below, and say in the commit
// message what changed and why (Box2D's determinism test is the model for this).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "core/base/source_dir.hpp"
#include "core/io/policy_io.hpp"
#include "core/io/scenario_io.hpp"
#include "core/learn/evaluation.hpp"
#include "core/sim/episode.hpp"

namespace sfgm {
namespace {

constexpr std::uint64_t kGoldenSeed = 1;

// scenario file stem -> {mid levels, shipped policy}
struct Golden {
  std::uint64_t mid_levels;
  std::uint64_t shipped_policy;
};
const std::map<std::string, Golden> kGolden = {
    // BEGIN GOLDEN (scripts/golden rewrites nothing: it prints these lines for you to paste)
    {"test_indoor", {0x53a379411532c019ull, 0x596c00d76920a5afull}},
    {"test_narrow", {0xa825538ba4851665ull, 0x68ab2c6b0211baa6ull}},
    {"test_outdoor", {0x166b9d2a1dbb791bull, 0x1362835d38c9088cull}},
    {"train_indoor", {0x53ffd4f0cdd5c7a0ull, 0x7af95db41251ba53ull}},
    {"train_narrow", {0x1e0bdd287ab336f4ull, 0x9cad244cb6f34ea4ull}},
    {"train_outdoor", {0xc7b920592ec22ad5ull, 0x1c2be85d469fa4c7ull}},
    // END GOLDEN
};

std::uint64_t hash_with(const Scenario& scenario, const Method& method) {
  const std::unique_ptr<ParameterSource> source = method.source(kGoldenSeed);
  // Default config: frames and scans recorded.
  return trajectory_hash(run_episode(scenario, kGoldenSeed, *source));
}

TEST(Golden, EveryShippedScenarioRecordsThePinnedTrajectory) {
  const Policy policy = load_policy(source_dir() / "assets" / "ql-sfgm.policy");
  const Method mid = fixed_levels_method(mid_levels(), "fixed-mid");
  const Method shipped = greedy_policy_method(policy.learner);
  const bool print = std::getenv("SFGM_PRINT_GOLDEN") != nullptr;
  for (const auto& [stem, expected] : kGolden) {
    const Scenario scenario = load_scenario(source_dir() / "scenarios" / (stem + ".json"));
    const Golden actual{hash_with(scenario, mid), hash_with(scenario, shipped)};
    if (print)
      std::printf("    {\"%s\", {0x%016llxull, 0x%016llxull}},\n", stem.c_str(),
                  static_cast<unsigned long long>(actual.mid_levels),
                  static_cast<unsigned long long>(actual.shipped_policy));
    const char* how =
        "behaviour changed: if intended, run scripts/golden, paste its table into "
        "tests/core/test_golden.cpp and explain the change in the commit message";
    EXPECT_EQ(actual.mid_levels, expected.mid_levels) << stem << " (fixed mid levels): " << how;
    EXPECT_EQ(actual.shipped_policy, expected.shipped_policy) << stem << " (shipped policy): " << how;
  }
}

}  // namespace
}  // namespace sfgm
