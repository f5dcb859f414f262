#pragma once
// The held-out scenarios a live training validates on (the Training tab's "validate on",
// --validate-on): none, the training scenarios, the repository's tier folders or one folder,
// cut to a few scenarios per tier so that a validation stays cheap beside a live training.
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm::studio {

enum class ValidateOn { none, training, tiers, folder };
inline constexpr const char* kValidateOnNames[] = {"none", "training", "tiers", "folder"};

// The four difficulty tiers' folders under `data_dir`: scenarios/validation (easy) and
// scenarios/tiers/{medium,hard,stress}.
std::vector<std::filesystem::path> tier_folders(const std::filesystem::path& data_dir);
// Every *.json of `folder` (not its sub-folders), in file name order; throws the loader's
// FileError (file, place, what) on a bad one.
std::vector<Scenario> load_folder(const std::filesystem::path& folder);
// At most `per_tier` scenarios of each tier (Scenario::tier, none read as easy), spread evenly
// through that tier's scenarios as given: of n, those at floor(i n / k), i < k = min(per_tier, n).
// The tier folders hold 10 of each of 7 families in name order, so 7 a tier is one of each
// family. The order given is kept. Deterministic: no draw.
std::vector<Scenario> sample_per_tier(const std::vector<Scenario>& scenarios, int per_tier);

}  // namespace sfgm::studio
