#include "app/studio/core/frame_report.hpp"

#include <algorithm>
#include <variant>

namespace sfgm::studio {
namespace {

using json = nlohmann::json;

json color_json(const Color& c) { return json::array({c.r, c.g, c.b, c.a}); }

// The replayed people (recorded crowds, the last track_ids.size() people): the first one in the
// scene in their own colour and, at the same point, the simulated people's colour (which must
// not be there); the first track's first point, where the tracks are drawn.
template <class Probe>
void add_replayed_probes(const FrameReport& r, const Probe& probe, json& probes) {
  const Frame& f = *r.frame;
  const std::size_t first = f.people.size() - std::min(f.people.size(), f.track_ids.size());
  for (std::size_t i = first; i < f.people.size(); ++i) {
    const Vec2& at = f.people[i].position;
    if (at.x() > r.scenario->bounds.max.x() + 500.0) continue;  // parked out of the scene
    probes["replayed"] = probe(at, r.palette.replayed);
    probes["replayed_as_person"] = probe(at, r.palette.person);
    break;
  }
  for (const CrowdTracks& c : r.scenario->crowd_tracks)
    if (c.replay && !c.replay->empty() && !c.replay->front().position.empty()) {
      probes["replayed_track"] = probe(c.replay->front().position.front(), r.palette.replayed);
      break;
    }
}

// Screen points where a layer's colour must be, for the tests' pixel checks.
json probes_json(const FrameReport& r) {
  const Frame& f = *r.frame;
  auto probe = [&](const Vec2& world, const Color& c) {
    const Vec2 p = r.to_screen(world);
    return json{{"px", {p.x(), p.y()}}, {"color", color_json(c)}};
  };
  json probes = {{"goal", probe(r.scenario->goal.position, r.palette.goal)}};
  if (r.global_path != nullptr && r.global_path->size() > 1)
    probes["global_path"] = probe(global_path_probe(*r.global_path, r.label_boxes, r.to_screen), r.palette.global_path);
  if (f.local_goal.norm() > 0.0) {
    Color marker = r.palette.global_path;
    marker.a = 1.0f;  // the aim point's disc is opaque
    probes["local_goal"] = probe(f.local_goal, marker);
  }
  // The longest of the people's own force arrows (drawn with the people-forces layer on), at
  // two thirds of its length, and the hand of drag to perturb where it pulls.
  const std::vector<PersonForceArrow> person_arrows = people_force_arrows(f, r.view);
  const PersonForceArrow* longest = nullptr;
  for (const PersonForceArrow& a : person_arrows)
    if (longest == nullptr || (a.tip - a.from).norm() > (longest->tip - longest->from).norm()) longest = &a;
  if (longest != nullptr)
    probes["person_force"] = probe(longest->from + (2.0 / 3.0) * (longest->tip - longest->from),
                                   r.palette.people_forces[static_cast<std::size_t>(longest->term)]);
  if (f.hand) probes["hand"] = probe(f.hand->target_m, r.palette.hand);  // the dot where the agent is pulled
  add_replayed_probes(r, probe, probes);
  for (const Obstacle& o : r.scenario->obstacles)
    if (const auto* wall = std::get_if<WallObstacle>(&o); wall != nullptr && wall->points.size() > 1) {
      probes["wall"] = probe(0.5 * (wall->points[0] + wall->points[1]), r.palette.wall);
      break;
    }
  return probes;
}

// The force arrows: each term's numbers, and each shaft in pixels when the layer is on.
void add_force_arrows(const FrameReport& r, json& out) {
  json arrows = json::object();
  json segments = json::object();
  for (const ForceArrow& a : force_arrows(*r.frame, r.layers, r.view)) {
    arrows[force_term_name(a.term)] = {{"length_m", (a.tip - a.from).norm()},
                                       {"newtons", a.newtons},
                                       {"velocity_mps", a.velocity_mps},
                                       {"cut", a.cut}};
    if (r.layers.forces) {
      const Vec2 a0 = r.to_screen(a.from), a1 = r.to_screen(a.tip);
      segments[force_term_name(a.term)] = {a0.x(), a0.y(), a1.x(), a1.y()};
    }
  }
  out["arrows"] = arrows;
  out["arrow_segments_px"] = segments;
  json people_arrows = json::array();
  for (const PersonForceArrow& a : people_force_arrows(*r.frame, r.view))
    people_arrows.push_back({{"person", a.person}, {"term", person_force_name(a.term)}, {"mps2", a.mps2}});
  out["people_arrows"] = people_arrows;
}

// The frame's agents: where they are (metres and the robot in pixels), their sizes, the hand.
void add_agents(const FrameReport& r, json& out) {
  const Frame& f = *r.frame;
  const Vec2 px = r.to_screen(f.robot.position);
  json people_m = json::array(), people_r = json::array();
  for (const AgentState& p : f.people) {
    people_m.push_back({p.position.x(), p.position.y()});
    people_r.push_back(p.radius_m);
  }
  out["frame_index"] = f.index;
  out["time_s"] = f.time_s;
  out["robot"] = {{"x", f.robot.position.x()}, {"y", f.robot.position.y()}, {"heading_rad", f.robot.heading_rad}};
  out["robot_px"] = {px.x(), px.y()};
  out["partner_m"] = {f.partner.position.x(), f.partner.position.y()};
  out["people_m"] = people_m;
  out["track_ids"] = f.track_ids;  // the replayed people's file ids, after the crowd in people_m
  out["agent_radii_m"] = {{"robot", f.robot.radius_m}, {"partner", f.partner.radius_m}, {"people", people_r}};
  out["scan_beams"] = f.scan.ranges_m.size();
  out["people_forces_frames"] = f.people_forces.size();
  json hand = nullptr;
  if (f.hand)
    hand = {{"agent", f.hand->agent == Hand::Agent::partner ? "partner" : "person"},
            {"person", f.hand->person},
            {"target_m", {f.hand->target_m.x(), f.hand->target_m.y()}}};
  out["hand"] = hand;
}

// The camera, the scene's bounds, the layers and colours, the legend.
void add_view(const FrameReport& r, json& out) {
  const SceneLayers& l = r.layers;
  const Vec2 b0 = r.to_screen(r.scenario->bounds.min), b1 = r.to_screen(r.scenario->bounds.max);
  out["camera"] = {{"center", {r.camera_center.x(), r.camera_center.y()}},
                   {"pixels_per_m", r.pixels_per_m},
                   {"viewport", r.viewport}};
  out["display"] = r.display;
  out["bounds_px"] = {b0.x(), b1.y(), b1.x(), b0.y()};
  out["layers"] = {
      {"forces", l.forces},     {"lrf", l.lrf},       {"proxemics", l.proxemics}, {"ellipse", l.interaction_ellipse},
      {"zones", l.state_zones}, {"trails", l.trails}, {"path", l.path},           {"people_forces", l.people_forces}};
  out["palette"] = {
      {"background", color_json(r.palette.background)}, {"robot", color_json(r.palette.robot)},
      {"lrf_ray", color_json(r.palette.lrf_ray)},       {"lrf_hit", color_json(r.palette.lrf_hit_obstacle)},
      {"person", color_json(r.palette.person)},         {"replayed", color_json(r.palette.replayed)}};
  out["legend_px"] = r.legend_px ? json(*r.legend_px) : json(nullptr);
  out["legend"] = r.legend;
  out["global_path_points"] = r.global_path != nullptr ? r.global_path->size() : 0;
  out["probes"] = probes_json(r);
}

// What the frame drew besides the scene: labels, menus, help, plots, the outcome banner.
void add_drawn(const FrameReport& r, json& out) {
  json boxes = json::array();  // each label's box, pixels: x0, y0, x1, y1
  json kinds = json::array();  // what each one names: agent, zone, force, ...
  for (const LabelBox& b : r.label_boxes) {
    boxes.push_back({b.x0, b.y0, b.x1, b.y1});
    kinds.push_back(label_kind_name(b.kind));
  }
  json help = json::array();
  for (const HelpRow& row : r.help_rows) help.push_back({row.keys, row.what});
  json plots = json::object();
  for (const auto& [title, p] : r.plots) {
    plots[title] = {{"points", p.points},   {"y_labels", p.y_labels}, {"x_labels", p.x_labels},
                    {"y_range", p.y_range}, {"area_px", p.area_px},   {"title_px", p.title_px}};
    // A plot of several curves: each one's name, points, last value, colour and legend box.
    for (const PlotDrawn::Series& s : p.series)
      plots[title]["series"].push_back({{"label", s.label},
                                        {"points", s.points},
                                        {"last", s.last},
                                        {"colour", s.colour},
                                        {"legend_px", s.legend_px}});
  }
  json best = json::object();  // each row's best source ("" none), as drawn
  for (const auto& [row, source] : r.compare_best) best[row] = source;
  out["label_boxes"] = boxes;
  out["label_kinds"] = kinds;
  out["zone_labels"] = r.zone_labels;
  out["help_rows"] = help;
  out["plots"] = plots;
  out["compare_best"] = best;
  json headers = json::array();
  for (const FrameReport::HeaderDrawn& h : r.compare_headers)
    headers.push_back(
        {{"name", h.name}, {"text_w", h.text_w}, {"cell_w", h.cell_w}, {"height", h.height}, {"line_h", h.line_h}});
  out["compare_headers"] = headers;
  out["hovered"] = r.hovered;
  out["timeline_label"] = r.timeline_label;
  out["menu_open"] = r.menu_open;
  out["status_line"] = r.status_line;
  out["force_plot_frames"] = r.force_plot_frames;
  out["outcome"] = r.outcome;
  out["outcome_px"] = r.outcome_px ? json(*r.outcome_px) : json(nullptr);
  out["compact_open"] = r.compact_open;
  out["title"] = r.title;
  json exporting = r.export_job;
  if (exporting.is_object()) {
    exporting["cancel_px"] = r.export_cancel_px;
    exporting["box_px"] = r.export_box_px;
  }
  out["export"] = exporting;
}

// The training's plots and where it stands.
void add_training(const FrameReport& r, json& out) {
  static const TrainingPlots kNone;
  const TrainingPlots& plots = r.training != nullptr ? *r.training : kNone;
  out["training"] = {{"episodes_plotted", plots.returns.size()},
                     {"returns", plots.returns},
                     {"success_rate", plots.success_rate},
                     {"epsilon", plots.epsilon},
                     {"steps", plots.steps},
                     {"validation_on", plots.validation_on},
                     {"validation_success", plots.validation_success}};
  for (const ValidationCurve& c : plots.validation_tiers) out["training"]["validation_tiers"][c.tier] = c.success;
  out["training_done"] = plots.summaries.size();
  out["training_phase"] = r.training_phase;
  out["training_run"] = r.training_run;
  out["training_kept"] = r.training_kept;
  out["training_kept_bytes"] = r.training_kept_bytes;
  out["training_playing"] = r.training_playing ? json(*r.training_playing) : json(nullptr);
  out["q_source"] = r.q_source;
  out["driving"] = r.driving;
}

// The studio's state: what is shown of which episode, the modes and the prompts.
void add_studio(const FrameReport& r, json& out) {
  out["source"] = r.source;
  out["cursor"] = r.cursor;
  out["episode"] = r.episode;
  out["frame_count"] = r.frame_count;
  out["scenario"] = r.scenario->name;
  out["live_scenario"] = r.live_scenario;
  out["live_seed"] = r.live_seed;
  out["editor_scenario"] = r.editor_scenario;
  out["editor"] = r.editor;
  out["edit_mode"] = r.edit_mode;
  out["paused"] = r.paused;
  out["speed"] = r.speed;
  out["episodes"] = r.episode_labels.size();
  out["episode_labels"] = r.episode_labels;
  out["inspector"] = {{"reward_into_total", r.reward.into != nullptr ? json(r.reward.into->total()) : json()},
                      {"reward_from_total", r.reward.from != nullptr ? json(r.reward.from->total()) : json()},
                      {"preview", r.preview}};
  out["file_dialog"] = r.file_dialog;
  out["ghosts"] = r.ghosts;
  out["ghost_trial"] = r.ghost_trial;
  out["compare_frames"] = r.compare_frames;
  out["simulation_panel"] = r.simulation_panel;
  out["compact_panels"] = r.compact_panels;
  out["drag"] = r.drag;
  out["pinned"] = r.pinned;
  out["ruler"] = r.ruler;
  out["jump"] = r.jump;
  out["perturbed_steps"] = r.perturbed_steps;
  out["notice"] = r.notice;
  out["follow_robot"] = r.follow_robot;
  out["loop_playback"] = r.loop_playback;
  out["pause_on_collision"] = r.pause_on_collision;
  out["unsaved_prompt"] = r.unsaved_prompt;
}

}  // namespace

Vec2 global_path_probe(const std::vector<Vec2>& path, const std::vector<LabelBox>& boxes,
                       const std::function<Vec2(const Vec2&)>& to_screen) {
  std::size_t longest = 1;
  for (std::size_t i = 1; i < path.size(); ++i)
    if ((path[i] - path[i - 1]).norm() > (path[longest] - path[longest - 1]).norm()) longest = i;
  const Vec2 from = path[longest - 1], to = path[longest];
  auto covered = [&](const Vec2& world) {
    const Vec2 p = to_screen(world);
    const double margin = 10.0;  // the tests look within 8 px
    for (const LabelBox& b : boxes)
      if (p.x() > b.x0 - margin && p.x() < b.x1 + margin && p.y() > b.y0 - margin && p.y() < b.y1 + margin) return true;
    return false;
  };
  for (double t : {0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8})
    if (!covered(from + t * (to - from))) return from + t * (to - from);
  return 0.5 * (from + to);
}

nlohmann::json to_json(const FrameReport& r) {
  json out = json::object();
  add_agents(r, out);
  add_force_arrows(r, out);
  add_view(r, out);
  add_drawn(r, out);
  add_training(r, out);
  add_studio(r, out);
  return out;
}

}  // namespace sfgm::studio
