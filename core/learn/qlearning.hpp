#pragma once
// Q-learning over the SFGM parameters (Sec. III-B, III-D): Q-tables, the normalised-Q
// selection of eq. (18), epsilon-greedy exploration and the one-step update.
// docs/LEARNING.md describes every choice made here.
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string_view>
#include <tuple>
#include <vector>

#include "core/base/field_count.hpp"
#include "core/model/parameters.hpp"
#include "core/model/state.hpp"
#include "core/model/state_extras.hpp"

namespace sfgm {

constexpr int kActionCount = kLevelCount;  // 25 actions per table (Table II)

// per_parameter: one table per parameter (12 x 43200 x 25), all sharing state and reward,
// each picking its own parameter's level. joint: one table whose 25 actions set every
// parameter to the same level.
enum class ActionLayout : std::uint8_t { per_parameter, joint };
std::string_view layout_name(ActionLayout layout);
std::optional<ActionLayout> layout_from_name(std::string_view name);

struct QLearningConfig {
  ActionLayout layout = ActionLayout::per_parameter;
  double learning_rate = 0.1;    // eta (Table II's alpha)
  double discount = 0.7;         // gamma
  double epsilon_start = 0.6;    // Table II
  double epsilon_decay = 0.998;  // per episode: eps_e = max(eps_min, eps_0 * decay^e)
  double epsilon_min = 0.01;
  float initial_q = 0.0f;
  // An entry's first updates average its samples: eta_n = max(eta, 1/n) for its n-th update
  // (so the first 1/eta updates), and its value no longer depends on how often it was tried.
  // With eta from the first update, Q after n updates is (1 - 0.9^n) of its target and, the
  // rewards being mostly negative, the least-tried action looks best. false: eta throughout.
  bool sample_average_start = true;
  // The trained policy trusts only actions updated at least this often in a state; where no
  // action is trusted it plays the fallback level (by default the middle level: the fixed
  // mid-level parameters).
  std::uint32_t trusted_updates = 8;
  // What a table plays where none of its actions is trusted, and where trusted actions tie
  // (the nearest wins): level 13 everywhere (mid, the default), or the tuned fixed set
  // (`--fallback tuned`: the policy is then "the tuned set plus learned corrections"; a
  // deviation from the paper, docs/LEARNING.md). The joint layout needs all 12 equal.
  ParameterLevels fallback_levels = mid_levels();
  // Conservative corrections (`--correction-margin M`, off by default; a deviation from the
  // paper): a table plays a trusted action other than its fallback only where the fallback
  // action is trusted too and the other's Q exceeds it by more than M; else the fallback. The
  // argmax over 25 values averaged from a few noisy returns each picks lucky ones; a margin
  // over the fallback's own estimate asks for evidence before leaving it. Negative: off.
  double correction_margin = -1.0;
  // State features beyond Table I (`--state-extras`, off by default; a deviation from the
  // paper, docs/LEARNING.md "What the state cannot see"): each multiplies the tables by 3.
  StateExtras state_extras;
  // Every field, in order: what == compares (field_count.hpp checks none is missing).
  auto members() const {
    return std::tie(layout, learning_rate, discount, epsilon_start, epsilon_decay, epsilon_min, initial_q,
                    sample_average_start, trusted_updates, fallback_levels, correction_margin, state_extras);
  }
  bool operator==(const QLearningConfig& o) const { return members() == o.members(); }
  bool operator!=(const QLearningConfig& o) const { return !(*this == o); }
};
static_assert(members_cover_fields<QLearningConfig>(), "a field of QLearningConfig is missing from members()");

// Exploration rate of episode `episode` (0-based), a pure function of the episode number
// so that a resumed run explores exactly as an uninterrupted one.
double epsilon_at(const QLearningConfig& config, std::int64_t episode);

using QRow = std::array<float, kActionCount>;
using CountRow = std::array<std::uint8_t, kActionCount>;  // updates per action, saturating
using Probabilities = std::array<double, kActionCount>;

// Eq. (18): p = 1 for the maximal Q value(s), else (Q - min)/(max - min). When all
// values are equal every action is maximal.
Probabilities selection_probabilities(const QRow& q);
// The action eq. (18) ranks first: the maximum; ties go to the action nearest the middle
// level (index 12, level 13), then to the lower index, so an untrained state acts like the
// mid-level fixed parameters.
int greedy_action(const QRow& q);
// Greedy over the actions updated at least `min_updates` times in this state: an untried
// action's initial Q says nothing about it, and one tried once or twice is mostly noise.
// Ties as greedy_action; with nothing trusted, the middle level. What the trained policy runs.
int greedy_trusted_action(const QRow& q, const CountRow& updates, std::uint32_t min_updates);
// The same with another fallback action (0..24) in place of the middle one: played when
// nothing is trusted, and ties go to the action nearest it.
int greedy_trusted_action(const QRow& q, const CountRow& updates, std::uint32_t min_updates, int fallback);
// The bootstrap value max_a' Q(x', a') over the actions tried in x' (initial_q if none).
float max_tried_q(const QRow& q, const CountRow& updates, float initial_q);
// Exploration: draws an action with eq. (18)'s probabilities normalised to sum 1.
int sample_action(const QRow& q, std::mt19937_64& rng);

// One decision: an action index (0..24) per table; joint layout uses entry 0 only and
// repeats it. Level = index + 1.
struct Action {
  std::array<int, kParameterCount> index{};
  bool explored = false;
  bool operator==(const Action& o) const { return index == o.index; }
};
ParameterLevels levels_of(const Action& action, ActionLayout layout);

// Dense storage: 12 x 43200 x 25 x (4 B value + 1 B update count) = 65 MB for the default layout
// (times 3 per state extra switched on).
class QTables {
 public:
  QTables(ActionLayout layout, float initial_q, std::uint32_t state_count = kStateCount);
  int table_count() const { return table_count_; }
  std::uint32_t state_count() const { return state_count_; }
  ActionLayout layout() const { return layout_; }
  float initial_q() const { return initial_q_; }
  QRow row(int table, std::uint32_t state) const;
  CountRow update_counts(int table, std::uint32_t state) const;
  std::uint8_t update_count(int table, std::uint32_t state, int action) const {
    return counts_[offset(table, state) + static_cast<std::size_t>(action)];
  }
  void set_update_count(int table, std::uint32_t state, int action, std::uint8_t n) {
    counts_[offset(table, state) + static_cast<std::size_t>(action)] = n;
  }
  // Counts the update and returns the new count (saturating at 255: trust and averaging need
  // only the first few).
  std::uint32_t count_update(int table, std::uint32_t state, int action);
  float q(int table, std::uint32_t state, int action) const {
    return values_[offset(table, state) + static_cast<std::size_t>(action)];
  }
  void set_q(int table, std::uint32_t state, int action, float value) {
    values_[offset(table, state) + static_cast<std::size_t>(action)] = value;
  }
  std::uint32_t visits(std::uint32_t state) const { return visits_[state]; }
  void set_visits(std::uint32_t state, std::uint32_t n) { visits_[state] = n; }
  void add_visit(std::uint32_t state) { ++visits_[state]; }
  std::size_t visited_state_count() const;
  std::vector<std::uint32_t> visited_states() const;  // ascending
  bool operator==(const QTables& o) const;

