#pragma once
// Side by side: the live episode's very trial (scenario and seed) run at once by other
// parameter sources (the fixed mid levels, the policy, the tuned fixed levels the policy file
// keeps), stepped in lockstep with the live episode and drawn as translucent ghosts in its
// view. A hand on the live episode (drag to perturb) is applied to every ghost too, so the
// trial stays the same one. No GL here.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "app/studio/core/live_simulation.hpp"
#include "core/draw/debug_draw.hpp"
#include "core/sim/robot_spec.hpp"

namespace sfgm::studio {

// The ghosts' sources by name; each has its own colour, whichever others run beside it.
inline constexpr const char* kGhostMidLevels = "fixed (mid levels)";
inline constexpr const char* kGhostPolicy = "policy";
inline constexpr const char* kGhostTuned = "tuned fixed";
Color ghost_colour(const std::string& source_name);

struct GhostSource {
  std::string name;
  std::shared_ptr<ParameterSource> source;
  Color colour;
};

class GhostRuns;

struct GhostRun {
  GhostSource source;
  std::unique_ptr<LiveSimulation> sim;
};

// The ghosts' robots (footprint, trail) and partners at frame `frame` of each (its last when
// shorter), translucent in each ghost's colour; the hidden ones are not drawn.
void draw_ghosts(DebugDraw& draw, const GhostRuns& ghosts, std::size_t frame, const RobotSpec& body,
                 double metres_per_pixel);

// A ghost's frames copied (for an export that outlives the live episode's changes).
struct GhostCopy {
  std::vector<Frame> frames;
  Color colour;
  std::string name;  // its source, for the legend
};
void draw_ghosts(DebugDraw& draw, const std::vector<GhostCopy>& ghosts, std::size_t frame, const RobotSpec& body,
                 double metres_per_pixel);
std::vector<GhostCopy> copy_ghosts(const GhostRuns& ghosts);  // the shown ones

class GhostRuns {
 public:
  void set_sources(std::vector<GhostSource> sources);  // restarts on the next follow()
  void clear();
  bool active() const { return !sources_.empty(); }
  // Keeps every ghost on the live episode's trial and as many decisions in: a new seed,
  // scenario, reset or branch restarts them; once the live episode has ended they run on
  // to their own end, so their metrics are whole.
  void follow(const LiveSimulation& live);
  // A recorded trial instead (a kept training episode): its scenario and seed, each ghost run
  // at once to its own end; a new scenario or seed restarts them.
  void follow_trial(const Scenario& scenario, std::uint64_t seed);
  const std::vector<GhostRun>& runs() const { return runs_; }
  // Shown or hidden one source at a time, by its name (so a source hidden stays hidden when
  // the ghosts restart or come back); a hidden ghost still runs, so Compare keeps its column.
  void set_shown(const std::string& source_name, bool shown);
  bool shown(const std::string& source_name) const { return hidden_.count(source_name) == 0; }

 private:
  void restart(const Scenario& scenario, std::uint64_t seed, const LiveSimulation* live);
  std::vector<GhostSource> sources_;
  std::vector<GhostRun> runs_;
  const LiveSimulation* live_ = nullptr;  // null: a recorded trial
  std::uint64_t seed_ = 0;
  std::string scenario_name_;
  std::size_t live_frames_ = 0;
  bool stale_ = true;
  std::set<std::string> hidden_;
};

// The ghosts at the replay cursor, for --info: source, colour, shown, frames, status, frame
// shown, robot.
nlohmann::json ghosts_json(const GhostRuns& ghosts, std::size_t cursor);

}  // namespace sfgm::studio
