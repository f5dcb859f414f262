// --info: what the studio shows, as JSON, for the GUI tests and scripts (frame, camera,
// layers, probes where a layer's colour must be, labels, menus, the status line).
#include <imgui.h>

#include <nlohmann/json.hpp>
#include <variant>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {
namespace {

const char* training_phase_name(TrainingPhase p) {
  switch (p) {
    case TrainingPhase::idle:
      return "idle";
    case TrainingPhase::running:
      return "running";
    case TrainingPhase::paused:
      return "paused";
    case TrainingPhase::finished:
      return "finished";
  }
  return "?";
}

}  // namespace

nlohmann::json Studio::info() const {
  const ShownEpisode s = shown();
  const Frame& f = *s.frame;
  const Vec2 px = camera_.world_to_screen(f.robot.position);
  const render::ScreenRect& vp = camera_.viewport();
  auto color = [](const Color& c) { return nlohmann::json::array({c.r, c.g, c.b, c.a}); };
  const SceneLayers& l = settings_.layers;
  const TrainingPlots& plots = training_.plots;
  const ShownReward reward = shown_reward(s);
  nlohmann::json inspector_json = {
      {"reward_into_total", reward.into != nullptr ? nlohmann::json(reward.into->total()) : nlohmann::json()},
      {"reward_from_total", reward.from != nullptr ? nlohmann::json(reward.from->total()) : nlohmann::json()},
      {"preview", s.preview}};
  nlohmann::json arrows = nlohmann::json::object();
  for (const ForceArrow& a : force_arrows(f, settings_.layers, scene_view()))
    arrows[force_term_name(a.term)] = {{"length_m", (a.tip - a.from).norm()},
                                       {"newtons", a.newtons},
                                       {"velocity_mps", a.velocity_mps},
                                       {"cut", a.cut}};
  // Screen points where a layer's colour must be, for the tests' pixel checks.
  auto probe = [&](const Vec2& world, const Color& c) {
    const Vec2 p = camera_.world_to_screen(world);
    return nlohmann::json{{"px", {p.x(), p.y()}}, {"color", color(c)}};
  };
  nlohmann::json probes = {{"goal", probe(s.scenario->goal.position, palette_.goal)}};
  if (s.global_path != nullptr && s.global_path->size() > 1) {
    // Halfway along the path's longest segment, clear of the robot.
    std::size_t longest = 1;
    for (std::size_t i = 1; i < s.global_path->size(); ++i)
      if (((*s.global_path)[i] - (*s.global_path)[i - 1]).norm() >
          ((*s.global_path)[longest] - (*s.global_path)[longest - 1]).norm())
        longest = i;
    // Halfway if no label covers it there, else the nearest of a few points along it that none covers.
    const Vec2 from = (*s.global_path)[longest - 1], to = (*s.global_path)[longest];
    auto covered = [&](const Vec2& world) {
      const Vec2 p = camera_.world_to_screen(world);
      const double margin = 10.0;  // the tests look within 8 px
      for (const LabelBox& b : label_boxes_)
        if (p.x() > b.x0 - margin && p.x() < b.x1 + margin && p.y() > b.y0 - margin && p.y() < b.y1 + margin)
          return true;
      return false;
    };
    Vec2 at = 0.5 * (from + to);
    for (double t : {0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8})
      if (!covered(from + t * (to - from))) {
        at = from + t * (to - from);
        break;
      }
    probes["global_path"] = probe(at, palette_.global_path);
  }
  if (f.local_goal.norm() > 0.0) {
    Color marker = palette_.global_path;
    marker.a = 1.0f;  // the aim point's disc is opaque
    probes["local_goal"] = probe(f.local_goal, marker);
  }
  // The longest of the people's own force arrows (drawn with the people-forces layer on), at
  // two thirds of its length, and the hand of drag to perturb where it pulls.
  nlohmann::json label_boxes = nlohmann::json::array();  // each label's box, pixels: x0, y0, x1, y1
  nlohmann::json label_kinds = nlohmann::json::array();  // what each one names: agent, zone, force, ...
  for (const LabelBox& b : label_boxes_) {
    label_boxes.push_back({b.x0, b.y0, b.x1, b.y1});
    label_kinds.push_back(label_kind_name(b.kind));
  }
  nlohmann::json people_arrows = nlohmann::json::array();
  const PersonForceArrow* longest_arrow = nullptr;
  const std::vector<PersonForceArrow> person_arrows = people_force_arrows(f, scene_view());
  for (const PersonForceArrow& a : person_arrows) {
    people_arrows.push_back({{"person", a.person}, {"term", person_force_name(a.term)}, {"mps2", a.mps2}});
    if (longest_arrow == nullptr || (a.tip - a.from).norm() > (longest_arrow->tip - longest_arrow->from).norm())
      longest_arrow = &a;
  }
  if (longest_arrow != nullptr)
    probes["person_force"] = probe(longest_arrow->from + (2.0 / 3.0) * (longest_arrow->tip - longest_arrow->from),
                                   palette_.people_forces[static_cast<std::size_t>(longest_arrow->term)]);
  nlohmann::json hand_json = nullptr;
  if (f.hand) {
    const Hand& h = *f.hand;
    probes["hand"] = probe(h.target_m, palette_.hand);  // the dot where the agent is pulled
    hand_json = {{"agent", h.agent == Hand::Agent::partner ? "partner" : "person"},
                 {"person", h.person},
                 {"target_m", {h.target_m.x(), h.target_m.y()}}};
  }
  for (const Obstacle& o : s.scenario->obstacles)
    if (const auto* wall = std::get_if<WallObstacle>(&o); wall != nullptr && wall->points.size() > 1) {
      probes["wall"] = probe(0.5 * (wall->points[0] + wall->points[1]), palette_.wall);
      break;
    }
  const Vec2 b0 = camera_.world_to_screen(s.scenario->bounds.min), b1 = camera_.world_to_screen(s.scenario->bounds.max);
  nlohmann::json legend = nullptr;
  nlohmann::json legend_names = nlohmann::json::array();  // the legend's entries by name
  const std::vector<LegendEntry> ghost_entries = overlay_options().ghosts;
  if (settings_.show_legend && !edit_->active()) {
    legend = {vp.x, vp.y + vp.height - legend_strip_height(settings_.layers, vp.width, ghost_entries), vp.x + vp.width,
              vp.y + vp.height};
    for (const LegendEntry& e : legend_entries(settings_.layers, palette_, ghost_entries))
      legend_names.push_back(e.name);
  }
  nlohmann::json episode_labels = nlohmann::json::array();
  for (const SessionEpisode& e : episodes_) episode_labels.push_back(e.label);
  nlohmann::json help_json = nlohmann::json::array();
  for (const HelpRow& r : help_rows_shown_) help_json.push_back({r.keys, r.what});
  nlohmann::json plots_json = nlohmann::json::object();
  for (const auto& [title, p] : plots_drawn_)
    plots_json[title] = {{"points", p.points},   {"y_labels", p.y_labels}, {"x_labels", p.x_labels},
                         {"y_range", p.y_range}, {"area_px", p.area_px},   {"title_px", p.title_px}};
  nlohmann::json export_info = nullptr;
  if (export_) {
    const ExportProgress p = export_->job->progress();
    export_info = {{"output", export_->job->plan().output.string()},
                   {"submitted", p.submitted},
                   {"encoded", p.encoded},
                   {"total", p.total},
                   {"cancel_px", export_cancel_px_}};
  }
  nlohmann::json people_m = nlohmann::json::array(), people_r = nlohmann::json::array();
  for (const AgentState& p : f.people) {
    people_m.push_back({p.position.x(), p.position.y()});
    people_r.push_back(p.radius_m);
  }
  nlohmann::json arrow_segments = nlohmann::json::object();  // each force arrow's shaft, pixels
  if (settings_.layers.forces)
    for (const ForceArrow& a : force_arrows(f, settings_.layers, scene_view())) {
      const Vec2 a0 = camera_.world_to_screen(a.from), a1 = camera_.world_to_screen(a.tip);
      arrow_segments[force_term_name(a.term)] = {a0.x(), a0.y(), a1.x(), a1.y()};
    }
  return {{"source", view_.source == ViewSource::live      ? "live"
                     : view_.source == ViewSource::episode ? "episode"
                                                           : "training"},
          {"cursor", view_.cursor},
          {"episode", view_.episode},
          {"frame_index", f.index},
          {"time_s", f.time_s},
          {"frame_count", s.frame_count},
          {"robot", {{"x", f.robot.position.x()}, {"y", f.robot.position.y()}, {"heading_rad", f.robot.heading_rad}}},
          {"robot_px", {px.x(), px.y()}},
          {"partner_m", {f.partner.position.x(), f.partner.position.y()}},
          {"people_m", people_m},
          {"agent_radii_m", {{"robot", f.robot.radius_m}, {"partner", f.partner.radius_m}, {"people", people_r}}},
          {"arrow_segments_px", arrow_segments},
          {"camera",
           {{"center", {camera_.center().x(), camera_.center().y()}},
            {"pixels_per_m", camera_.pixels_per_m()},
            {"viewport", {vp.x, vp.y, vp.width, vp.height}}}},
          {"display", {ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y}},
          {"layers",
           {{"forces", l.forces},
            {"lrf", l.lrf},
            {"proxemics", l.proxemics},
            {"ellipse", l.interaction_ellipse},
            {"zones", l.state_zones},
            {"trails", l.trails},
            {"path", l.path},
            {"people_forces", l.people_forces}}},
          {"palette",
           {{"background", color(palette_.background)},
            {"robot", color(palette_.robot)},
            {"lrf_ray", color(palette_.lrf_ray)},
            {"lrf_hit", color(palette_.lrf_hit_obstacle)}}},
          {"training",
           {{"episodes_plotted", plots.returns.size()},
            {"returns", plots.returns},
            {"success_rate", plots.success_rate},
            {"epsilon", plots.epsilon},
            {"steps", plots.steps}}},
          {"scan_beams", f.scan.ranges_m.size()},
          {"scenario", s.scenario->name},
          {"live_scenario", live_->scenario().name},
          {"live_seed", live_->seed()},
          {"editor_scenario", edit_->session().scenario().name},
          {"editor", edit_->info()},
          {"edit_mode", edit_->active()},
          {"paused", steps_.paused()},
          {"speed", steps_.speed()},
          {"episodes", episodes_.size()},
          {"help_rows", help_json},
          {"hovered", hovered_},
          {"menu_open", open_menu_},
          {"status_line", status_line_},
          {"force_plot_frames", force_plot_frames_},
          {"episode_labels", episode_labels},
          {"zone_labels", zone_labels_},
          {"label_boxes", label_boxes},
          {"label_kinds", label_kinds},
          {"global_path_points", s.global_path != nullptr ? s.global_path->size() : 0},
          {"probes", probes},
          {"bounds_px", {b0.x(), b1.y(), b1.x(), b0.y()}},
          {"legend_px", legend},
          {"legend", legend_names},
          {"arrows", arrows},
          {"people_arrows", people_arrows},
          {"people_forces_frames", f.people_forces.size()},
          {"hand", hand_json},
          {"outcome", outcome_},
          {"outcome_px", outcome_.empty() ? nlohmann::json(nullptr) : nlohmann::json(outcome_banner_px(s))},
          {"inspector", inspector_json},
          {"file_dialog", prompt_.dialog ? file_dialog_info(*prompt_.dialog) : nlohmann::json(nullptr)},
          {"export", export_info},
          {"ghosts", ghosts_info()},
          {"compare_best", compare_info()},
          {"compare_frames",
           compare_end() == static_cast<std::size_t>(-1) ? nlohmann::json("all") : nlohmann::json(compare_end())},
          {"simulation_panel",
           {{"status", live_frame_text(*live_, live_cursor()).status},
            {"time", live_frame_text(*live_, live_cursor()).time}}},
          {"plots", plots_json},
          {"compact_panels", compact_panels()},
          {"compact_open", compact_open_},
          {"drag", drag_ ? drag_->name : std::string()},
          {"perturbed_steps", live_->perturbed_steps()},
          {"notice", now_s_ < notice_until_s_ ? notice_ : std::string()},
          {"title", window_title_},
          {"training_phase", training_phase_name(training_.phase_seen)},
          {"training_run", training_.run},
          {"driving", policies_.in_use.name},
          {"follow_robot", settings_.follow_robot},
          {"loop_playback", settings_.loop_playback},
          {"pause_on_collision", settings_.pause_on_collision},
          {"q_source", training_.active() ? std::string("training in progress") : shown_learner().second},
          {"unsaved_prompt", ask_unsaved_ == UnsavedAsk::quit           ? "quit"
                             : ask_unsaved_ == UnsavedAsk::new_training ? "new_training"
                                                                        : ""},
          {"training_done", plots.summaries.size()},
          {"training_kept", training_.worker.recordings().size()},
          {"training_kept_bytes", training_.worker.recordings_bytes()},
          {"training_playing", training_.playing_acked ? nlohmann::json(nullptr)
                                                       : nlohmann::json(episodes_[training_.playing_episode].label)}};
}

}  // namespace sfgm::studio
