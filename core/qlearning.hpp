#pragma once
// Q-learning over the SFGM parameters (Sec. III-B, III-D): Q-tables, the normalised-Q
// selection of eq. (18), epsilon-greedy exploration and the one-step update.
// docs/LEARNING.md describes every choice made here.
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "core/parameters.hpp"
#include "core/state.hpp"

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
  double learning_rate = 0.1;   // eta (Table II's alpha)
  double discount = 0.7;        // gamma
  double epsilon_start = 0.6;   // Table II
  double epsilon_decay = 0.998; // per episode: eps_e = max(eps_min, eps_0 * decay^e)
  double epsilon_min = 0.01;
  float initial_q = 0.0f;
  bool operator==(const QLearningConfig& o) const;
  bool operator!=(const QLearningConfig& o) const { return !(*this == o); }
};

// Exploration rate of episode `episode` (0-based), a pure function of the episode number
// so that a resumed run explores exactly as an uninterrupted one.
double epsilon_at(const QLearningConfig& config, std::int64_t episode);

using QRow = std::array<float, kActionCount>;
using Probabilities = std::array<double, kActionCount>;

// Eq. (18): p = 1 for the maximal Q value(s), else (Q - min)/(max - min). When all
// values are equal every action is maximal.
Probabilities selection_probabilities(const QRow& q);
// The action eq. (18) ranks first: the maximum; ties go to the action nearest the middle
// level (index 12, level 13), then to the lower index, so an untrained state acts like the
// mid-level fixed parameters.
int greedy_action(const QRow& q);
// Greedy over the actions already tried in this state (Q differs from the initial value,
// which an update never leaves exactly in place): an untried action's initial Q says nothing
// about it. With nothing tried, the middle level. This is what the trained policy runs.
int greedy_tried_action(const QRow& q, float initial_q);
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

// Dense float storage: 12 x 43200 x 25 x 4 B = 52 MB for the default layout.
class QTables {
 public:
  QTables(ActionLayout layout, float initial_q);
  int table_count() const { return table_count_; }
  ActionLayout layout() const { return layout_; }
  float initial_q() const { return initial_q_; }
  QRow row(int table, std::uint32_t state) const;
  float q(int table, std::uint32_t state, int action) const { return values_[offset(table, state) + static_cast<std::size_t>(action)]; }
  void set_q(int table, std::uint32_t state, int action, float value) { values_[offset(table, state) + static_cast<std::size_t>(action)] = value; }
  float max_q(int table, std::uint32_t state) const;
  std::uint32_t visits(std::uint32_t state) const { return visits_[state]; }
  void set_visits(std::uint32_t state, std::uint32_t n) { visits_[state] = n; }
  void add_visit(std::uint32_t state) { ++visits_[state]; }
  std::size_t visited_state_count() const;
  std::vector<std::uint32_t> visited_states() const;  // ascending
  bool operator==(const QTables& o) const;

 private:
  std::size_t offset(int table, std::uint32_t state) const {
    return (static_cast<std::size_t>(table) * kStateCount + state) * kActionCount;
  }
  ActionLayout layout_;
  int table_count_;
  float initial_q_;
  std::vector<float> values_;
  std::vector<std::uint32_t> visits_;
};

class QLearner {
 public:
  explicit QLearner(QLearningConfig config = {});
  const QLearningConfig& config() const { return config_; }
  const QTables& tables() const { return tables_; }
  QTables& tables() { return tables_; }

  Action greedy(std::uint32_t state) const;
  // Epsilon-greedy: one draw decides exploration for the whole decision; when exploring
  // every table samples its own eq. (18) distribution.
  Action select(std::uint32_t state, double epsilon, std::mt19937_64& rng) const;
  // Q(x,a) += eta (r + gamma max_a' Q(x',a') - Q(x,a)) in every table with its own a and
  // max, the shared reward r; at a terminal step the bootstrap term is dropped.
  // `bootstrap_discount` is gamma^k after k decisions under one action (semi-MDP); the
  // plain one-step update passes gamma.
  void update(std::uint32_t state, const Action& action, double reward, std::uint32_t next_state,
              bool terminal);
  void update(std::uint32_t state, const Action& action, double reward, std::uint32_t next_state,
              bool terminal, double bootstrap_discount);

 private:
  QLearningConfig config_;
  QTables tables_;
};

}  // namespace sfgm
