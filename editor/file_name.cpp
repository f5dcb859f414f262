#include "editor/file_name.hpp"

#include <cctype>

namespace sfgm::editor {

std::string proposed_scenario_file(const Scenario& scenario, const std::string& path) {
  if (!path.empty()) return path;
  // Letters, digits, '-' and '.' kept; any run of other characters becomes one '_', none at
  // either end; nothing left: "scenario".
  std::string stem;
  bool gap = false;
  for (const char c : scenario.name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '.';
    if (!keep) {
      gap = !stem.empty();
      continue;
    }
    if (gap) stem += '_';
    gap = false;
    stem += c;
  }
  while (!stem.empty() && stem.back() == '.') stem.pop_back();
  if (stem.empty()) stem = "scenario";
  return stem + ".json";
}

}  // namespace sfgm::editor
