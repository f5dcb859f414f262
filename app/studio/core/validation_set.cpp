#include "app/studio/core/validation_set.hpp"

#include <algorithm>
#include <map>

#include "core/base/tier_names.hpp"
#include "core/io/scenario_io.hpp"
#include "core/learn/trainer.hpp"

namespace sfgm::studio {

std::vector<std::filesystem::path> tier_folders(const std::filesystem::path& data_dir) {
  const std::filesystem::path s = data_dir / "scenarios";
  return {s / "validation", s / "tiers" / "medium", s / "tiers" / "hard", s / "tiers" / "stress"};
}

std::vector<Scenario> load_folder(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<Scenario> scenarios;
  for (const auto& f : files) scenarios.push_back(load_scenario(f));
  return scenarios;
}

std::vector<Scenario> sample_per_tier(const std::vector<Scenario>& scenarios, int per_tier) {
  std::map<std::string, std::vector<std::size_t>> of_tier;  // each tier's scenarios, in the order given
  for (std::size_t i = 0; i < scenarios.size(); ++i) of_tier[tier_label(scenarios[i])].push_back(i);
  std::vector<bool> kept(scenarios.size(), false);
  for (const auto& [tier, members] : of_tier) {
    const std::size_t n = members.size();
    const std::size_t k = std::min(n, static_cast<std::size_t>(std::max(per_tier, 0)));
    for (std::size_t i = 0; i < k; ++i) kept[members[i * n / k]] = true;
  }
  std::vector<Scenario> out;
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    if (kept[i]) out.push_back(scenarios[i]);
  return out;
}

}  // namespace sfgm::studio
