#include "core/learn/qlearning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace sfgm {

std::string_view layout_name(ActionLayout layout) { return layout == ActionLayout::joint ? "joint" : "per-parameter"; }

std::optional<ActionLayout> layout_from_name(std::string_view name) {
  if (name == "per-parameter") return ActionLayout::per_parameter;
  if (name == "joint") return ActionLayout::joint;
  return std::nullopt;
}

double epsilon_at(const QLearningConfig& config, std::int64_t episode) {
  const double e = config.epsilon_start * std::pow(config.epsilon_decay, static_cast<double>(episode));
  return std::max(config.epsilon_min, e);
}

Probabilities selection_probabilities(const QRow& q) {
  const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
  const double q_min = *lo, q_max = *hi;
  Probabilities p{};
  for (std::size_t a = 0; a < q.size(); ++a) {
    if (q[a] == q_max)
      p[a] = 1.0;  // eq. (18), first case
    else
      p[a] = (q[a] - q_min) / (q_max - q_min);  // q_max > q_min here
  }
  return p;
}

int greedy_action(const QRow& q) {
  CountRow every{};
  every.fill(1);  // every action counts as tried: the plain argmax with greedy_trusted_action's ties
  return greedy_trusted_action(q, every, 1);
}

int greedy_trusted_action(const QRow& q, const CountRow& updates, std::uint32_t min_updates) {
  return greedy_trusted_action(q, updates, min_updates, kActionCount / 2);
}

int greedy_trusted_action(const QRow& q, const CountRow& updates, std::uint32_t min_updates, int fallback) {
  if (fallback < 0 || fallback >= kActionCount) throw std::out_of_range("greedy: fallback action out of range");
  const std::uint32_t least = std::max<std::uint32_t>(1, min_updates);
  int best = -1;
  for (int a = 0; a < kActionCount; ++a) {
    const auto i = static_cast<std::size_t>(a);
    if (updates[i] < least) continue;
    if (best < 0 || q[i] > q[static_cast<std::size_t>(best)] ||
        (q[i] == q[static_cast<std::size_t>(best)] && std::abs(a - fallback) < std::abs(best - fallback)))
      best = a;
  }
  return best < 0 ? fallback : best;
}

float max_tried_q(const QRow& q, const CountRow& updates, float initial_q) {
  bool any = false;
  float best = initial_q;
  for (std::size_t a = 0; a < q.size(); ++a) {
    if (updates[a] == 0) continue;
    best = any ? std::max(best, q[a]) : q[a];
    any = true;
  }
  return best;
}

int sample_action(const QRow& q, std::mt19937_64& rng) {
  const Probabilities p = selection_probabilities(q);
  double sum = 0.0;
  for (double v : p) sum += v;
  // A uniform draw in [0, sum) walked along the cumulative weights; std::discrete_distribution
  // is avoided because its results are not specified across standard libraries.
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng) * sum;
  double cumulative = 0.0;
  int last_positive = 0;
  for (int a = 0; a < kActionCount; ++a) {
    const double w = p[static_cast<std::size_t>(a)];
    if (w <= 0.0) continue;
    last_positive = a;
    cumulative += w;
    if (u < cumulative) return a;
  }
  return last_positive;  // u landed on the rounding edge
}

ParameterLevels levels_of(const Action& action, ActionLayout layout) {
  ParameterLevels levels{};
  for (std::size_t i = 0; i < kParameterCount; ++i)
    levels[i] = (layout == ActionLayout::joint ? action.index[0] : action.index[i]) + 1;
  return levels;
}

QTables::QTables(ActionLayout layout, float initial_q, std::uint32_t state_count)
    : layout_(layout),
      table_count_(layout == ActionLayout::joint ? 1 : static_cast<int>(kParameterCount)),
      state_count_(state_count),
      initial_q_(initial_q),
      values_(static_cast<std::size_t>(table_count_) * state_count * kActionCount, initial_q),
      counts_(values_.size(), std::uint8_t{0}),
      visits_(state_count, 0u) {}

QRow QTables::row(int table, std::uint32_t state) const {
  QRow r;
  std::copy_n(values_.begin() + static_cast<std::ptrdiff_t>(offset(table, state)), kActionCount, r.begin());
  return r;
}

CountRow QTables::update_counts(int table, std::uint32_t state) const {
  CountRow r;
  std::copy_n(counts_.begin() + static_cast<std::ptrdiff_t>(offset(table, state)), kActionCount, r.begin());
  return r;
}

