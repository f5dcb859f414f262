// Policy file: round trip, and corrupt / truncated / foreign files refused by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <tuple>
#include <vector>

#include "core/base/fnv1a.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/policy_header.hpp"
#include "core/io/policy_io.hpp"
#include "core/learn/tuning.hpp"

namespace sfgm {
namespace {

Policy sample_policy() {
  TrainingConfig config;
  config.q.epsilon_decay = 0.995;
  config.order = ScenarioOrder::sample;
  Policy p{config, 0xfedcba9876543210ULL, {{"room", 0x1234567890abcdefULL}, {"hall", 42}},
           {},     std::nullopt,          QLearner(config.q)};
  Action a;
  for (std::size_t t = 0; t < kParameterCount; ++t) a.index[t] = static_cast<int>(2 * t);
  p.learner.update(27, a, -3.25, 600, false);
  p.learner.update(600, a, 101.5, 43199, true);
  p.learner.update(43199, a, 0.125, 27, false);
  for (int e = 0; e < 3; ++e) {
    EpisodeSummary s;
    s.episode = e;
    s.scenario = e % 2 ? "hall" : "room";
    s.return_value = -1.0 / 3.0 + e;
    s.reward_sum = 1e-17 * e;
    s.steps = 100 + e;
    s.success = e == 2;
    s.status = e == 2 ? EpisodeStatus::success : EpisodeStatus::collision;
    s.epsilon = epsilon_at(config.q, e);
    s.explored_steps = 7 * e;
    s.wall_time_s = 0.01 * e;
    p.history.push_back(s);
  }
  TunedLevels tuned;
  tuned.levels = mid_levels();
  tuned.levels[3] = 25;
  tuned.score = 61.25;
  tuned.success_percent = 66.0;
  tuned.candidates_scored = 49;
  p.tuned_baseline = tuned;
  return p;
}

std::string message_of(const std::string& bytes) {
  try {
    parse_policy(bytes, "bad.policy");
  } catch (const FileError& e) {
    return e.what();
  }
  return "accepted";
}

// A valid checksum over a NaN or infinite Q value: refused, not trained on (--resume).
TEST(PolicyIo, NonFiniteQValuesAreRefusedWhateverTheChecksum) {
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    Policy p = sample_policy();
    p.learner.tables().set_q(0, 600, 3, bad);
    EXPECT_NE(message_of(serialize_policy(p)).find("Q value of state 600, table 0, action 3 is not finite"),
              std::string::npos)
        << message_of(serialize_policy(p));
  }
}

// History names are scenario names: no control characters (an ESC reached curve.csv), and
// at most the names' length limit.
TEST(PolicyIo, HistoryNamesAreCheckedAsScenarioNames) {
  Policy p = sample_policy();
  p.history[1].scenario = "\x1b[2Jhall";
  EXPECT_NE(message_of(serialize_policy(p)).find("/history/1/1: scenario name holds characters"), std::string::npos)
      << message_of(serialize_policy(p));
  p.history[1].scenario = std::string(100000, 'a');
  EXPECT_NE(message_of(serialize_policy(p)).find("scenario name of 100000 bytes, more than the limit of 200"),
            std::string::npos)
      << message_of(serialize_policy(p));
}

TEST(PolicyIo, RoundTripKeepsEverything) {
  const Policy p = sample_policy();
  const Policy q = parse_policy(serialize_policy(p), "mem");
  EXPECT_TRUE(q.config == p.config);
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_TRUE(q.scenarios == p.scenarios);
  ASSERT_EQ(q.history.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(q.history[i].same_run(p.history[i]));
    EXPECT_EQ(q.history[i].wall_time_s, 0.0);  // measured, so never written: files stay reproducible
  }
  ASSERT_TRUE(q.tuned_baseline.has_value());
  EXPECT_EQ(q.tuned_baseline->levels, p.tuned_baseline->levels);
  EXPECT_EQ(q.tuned_baseline->score, 61.25);
  EXPECT_TRUE(q.learner.tables() == p.learner.tables());
  EXPECT_NEAR(q.learner.tables().q(0, 27, 0), -3.25, 1e-7);  // a first update takes its target
  EXPECT_EQ(q.learner.tables().update_count(0, 27, 0), 1u);
  EXPECT_EQ(q.learner.tables().visited_states(), std::vector<std::uint32_t>({27, 600, 43199}));
  EXPECT_EQ(serialize_policy(q), serialize_policy(p));
}

TEST(PolicyIo, TheFallbackLevelsRoundTripAndAreAbsentForMid) {
  Policy p = sample_policy();
  EXPECT_EQ(serialize_policy(p).find("fallback_levels"), std::string::npos);  // mid: the file as before
  EXPECT_EQ(serialize_policy(p).find("correction_margin"), std::string::npos);
  EXPECT_EQ(serialize_policy(p).find("turn_weight"), std::string::npos);
  EXPECT_EQ(serialize_policy(p).find("turn_credit"), std::string::npos);
  TrainingConfig config = p.config;
  config.turn_credit.weight = 20.0;
  config.turn_credit.horizon_s = 1.5;
  config.heading_step_weight = 4.0;
  config.q.fallback_levels = p.tuned_baseline->levels;
  config.q.correction_margin = 1.5;
  config.turn_weight = 3.0;
  Policy tuned{config, p.seed, p.scenarios, p.history, p.tuned_baseline, QLearner(config.q)};
  const std::string bytes = serialize_policy(tuned);
  EXPECT_NE(bytes.find("fallback_levels"), std::string::npos);
  const Policy q = parse_policy(bytes, "mem");
  EXPECT_EQ(q.config.q.fallback_levels, p.tuned_baseline->levels);
  EXPECT_EQ(q.learner.config().fallback_levels, p.tuned_baseline->levels);
  EXPECT_EQ(q.learner.config().correction_margin, 1.5);
  EXPECT_EQ(q.config.turn_weight, 3.0);
  EXPECT_EQ(q.config.turn_credit, config.turn_credit);
  EXPECT_EQ(q.config.heading_step_weight, 4.0);
  EXPECT_EQ(levels_of(q.learner.greedy(5), q.config.q.layout), p.tuned_baseline->levels);  // an unvisited state
}

// Every field that TrainingConfig's == compares (its members(), checked against the struct by
// field_count) is written to the policy file and read back: a field added to the configuration
// needs its change here (the counts below fail first), and the change must survive the file's
// header (the configuration's part of it, written and read as serialize_policy and parse_policy do).
TEST(PolicyIo, EveryComparedConfigurationFieldSurvivesTheFile) {
  using Change = std::function<void(TrainingConfig&)>;
  const std::vector<Change> q_changes = {
      [](TrainingConfig& c) { c.q.layout = ActionLayout::joint; },
      [](TrainingConfig& c) { c.q.learning_rate = 0.25; },
      [](TrainingConfig& c) { c.q.discount = 0.5; },
      [](TrainingConfig& c) { c.q.epsilon_start = 0.4; },
      [](TrainingConfig& c) { c.q.epsilon_decay = 0.99; },
      [](TrainingConfig& c) { c.q.epsilon_min = 0.05; },
      [](TrainingConfig& c) { c.q.initial_q = -2.5f; },
      [](TrainingConfig& c) { c.q.sample_average_start = false; },
      [](TrainingConfig& c) { c.q.trusted_updates = 3; },
      [](TrainingConfig& c) { c.q.fallback_levels[4] = 20; },
      [](TrainingConfig& c) { c.q.correction_margin = 1.5; },
      [](TrainingConfig& c) { c.q.state_extras.turn_ahead = true; },
  };
  const std::vector<Change> changes = {
      [](TrainingConfig& c) { c.q.learning_rate = 0.5; },  // q: each of its fields above
      [](TrainingConfig& c) { c.order = ScenarioOrder::sample; },
      [](TrainingConfig& c) { c.hold_while_state_unchanged = false; },
      [](TrainingConfig& c) { c.guide_reward = false; },
      [](TrainingConfig& c) { c.turn_weight = 2.0; },
      // threshold_rad, the third field, is the evaluation's 30 degrees: no option sets it.
      [](TrainingConfig& c) { c.turn_credit.weight = 3.0, c.turn_credit.horizon_s = 1.5; },
      [](TrainingConfig& c) { c.heading_step_weight = 0.5; },
      [](TrainingConfig& c) { c.parameter_blend_time_s += 0.25; },
  };
  ASSERT_EQ(q_changes.size(), std::tuple_size_v<decltype(QLearningConfig{}.members())>);
  ASSERT_EQ(changes.size(), std::tuple_size_v<decltype(TrainingConfig{}.members())>);
  std::vector<Change> all = q_changes;
  all.insert(all.end(), changes.begin(), changes.end());
  for (std::size_t i = 0; i < all.size(); ++i) {
    TrainingConfig config;
    all[i](config);
    ASSERT_NE(config, TrainingConfig{}) << "change " << i << " touches no compared field";
    policy_detail::PolicyHeader header;  // the file's JSON header, without 65 MB of tables to copy
    header.config = config;
    header.tables = 1;
    const std::string text = policy_detail::header_to_json(header).dump(1) + "\n";
    EXPECT_EQ(policy_detail::read_policy_header(text, "p.policy", 2).config, config) << "change " << i;
  }
}

TEST(PolicyIo, OnlyVisitedStatesAreStored) {
  const Policy p = sample_policy();
  const std::string bytes = serialize_policy(p);
  // 3 states x (2 x 4 B + 12 tables x 25 x (4 B value + 1 B update count)) of payload; the
  // header is text.
  const std::size_t payload = 3 * (8 + 12 * 25 * 5);
  EXPECT_GT(bytes.size(), payload);
  EXPECT_LT(bytes.size(), payload + 8000);
}

TEST(PolicyIo, FileRoundTripIsAtomicAndLoadable) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfgm-policy-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "p.policy";
  save_policy(sample_policy(), file);
  const Policy q = load_policy(file);
  EXPECT_EQ(q.history.size(), 3u);
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) entries += entry.is_regular_file();
  EXPECT_EQ(entries, 1u);  // no temporary left beside it
  try {
    load_policy(dir / "missing.policy");
    FAIL() << "loaded a missing file";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.policy"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(PolicyIo, TruncatedFileIsRefused) {
  const std::string bytes = serialize_policy(sample_policy());
  const std::string m = message_of(bytes.substr(0, bytes.size() - 100));
  EXPECT_NE(m.find("bad.policy"), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  EXPECT_NE(message_of(bytes.substr(0, 5)).find("not an SFGM policy"), std::string::npos);
  EXPECT_NE(message_of(bytes + "x").find("unexpected bytes"), std::string::npos);
}

TEST(PolicyIo, FlippedByteIsRefusedByTheChecksum) {
  std::string bytes = serialize_policy(sample_policy());
  bytes[bytes.size() - 7] ^= 0x10;  // inside a Q value
  EXPECT_NE(message_of(bytes).find("checksum mismatch"), std::string::npos) << message_of(bytes);
  std::string header_flip = serialize_policy(sample_policy());
  const std::size_t at = header_flip.find("\"discount\"");
  ASSERT_NE(at, std::string::npos);
  header_flip[at + 1] = 'D';
  EXPECT_NE(message_of(header_flip).find("checksum mismatch"), std::string::npos);
}

// A file whose checksum was made with the old, wrong FNV offset basis is named as such (it is
// not corrupt, it is from an earlier build).
TEST(PolicyIo, FileFromTheLegacyChecksumIsNamedAsSuch) {
  const std::string bytes = serialize_policy(sample_policy());
  const std::size_t eol = bytes.find('\n');
  ASSERT_NE(eol, std::string::npos);
  const std::string first = bytes.substr(0, eol);
  const std::size_t last_space = first.rfind(' ');
  const std::string content = bytes.substr(eol + 1);
  const std::uint64_t legacy = fnv1a64(content.data(), content.size(), kLegacyFnv1aOffset);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(legacy));
  ASSERT_EQ(first.substr(last_space + 1).size(), 16u) << first;
  const std::string old_file = first.substr(0, last_space + 1) + hex + "\n" + content;
  const std::string m = message_of(old_file);
  EXPECT_NE(m.find("earlier build"), std::string::npos) << m;
  EXPECT_NE(m.find("retrain"), std::string::npos) << m;
}

TEST(PolicyIo, ForeignAndNewerFilesAreRefused) {
  EXPECT_NE(message_of("{\"format\": \"sfgm-scenario\"}\n").find("not an SFGM policy"), std::string::npos);
  std::string bytes = serialize_policy(sample_policy());
  bytes.replace(0, 13, "SFGM-POLICY 9");
  EXPECT_NE(message_of(bytes).find("version 9"), std::string::npos) << message_of(bytes);
}

}  // namespace
}  // namespace sfgm
