#include "core/learn/turn_credit.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/vec2.hpp"

namespace sfgm {

TurnCreditLedger::TurnCreditLedger(const TurnCreditConfig& config, double decision_period_s, double initial_heading_rad)
    : config_(config),
      horizon_steps_(decision_period_s > 0.0 ? static_cast<int>(std::lround(config.horizon_s / decision_period_s))
                                             : 0) {
  headings_.push_back(initial_heading_rad);
}

void TurnCreditLedger::decide(std::uint32_t state, const Action& action) {
  decisions_.push_back({state, action, static_cast<int>(headings_.size()) - 1});
}

void TurnCreditLedger::stepped(double heading_rad) {
  const double previous = headings_.back();
  headings_.push_back(previous + wrap_angle(heading_rad - previous));
}

std::vector<int> TurnCreditLedger::sudden_turn_steps() const {
  std::vector<int> steps;
  for (std::size_t i = 0; i + 2 < headings_.size(); ++i)
    if (std::abs(headings_[i + 2] - headings_[i]) > config_.threshold_rad) steps.push_back(static_cast<int>(i) + 1);
  return steps;
}

int TurnCreditLedger::charge(QLearner& learner) const {
  const std::vector<int> turns = sudden_turn_steps();
  if (turns.empty() || config_.weight <= 0.0) return static_cast<int>(turns.size());
  const QLearningConfig& q = learner.config();
  QTables& tables = learner.tables();
  const int steps = static_cast<int>(headings_.size()) - 1;
  for (std::size_t d = 0; d < decisions_.size(); ++d) {
    const Held& held = decisions_[d];
    const int last = d + 1 < decisions_.size() ? decisions_[d + 1].first_step - 1 : steps - 1;
    const int until = last + horizon_steps_;
    const auto from = std::lower_bound(turns.begin(), turns.end(), held.first_step);
    const auto to = std::upper_bound(turns.begin(), turns.end(), until);
    const auto count = static_cast<double>(to - from);
    if (count <= 0.0) continue;
    for (int t = 0; t < tables.table_count(); ++t) {
      const int a = held.action.index[static_cast<std::size_t>(t)];
      if (a == q.fallback_levels[static_cast<std::size_t>(t)] - 1) continue;  // the fallback is never charged
      const double n = std::max<double>(1.0, tables.update_count(t, held.state, a));
      const double eta = q.sample_average_start ? std::max(q.learning_rate, 1.0 / n) : q.learning_rate;
      tables.set_q(t, held.state, a, static_cast<float>(tables.q(t, held.state, a) - eta * config_.weight * count));
    }
  }
  return static_cast<int>(turns.size());
}

}  // namespace sfgm