std::uint32_t QTables::count_update(int table, std::uint32_t state, int action) {
  std::uint8_t& n = counts_[offset(table, state) + static_cast<std::size_t>(action)];
  if (n < std::numeric_limits<std::uint8_t>::max()) ++n;
  return n;
}

std::size_t QTables::visited_state_count() const {
  return static_cast<std::size_t>(std::count_if(visits_.begin(), visits_.end(), [](std::uint32_t v) { return v > 0; }));
}

std::vector<std::uint32_t> QTables::visited_states() const {
  std::vector<std::uint32_t> states;
  for (std::uint32_t x = 0; x < state_count_; ++x)
    if (visits_[x] > 0) states.push_back(x);
  return states;
}

bool QTables::operator==(const QTables& o) const {
  return layout_ == o.layout_ && state_count_ == o.state_count_ && initial_q_ == o.initial_q_ && values_ == o.values_ &&
         counts_ == o.counts_ && visits_ == o.visits_;
}

QLearner::QLearner(QLearningConfig config)
    : config_(config), tables_(config.layout, config.initial_q, state_count(config.state_extras)) {
  for (int level : config_.fallback_levels)
    if (level < 1 || level > kLevelCount) throw std::invalid_argument("fallback level out of 1..25");
  if (config_.layout == ActionLayout::joint &&
      std::any_of(config_.fallback_levels.begin(), config_.fallback_levels.end(),
                  [&](int l) { return l != config_.fallback_levels[0]; }))
    throw std::invalid_argument("the joint layout's fallback must be one level for all 12 parameters");
}

void QLearner::set_selection_rule(std::uint32_t trusted_updates, double correction_margin) {
  config_.trusted_updates = trusted_updates;
  config_.correction_margin = correction_margin;
}

Action QLearner::greedy(std::uint32_t state) const {
  Action a;
  for (int t = 0; t < tables_.table_count(); ++t) {
    const QRow q = tables_.row(t, state);
    const CountRow n = tables_.update_counts(t, state);
    const int fallback = config_.fallback_levels[static_cast<std::size_t>(t)] - 1;
    int best = greedy_trusted_action(q, n, config_.trusted_updates, fallback);
    if (config_.correction_margin >= 0.0 && best != fallback) {
      const auto f = static_cast<std::size_t>(fallback), b = static_cast<std::size_t>(best);
      const bool fallback_known = n[f] >= std::max<std::uint32_t>(1, config_.trusted_updates);
      if (!fallback_known || static_cast<double>(q[b]) <= static_cast<double>(q[f]) + config_.correction_margin)
        best = fallback;
    }
    a.index[static_cast<std::size_t>(t)] = best;
  }
  if (tables_.table_count() == 1) a.index.fill(a.index[0]);
  return a;
}

Action QLearner::select(std::uint32_t state, double epsilon, std::mt19937_64& rng) const {
  const bool explore = std::uniform_real_distribution<double>(0.0, 1.0)(rng) < epsilon;
  if (!explore) return greedy(state);
  Action a;
  a.explored = true;
  for (int t = 0; t < tables_.table_count(); ++t)
    a.index[static_cast<std::size_t>(t)] = sample_action(tables_.row(t, state), rng);
  if (tables_.table_count() == 1) a.index.fill(a.index[0]);
  return a;
}

void QLearner::update(std::uint32_t state, const Action& action, double reward, std::uint32_t next_state,
                      bool terminal) {
  update(state, action, reward, next_state, terminal, config_.discount);
}

void QLearner::update(std::uint32_t state, const Action& action, double reward, std::uint32_t next_state, bool terminal,
                      double bootstrap_discount) {
  if (state >= tables_.state_count() || next_state >= tables_.state_count())
    throw std::out_of_range("Q update: state index out of range");
  for (int t = 0; t < tables_.table_count(); ++t) {
    const int a = action.index[static_cast<std::size_t>(t)];
    const double q = tables_.q(t, state, a);
    const double next = terminal
                            ? 0.0
                            : static_cast<double>(max_tried_q(tables_.row(t, next_state),
                                                              tables_.update_counts(t, next_state), config_.initial_q));
    const double target = reward + bootstrap_discount * next;  // Sec. III-B
    const std::uint32_t n = tables_.count_update(t, state, a);
    const double eta = config_.sample_average_start ? std::max(config_.learning_rate, 1.0 / n) : config_.learning_rate;
    tables_.set_q(t, state, a, static_cast<float>(q + eta * (target - q)));
  }
  tables_.add_visit(state);
}

}  // namespace sfgm
