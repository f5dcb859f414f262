#include "editor/editor_session.hpp"

#include <algorithm>
#include <cmath>

#include "core/io/scenario_io.hpp"
#include "editor/tidy_lengths.hpp"

namespace sfgm::editor {
namespace {

constexpr double kMinSize_m = 0.05;       // smaller drags are clicks, not shapes
constexpr double kSameVertex_m = 1e-6;    // a repeated click (the second of a double click)
constexpr double kCloseOnFirst_m = 0.15;  // clicking the first vertex again closes the shape
constexpr double kPartnerBehind_m = 1.8;  // as the templates place it (templates.cpp)

bool contains(const Selection& s, const ItemRef& item) { return std::find(s.begin(), s.end(), item) != s.end(); }

}  // namespace

EditorSession::EditorSession() { open(Scenario{}, ""); }

void EditorSession::open(const Scenario& scenario, const std::string& path) {
  working_ = scenario;
  undo_.reset(scenario);
  path_ = path;
  saved_json_ = scenario_to_json(scenario);
  gesture_ = Gesture::none;
  vertices_.clear();
  selection.clear();
  after_change();
}

void EditorSession::mark_saved(const std::string& path) {
  path_ = path;
  saved_json_ = scenario_to_json(undo_.current());
  dirty_ = false;
}

bool EditorSession::commit() {
  tidy_lengths(working_);
  if (!undo_.commit(working_)) return false;
  after_change();
  return true;
}

void EditorSession::revert() { working_ = undo_.current(); }

bool EditorSession::undo() {
  if (busy()) cancel();
  if (!undo_.can_undo()) return false;
  working_ = undo_.undo();
  after_change();
  return true;
}

bool EditorSession::redo() {
  if (busy()) cancel();
  if (!undo_.can_redo()) return false;
  working_ = undo_.redo();
  after_change();
  return true;
}

void EditorSession::after_change() {
  ++revision_;
  dirty_ = scenario_to_json(undo_.current()) != saved_json_;
  selection.erase(std::remove_if(selection.begin(), selection.end(),
                                 [this](const ItemRef& item) { return !item_exists(working_, item); }),
                  selection.end());
  validation_ = validate_for_editing(undo_.current());
}

void EditorSession::set_tool(Tool tool) {
  if (busy()) cancel();
  tool_ = tool;
}

void EditorSession::add_obstacle(Obstacle obstacle) {
  working_.obstacles.push_back(std::move(obstacle));
  if (commit()) selection = {ItemRef{ItemKind::obstacle, working_.obstacles.size() - 1, 0}};
}

std::string EditorSession::next_person_name() const {
  for (std::size_t n = working_.people.size() + 1;; ++n) {
    const std::string name = "person " + std::to_string(n);
    if (std::none_of(working_.people.begin(), working_.people.end(),
                     [&](const PersonSpec& p) { return p.name == name; }))
      return name;
  }
}

Vec2 EditorSession::selection_pivot() const {
  Vec2 sum(0, 0);
  for (const ItemRef& item : selection) sum += item_position(working_, item);
  return selection.empty() ? sum : Vec2(sum / static_cast<double>(selection.size()));
}

void EditorSession::pointer_down(const Vec2& world, Modifiers m, double tol) {
  const Vec2 p = snap.apply(world);
  refusal_.clear();
  const bool places_agent =
      tool_ == Tool::robot || tool_ == Tool::goal || tool_ == Tool::partner || tool_ == Tool::person;
  const Bounds& b = working_.bounds;
  if (places_agent && (p.x() < b.min.x() || p.y() < b.min.y() || p.x() > b.max.x() || p.y() > b.max.y())) {
    refusal_ = std::string(tool_name(tool_)) + ": outside the bounds, nothing placed";
    return;
  }
  cursor_ = p;
  press_ = p;
  switch (tool_) {
    case Tool::select: {
      const auto hit = hit_test(working_, world, tol);
      if (!hit) {
        if (!m.shift) selection.clear();
        gesture_ = Gesture::box_select;
        press_ = world;
        break;
      }
      if (m.shift) {
        if (contains(selection, *hit))
          selection.erase(std::find(selection.begin(), selection.end(), *hit));
        else
          selection.push_back(*hit);
      } else if (!contains(selection, *hit)) {
        selection = {*hit};
      }
      if (selection.empty()) break;
      gesture_ = m.ctrl ? Gesture::rotating : Gesture::moving;
      pivot_ = selection_pivot();
      if (m.ctrl) press_ = world;
      break;
    }
    case Tool::rectangle:
    case Tool::circle:
    case Tool::bounds:
      gesture_ = Gesture::shape;
      break;
    case Tool::robot: {
      // A partner still where a new scenario put it (1.8 m behind the robot) goes with the
      // robot; one the user placed stays put.
      const Pose& r = working_.robot_start;
      partner_follows_ =
          (working_.partner.start - (r.position - kPartnerBehind_m * unit_from_angle(r.heading_rad))).norm() < 1e-6;
      working_.robot_start.position = p;
      if (partner_follows_) working_.partner.start = p - kPartnerBehind_m * unit_from_angle(r.heading_rad);
      gesture_ = Gesture::shape;
      break;
    }
    case Tool::goal:
      working_.goal.position = p;
      gesture_ = Gesture::shape;
      break;
    case Tool::partner:
      working_.partner.start = p;
      gesture_ = Gesture::shape;
      break;
    case Tool::polygon:
    case Tool::wall:
    case Tool::person: {
      if (tool_ == Tool::person && vertices_.empty() && person_kind != PersonKind::route) {
        PersonSpec person;
        person.name = next_person_name();
        person.kind = person_kind;
        person.start = p;
        person.speed_mps = person_speed_mps;
        working_.people.push_back(person);
        if (commit()) selection = {ItemRef{ItemKind::person, working_.people.size() - 1, 0}};
        break;
      }
      if (!vertices_.empty() && (vertices_.back() - p).norm() < kSameVertex_m) break;
      if (tool_ != Tool::person && vertices_.size() >= 3 && (vertices_.front() - p).norm() < kCloseOnFirst_m) {
        finish_vertices(true);
        break;
      }
      vertices_.push_back(p);
      break;
    }
    case Tool::eraser: {
      gesture_ = Gesture::erasing;
      if (const auto hit = hit_test(working_, world, tol)) erase_items(working_, {*hit});
      break;
    }
  }
}

void EditorSession::pointer_move(const Vec2& world) {
  const Vec2 p = snap.apply(world);
  cursor_ = p;
  switch (gesture_) {
    case Gesture::moving: {
      const Vec2 delta = p - snap.apply(press_);
      working_ = undo_.current();
      for (const ItemRef& item : selection) translate_item(working_, item, delta);
      break;
    }
    case Gesture::rotating: {
      if ((world - pivot_).norm() < 1e-9 || (press_ - pivot_).norm() < 1e-9) break;
      double angle = wrap_angle(angle_of(world - pivot_) - angle_of(press_ - pivot_));
      if (snap.enabled) angle = std::round(angle / (kPi / 36.0)) * (kPi / 36.0);  // 5 degrees
      working_ = undo_.current();
      for (const ItemRef& item : selection) rotate_item(working_, item, pivot_, angle);
      break;
    }
    case Gesture::shape:
      if (tool_ == Tool::robot && (world - working_.robot_start.position).norm() > kMinSize_m) {
        double heading = angle_of(world - working_.robot_start.position);
        // With snap on the heading snaps to 5 degrees like rotations, so a drag due east
        // gives exactly 0 (not -0.6 deg from a pixel of slack); + 0.0 turns -0 into 0.
        if (snap.enabled) heading = std::round(heading / (kPi / 36.0)) * (kPi / 36.0) + 0.0;
        working_.robot_start.heading_rad = wrap_angle(heading) + 0.0;
        if (partner_follows_)
          working_.partner.start = working_.robot_start.position - kPartnerBehind_m * unit_from_angle(heading);
      }
      if (tool_ == Tool::goal && (p - working_.goal.position).norm() > kMinSize_m)
        working_.goal.radius_m = snap.apply((p - working_.goal.position).norm());
      if (tool_ == Tool::partner) working_.partner.start = p;
      break;
    case Gesture::erasing:
      if (const auto hit = hit_test(working_, world, 0.05)) erase_items(working_, {*hit});
      break;
    case Gesture::box_select:
    case Gesture::none:
      break;
  }
  if (gesture_ != Gesture::rotating && gesture_ != Gesture::box_select)
    cursor_ = p;
  else
    cursor_ = world;
}

void EditorSession::pointer_up(const Vec2& world) {
  pointer_move(world);
  const Vec2 p = snap.apply(world);
  const Gesture g = gesture_;
  gesture_ = Gesture::none;
  switch (g) {
    case Gesture::moving:
    case Gesture::rotating:
    case Gesture::erasing:
      commit();
      break;
    case Gesture::box_select:
      for (const ItemRef& item : items_in_box(working_, press_, world))
        if (!contains(selection, item)) selection.push_back(item);
      break;
    case Gesture::shape: {
      const Vec2 lo = press_.cwiseMin(p), hi = press_.cwiseMax(p);
      if (tool_ == Tool::rectangle && (hi - lo).minCoeff() >= kMinSize_m) {
        BoxObstacle box;
        box.center = 0.5 * (lo + hi);
        box.half_extents_m = 0.5 * (hi - lo);
        add_obstacle(box);
      } else if (tool_ == Tool::circle && (p - press_).norm() >= kMinSize_m) {
        add_obstacle(CircleObstacle{press_, snap.apply((p - press_).norm())});
      } else if (tool_ == Tool::bounds && (hi - lo).minCoeff() >= kMinSize_m) {
        working_.bounds = {lo, hi};
        commit();
      } else if (tool_ == Tool::robot || tool_ == Tool::goal || tool_ == Tool::partner) {
        commit();
        selection = {ItemRef{tool_ == Tool::robot  ? ItemKind::robot
                             : tool_ == Tool::goal ? ItemKind::goal
                                                   : ItemKind::partner,
                             0, 0}};
      }
      break;
    }
    case Gesture::none:
      break;
  }
}

void EditorSession::double_click(const Vec2& /*world*/) { finish(); }

void EditorSession::finish() { finish_vertices(false); }

void EditorSession::finish_vertices(bool closed) {
  if (vertices_.empty()) return;
  std::vector<Vec2> v = std::move(vertices_);
  vertices_.clear();
  if (tool_ == Tool::polygon && v.size() >= 3) {
    add_obstacle(PolygonObstacle{v});
  } else if (tool_ == Tool::wall && v.size() >= 2) {
    add_obstacle(WallObstacle{v, closed && v.size() >= 3});
  } else if (tool_ == Tool::person) {
    PersonSpec person;
    person.name = next_person_name();
    person.start = v.front();
    person.waypoints.assign(v.begin() + 1, v.end());
    person.kind = person.waypoints.empty() ? PersonKind::static_person : PersonKind::route;
    person.speed_mps = person_speed_mps;
    person.loop = person_loop && !person.waypoints.empty();
    keep_single_waypoint_loop(person);  // one waypoint: back and forth, not a loop silently dropped
    working_.people.push_back(person);
    if (commit()) selection = {ItemRef{ItemKind::person, working_.people.size() - 1, 0}};
  }
}

void EditorSession::cancel() {
  if (gesture_ != Gesture::none) {
    gesture_ = Gesture::none;
    working_ = undo_.current();
    return;
  }
  if (!vertices_.empty()) {
    vertices_.clear();
    return;
  }
  selection.clear();
}

void EditorSession::erase_selection() {
  if (selection.empty()) return;
  erase_items(working_, selection);
  selection.clear();
  commit();
}

void EditorSession::nudge(const Vec2& d) {
  if (selection.empty()) return;
  for (const ItemRef& item : selection) translate_item(working_, item, d);
  commit();
}

void EditorSession::rotate_selection(double a) {
  if (selection.empty()) return;
  const Vec2 pivot = selection_pivot();
  for (const ItemRef& item : selection) rotate_item(working_, item, pivot, a);
  commit();
}

ToolPreview EditorSession::preview() const {
  ToolPreview out;
  if (!vertices_.empty()) {
    out.polyline = vertices_;
    out.polyline.push_back(cursor_);
  }
  if (gesture_ == Gesture::box_select) {
    out.rectangle = std::make_pair(press_, cursor_);
    out.selecting = true;
  }
  if (gesture_ == Gesture::shape) {
    if (tool_ == Tool::rectangle || tool_ == Tool::bounds) out.rectangle = std::make_pair(press_, cursor_);
    if (tool_ == Tool::circle) out.circle = std::make_pair(press_, (cursor_ - press_).norm());
    if (tool_ == Tool::goal) out.circle = std::make_pair(working_.goal.position, working_.goal.radius_m);
    if (tool_ == Tool::robot)
      out.heading = std::make_pair(working_.robot_start.position,
                                   working_.robot_start.position + unit_from_angle(working_.robot_start.heading_rad));
  }
  return out;
}

}  // namespace sfgm::editor
