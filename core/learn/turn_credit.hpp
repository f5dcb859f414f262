#pragma once
// Episode-end credit for sudden turns (`sfgm train --turn-credit W`; a deviation from the
// paper, off by default). The evaluation counts sudden turns over a whole trial; the step
// reward looks about 0.3 s ahead (gamma = 0.7 per 0.1 s decision), so a parameter choice that
// makes the robot swing a second later is never charged for it. The ledger keeps the robot's
// heading after every step and every decision's state and action; at the end of the episode
// each decision is charged W per sudden turn (the metric's [-1, 0, 1] filter, > 30 deg) counted
// from its first step until `horizon_s` after its last, in every table whose action is not the
// table's fallback level (the corrections taken; the fallback is never charged). The charge is
// Monte Carlo (the turns that really followed, no bootstrap) and is applied as
// Q -= eta_n x W x turns with the entry's own rate, so with the TD update it settles at the
// TD target minus W x the expected turns that follow the correction. docs/LEARNING.md.
#include <cstdint>
#include <tuple>
#include <vector>

#include "core/base/field_count.hpp"
#include "core/learn/qlearning.hpp"
#include "core/model/constants.hpp"

namespace sfgm {

struct TurnCreditConfig {
  double weight = 0.0;     // charge per sudden turn (0: off)
  double horizon_s = 2.0;  // turns this long after a decision's last step still count for it
  double threshold_rad = 30.0 * kPi / 180.0;
  auto members() const { return std::tie(weight, horizon_s, threshold_rad); }  // every field (field_count.hpp)
  bool operator==(const TurnCreditConfig& o) const { return members() == o.members(); }
};
static_assert(members_cover_fields<TurnCreditConfig>(), "a field of TurnCreditConfig is missing from members()");

class TurnCreditLedger {
 public:
  TurnCreditLedger(const TurnCreditConfig& config, double decision_period_s, double initial_heading_rad);
  // A new decision, taken before the next step.
  void decide(std::uint32_t state, const Action& action);
  // The robot's heading after a step.
  void stepped(double heading_rad);
  // The step index (0-based) of every sudden turn: sample i, |h[i+2] - h[i]| of the unwrapped
  // headings (h[0] the start), is placed at step i + 1, the centre of the filter.
  std::vector<int> sudden_turn_steps() const;
  // Charges every decision's corrections; returns the episode's sudden turns.
  int charge(QLearner& learner) const;

 private:
  struct Held {
    std::uint32_t state = 0;
    Action action;
    int first_step = 0;
  };
  TurnCreditConfig config_;
  int horizon_steps_ = 0;
  std::vector<double> headings_;  // unwrapped, h[0] before the first step
  std::vector<Held> decisions_;
};

}  // namespace sfgm
