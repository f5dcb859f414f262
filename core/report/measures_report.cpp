#include "core/report/measures_report.hpp"

#include <sstream>

#include "core/base/text_format.hpp"
#include "core/io/text_escape.hpp"

namespace sfgm {

std::string measures_table(const std::vector<MethodSummary>& summaries, const std::string& first_column) {
  std::ostringstream o;
  o << "| " << markdown_cell(first_column)
    << " | method | spl | time ratio | min TTC (s) | near misses | people's extra time (s) | give ways | partner max "
       "lag (m) | wait (s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodSummary& m : summaries)
    o << "| " << markdown_cell(m.scenario) << " | " << markdown_cell(m.method) << " | " << fixed_decimals(m.spl_mean, 3)
      << " | " << (m.successes ? fixed_decimals(m.time_ratio_mean) : std::string("-")) << " | "
      << fixed_decimals(m.min_ttc_mean_s) << " | " << fixed_decimals(m.near_misses_mean) << " | "
      << fixed_decimals(m.ped_extra_time_mean_s) << " | " << fixed_decimals(m.give_ways_mean) << " | "
      << fixed_decimals(m.partner_max_lag_mean_m) << " | " << fixed_decimals(m.wait_time_mean_s) << " |\n";
  return o.str();
}

std::string measures_markdown(const std::vector<MethodSummary>& summaries) {
  return "\n## Benchmark measures (means over all trials; time ratio over the successful ones)\n\n"
         "spl: success x planned path / max(path, planned path); time ratio: time / (planned path / the partner's "
         "top speed); min TTC: least time to collision with a person at constant velocities, capped at 10 s; near "
         "misses: entries into 0.2 m of a person without contact; people's extra time: the route walkers' delay "
         "against the same seed without the robot and the partner; give ways: the people's give-way and "
         "step-aside rules fired for the robot or the partner; partner max lag: largest distance beyond 2.7 m; "
         "wait: time the robot moved slower than 0.05 m/s. Definitions: docs/RECORDING.md, \"Metrics\".\n\n" +
         measures_table(summaries);
}

}  // namespace sfgm