 private:
  std::size_t offset(int table, std::uint32_t state) const {
    return (static_cast<std::size_t>(table) * state_count_ + state) * kActionCount;
  }
  ActionLayout layout_;
  int table_count_;
  std::uint32_t state_count_;
  float initial_q_;
  std::vector<float> values_;
  std::vector<std::uint8_t> counts_;  // updates per entry, beside values_
  std::vector<std::uint32_t> visits_;
};

class QLearner {
 public:
  explicit QLearner(QLearningConfig config = {});
  const QLearningConfig& config() const { return config_; }
  const QTables& tables() const { return tables_; }
  QTables& tables() { return tables_; }

  // The greedy rule's settings only (trust threshold, correction margin): what `sfgm evaluate
  // --trusted-updates/--correction-margin` changes to play the same tables under another rule.
  void set_selection_rule(std::uint32_t trusted_updates, double correction_margin);

  // The index its tables use for an observation's state: Table I's, extended by the extras.
  std::uint32_t table_state(std::uint32_t table_index, const SituationAhead& ahead) const {
    return extended_state(table_index, ahead, config_.state_extras);
  }
  Action greedy(std::uint32_t state) const;
  // Epsilon-greedy: one draw decides exploration for the whole decision; when exploring
  // every table samples its own eq. (18) distribution.
  Action select(std::uint32_t state, double epsilon, std::mt19937_64& rng) const;
  // Q(x,a) += eta_n (r + gamma max_a' Q(x',a') - Q(x,a)) in every table with its own a and
  // max (over the actions tried in x'), the shared reward r; at a terminal step the bootstrap
  // term is dropped. eta_n = max(eta, 1/n) for the entry's n-th update (sample_average_start).
  // `bootstrap_discount` is gamma^k after k decisions under one action (semi-MDP); the
  // plain one-step update passes gamma.
  void update(std::uint32_t state, const Action& action, double reward, std::uint32_t next_state, bool terminal);
  void update(std::uint32_t state, const Action& action, double reward, std::uint32_t next_state, bool terminal,
              double bootstrap_discount);

 private:
  QLearningConfig config_;
  QTables tables_;
};

}  // namespace sfgm
