#pragma once
// What the editor can point at in a Scenario, and the geometric operations on it: hit
// testing (topmost first), box selection, moving, rotating and erasing. Headless.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm::editor {

enum class ItemKind { obstacle, person, waypoint, robot, goal, partner };

struct ItemRef {
  ItemKind kind = ItemKind::obstacle;
  std::size_t index = 0;  // obstacle or person index
  std::size_t sub = 0;    // waypoint index (kind waypoint)
  bool operator==(const ItemRef& o) const { return kind == o.kind && index == o.index && sub == o.sub; }
  bool operator!=(const ItemRef& o) const { return !(*this == o); }
};

using Selection = std::vector<ItemRef>;

// The item under `p` within `tolerance_m`: waypoints, robot, partner, goal, people, then
// obstacles (the last drawn first).
std::optional<ItemRef> hit_test(const Scenario& scenario, const Vec2& p, double tolerance_m);
// Items whose reference point (and, for obstacles, whole outline) lies in the box a-b.
Selection items_in_box(const Scenario& scenario, const Vec2& a, const Vec2& b);
bool item_exists(const Scenario& scenario, const ItemRef& item);

Vec2 item_position(const Scenario& scenario, const ItemRef& item);  // centre / start / point
void translate_item(Scenario& scenario, const ItemRef& item, const Vec2& delta_m);
// Rotates about `pivot` by `angle_rad` (the robot's heading and a box's angle turn too).
void rotate_item(Scenario& scenario, const ItemRef& item, const Vec2& pivot, double angle_rad);
// Erases obstacles, people and waypoints (robot, goal and partner always exist and stay);
// returns how many were erased.
std::size_t erase_items(Scenario& scenario, Selection items);
// Outline drawn around an item to show it selected or flagged.
std::vector<Vec2> item_outline(const Scenario& scenario, const ItemRef& item);

const char* item_kind_name(ItemKind kind);

// A looping route needs two waypoints to close (the simulation walks from the last one back to
// the first). One waypoint with the loop on is a walk back and forth between the start and it:
// the way back is written as a second waypoint at the start, so the loop is kept, not dropped.
// Returns true when it added that waypoint.
bool keep_single_waypoint_loop(PersonSpec& person);

}  // namespace sfgm::editor
