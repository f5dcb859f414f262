#include "app/studio/core/studio_state.hpp"

#include <algorithm>

namespace sfgm::studio {

void TrainingPlots::append(const EpisodeSummary& s) {
  summaries.push_back(s);
  returns.push_back(static_cast<float>(s.return_value));
  epsilon.push_back(static_cast<float>(s.epsilon));
  steps.push_back(static_cast<float>(s.steps));
  const std::size_t n = summaries.size();
  const std::size_t first =
      n > static_cast<std::size_t>(success_window) ? n - static_cast<std::size_t>(success_window) : 0;
  const auto wins = std::count_if(summaries.begin() + static_cast<std::ptrdiff_t>(first), summaries.end(),
                                  [](const EpisodeSummary& e) { return e.success; });
  success_rate.push_back(static_cast<float>(wins) / static_cast<float>(n - first));
}

void TrainingPlots::clear() {
  summaries.clear();
  returns.clear();
  success_rate.clear();
  epsilon.clear();
  steps.clear();
  validation_success.clear();
  validation_tiers.clear();
}

void TrainingPlots::set_validation(const std::vector<ValidationPoint>& points) {
  validation_success.clear();
  validation_tiers.clear();
  for (const ValidationPoint& p : points) {
    validation_success.push_back(static_cast<float>(p.success_rate));
    if (validation_tiers.size() < p.tiers.size())
      for (std::size_t t = validation_tiers.size(); t < p.tiers.size(); ++t)
        validation_tiers.push_back({p.tiers[t].tier, {}});
    for (std::size_t t = 0; t < p.tiers.size(); ++t)
      validation_tiers[t].success.push_back(static_cast<float>(p.tiers[t].success_rate));
  }
}

}  // namespace sfgm::studio
