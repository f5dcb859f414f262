#include "app/studio/core/ghost_runs.hpp"

#include <algorithm>

#include "core/draw/scene_draw.hpp"

namespace sfgm::studio {

Color ghost_colour(const std::string& source_name) {
  if (source_name == kGhostPolicy) return {0.40f, 0.75f, 1.00f, 1.0f};     // blue
  if (source_name == kGhostMidLevels) return {1.00f, 0.45f, 0.85f, 1.0f};  // pink
  if (source_name == kGhostTuned) return {0.75f, 1.00f, 0.35f, 1.0f};      // green
  return {0.85f, 0.85f, 0.85f, 1.0f};
}

void GhostRuns::set_sources(std::vector<GhostSource> sources) {
  sources_ = std::move(sources);
  runs_.clear();
  stale_ = true;
}

void GhostRuns::clear() { set_sources({}); }

void GhostRuns::set_shown(const std::string& source_name, bool shown) {
  if (shown)
    hidden_.erase(source_name);
  else
    hidden_.insert(source_name);
}

void GhostRuns::restart(const Scenario& scenario, std::uint64_t seed, const LiveSimulation* live) {
  runs_.clear();
  for (const GhostSource& s : sources_) {
    GhostRun run{s, std::make_unique<LiveSimulation>(scenario, seed, s.source)};
    run.sim->set_source(s.source, s.name);
    runs_.push_back(std::move(run));
  }
  live_ = live;
  seed_ = seed;
  scenario_name_ = scenario.name;
  live_frames_ = 0;
  stale_ = false;
}

void GhostRuns::follow_trial(const Scenario& scenario, std::uint64_t seed) {
  if (sources_.empty()) return;
  if (stale_ || live_ != nullptr || seed != seed_ || scenario.name != scenario_name_) restart(scenario, seed, nullptr);
  for (GhostRun& g : runs_)
    while (!g.sim->done()) g.sim->step();
}

void GhostRuns::follow(const LiveSimulation& live) {
  if (sources_.empty()) return;
  const std::size_t frames = live.trajectory().frames.size();
  if (stale_ || &live != live_ || live.seed() != seed_ || live.scenario().name != scenario_name_ ||
      frames < live_frames_)
    restart(live.scenario(), live.seed(), &live);
  live_frames_ = frames;
  for (GhostRun& g : runs_) {
    g.sim->set_hand(live.hand());
    // Each ghost as many decisions in as the live episode (all of its own when that ended).
    while (!g.sim->done() && (live.done() || g.sim->trajectory().frames.size() < frames)) g.sim->step();
    g.sim->set_hand(std::nullopt);
  }
}

namespace {

// One ghost: its robot's trail up to frame `shown`, its partner and robot there.
template <class FrameAt>
void draw_ghost(DebugDraw& draw, FrameAt frame_at, std::size_t count, std::size_t frame, const Color& c,
                const RobotSpec& body, double metres_per_pixel) {
  if (count == 0) return;
  const std::size_t shown = std::min(frame, count - 1);
  const Color trail{c.r, c.g, c.b, 0.55f};
  // The robot's trail up to the frame shown, thinned to a vertex every few pixels.
  Vec2 last = frame_at(0).robot.position;
  for (std::size_t i = 1; i <= shown; ++i) {
    const Vec2 p = frame_at(i).robot.position;
    if ((p - last).norm() < 3.0 * metres_per_pixel && i != shown) continue;
    draw.segment(last, p, trail);
    last = p;
  }
  const Frame& f = frame_at(shown);
  draw.circle(f.partner.position, f.partner.radius_m, Color{c.r, c.g, c.b, 0.18f}, Color{c.r, c.g, c.b, 0.6f});
  draw_p3dx(draw, f.robot, body, Color{c.r, c.g, c.b, 0.35f}, Color{c.r, c.g, c.b, 0.85f});
}

}  // namespace

void draw_ghosts(DebugDraw& draw, const GhostRuns& ghosts, std::size_t frame, const RobotSpec& body,
                 double metres_per_pixel) {
  for (const GhostRun& g : ghosts.runs()) {
    if (!ghosts.shown(g.source.name)) continue;
    const LiveSimulation& sim = *g.sim;
    draw_ghost(
        draw, [&sim](std::size_t i) -> const Frame& { return sim.frame(i); }, sim.frame_count(), frame, g.source.colour,
        body, metres_per_pixel);
  }
}

void draw_ghosts(DebugDraw& draw, const std::vector<GhostCopy>& ghosts, std::size_t frame, const RobotSpec& body,
                 double metres_per_pixel) {
  for (const GhostCopy& g : ghosts) {
    const std::vector<Frame>& frames = g.frames;
    draw_ghost(
        draw, [&frames](std::size_t i) -> const Frame& { return frames[i]; }, frames.size(), frame, g.colour, body,
        metres_per_pixel);
  }
}

std::vector<GhostCopy> copy_ghosts(const GhostRuns& ghosts) {
  std::vector<GhostCopy> out;
  for (const GhostRun& g : ghosts.runs()) {
    if (!ghosts.shown(g.source.name)) continue;
    GhostCopy copy{{}, g.source.colour, g.source.name};
    copy.frames.reserve(g.sim->frame_count());
    for (std::size_t i = 0; i < g.sim->frame_count(); ++i) {
      copy.frames.push_back(g.sim->frame(i));
      copy.frames.back().scan = {};  // a ghost draws no scan: the copy keeps poses, not 8 KiB a frame
      copy.frames.back().people_forces.clear();
    }
    out.push_back(std::move(copy));
  }
  return out;
}

nlohmann::json ghosts_json(const GhostRuns& ghosts, std::size_t cursor) {
  nlohmann::json out = nlohmann::json::array();
  for (const GhostRun& g : ghosts.runs()) {
    const std::size_t n = g.sim->frame_count();
    const Frame& f = g.sim->frame(std::min(cursor, n - 1));
    const Color& c = g.source.colour;
    out.push_back({{"source", g.source.name},
                   {"colour", {c.r, c.g, c.b}},
                   {"shown", ghosts.shown(g.source.name)},
                   {"frames", g.sim->trajectory().frames.size()},
                   {"status", status_name(g.sim->status())},
                   {"frame_index", f.index},
                   {"robot", {f.robot.position.x(), f.robot.position.y(), f.robot.heading_rad}}});
  }
  return out;
}

}  // namespace sfgm::studio
