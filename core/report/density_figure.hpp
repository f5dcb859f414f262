#pragma once
// `sfgm evaluate --by-tier`'s figure: success and spl against the crowd density (people per m^2
// of free floor, core/report/scenario_density.hpp), one curve per method with 95 % intervals
// (Wilson for success, Student t for the mean spl). docs/LEARNING.md, "Tiers".
#include <map>
#include <string>
#include <vector>

#include "core/learn/evaluation.hpp"
#include "core/learn/statistics.hpp"

namespace sfgm {

struct DensityPoint {
  std::string method;
  int bin = 0;
  double density_per_m2 = 0.0;  // mean density of the bin's scenarios
  int scenarios = 0, trials = 0;
  Proportion success;
  MeanInterval spl;
};

// The scenarios sorted by density (then name) and cut into at most `bins` bins of equal counts
// (scenario k of n goes to bin k x bins / n); one point per bin and method.
std::vector<DensityPoint> density_points(const std::vector<TrialResult>& trials,
                                         const std::map<std::string, double>& density_of_scenario, int bins = 6);
std::string density_svg(const std::vector<DensityPoint>& points);

}  // namespace sfgm
