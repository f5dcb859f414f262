#include "core/sim/narrow_passages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sfgm {
namespace {

constexpr double kSpacing_m = 0.1;  // path samples
// Narrow stretches closer than this are one: a gap shorter than the robot is no room to wait in.
constexpr double kMergeGap_m = 0.6;
// The robot waits when the entrance is this close ahead: far enough back that whoever comes
// out has room to walk round it.
constexpr double kHold_m = 2.0;
// Somebody this far past the far end, coming in, counts as inside.
constexpr double kBeyondEnd_m = 1.0;
// Walking against the path faster than this is coming the other way.
constexpr double kOncoming_mps = 0.2;
// The waiting point: at least this far back from the entrance along the path, this far aside
// at most, keeping this clearance (the P3DX's half diagonal and a margin) from what is beside.
constexpr double kWaitBack_m = 1.2;
constexpr double kWaitAside_m = 1.0;
constexpr double kWaitClearance_m = 0.45;
// Shorter narrow stretches are doors, not corridors: there the people's own give-way rule
// settles who goes first (docs/MODEL.md, "People give way"), and waiting for a stream of
// people through a door would only hold the guide up.
constexpr double kMinCorridor_m = 1.0;
// A robot standing closer than this past a passage's exit blocks whoever comes out.
constexpr double kClearOfExit_m = 1.5;
// A goal direction this much against the path (cosine) is a wish to come the other way.
constexpr double kWantsAgainst = 0.5;
// How far the progress search looks ahead of and behind the last progress, in samples.
constexpr std::size_t kSearchAhead = 40, kSearchBack = 10;

}  // namespace

NarrowPassageLayout measure_narrow_passages(const Path& path, const SightLines& sight, double pass_width_m) {
  NarrowPassageLayout l;
  if (pass_width_m <= 0.0 || path.points.size() < 2) return l;
  double arc = 0.0;
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const Vec2 a = path.points[i - 1], b = path.points[i];
    const double length = (b - a).norm();
    if (length < 1e-9) continue;
    const Vec2 along = (b - a) / length;
    const Vec2 left(-along.y(), along.x());
    for (double s = 0.0; s < length; s += kSpacing_m) {
      const Vec2 p = a + along * s;
      l.samples.push_back(p);
      l.tangents.push_back(along);
      l.arc_m.push_back(arc + s);
      l.width_m.push_back(sight.free_distance(p, left, pass_width_m) + sight.free_distance(p, -left, pass_width_m));
    }
    arc += length;
  }
  for (std::size_t i = 0; i < l.samples.size(); ++i) {
    if (l.width_m[i] >= pass_width_m) continue;
    if (!l.stretches.empty() && l.arc_m[i] - l.stretches.back().to_m < kMergeGap_m)
      l.stretches.back().to_m = l.arc_m[i];
    else
      l.stretches.push_back({l.arc_m[i], l.arc_m[i]});
  }
  return l;
}

NarrowPassages::NarrowPassages(const Path& path, const SightLines& sight, double pass_width_m)
    : NarrowPassages(std::make_shared<const NarrowPassageLayout>(measure_narrow_passages(path, sight, pass_width_m))) {}

NarrowPassages::NarrowPassages(std::shared_ptr<const NarrowPassageLayout> layout)
    : layout_(std::move(layout)), waited_s_(layout_->stretches.size(), 0.0) {}

void NarrowPassages::note_wait(const NarrowStretch& stretch, double dt_s) {
  waited_s_[static_cast<std::size_t>(&stretch - layout_->stretches.data())] += dt_s;
}

std::size_t NarrowPassages::nearest_sample(const Vec2& p, std::size_t from, std::size_t to) const {
  const NarrowPassageLayout& l = *layout_;
  std::size_t best = from;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = from; i < to; ++i) {
    const double d = (l.samples[i] - p).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

bool NarrowPassages::comes_the_other_way(const NarrowStretch& stretch, const AgentState& person,
                                         const Vec2& wants) const {
  const NarrowPassageLayout& l = *layout_;
  const auto first = std::lower_bound(l.arc_m.begin(), l.arc_m.end(), stretch.from_m) - l.arc_m.begin();
  const auto last = std::upper_bound(l.arc_m.begin(), l.arc_m.end(), stretch.to_m + kBeyondEnd_m) - l.arc_m.begin();
  if (first >= last) return false;
  const std::size_t i =
      nearest_sample(person.position, static_cast<std::size_t>(first), static_cast<std::size_t>(last));
  // Inside: no farther from the path than the passage's half width and his own radius.
  const double reach = 0.5 * l.width_m[i] + person.radius_m;
  if ((person.position - l.samples[i]).norm() > reach) return false;
  // Held up by the robot, he slows down before it: his wish still counts.
  return person.velocity.dot(l.tangents[i]) < -kOncoming_mps || wants.dot(l.tangents[i]) < -kWantsAgainst;
}

Vec2 NarrowPassages::waiting_point(const NarrowStretch& stretch, const SightLines& sight) const {
  const NarrowPassageLayout& l = *layout_;
  const double at = std::min(l.arc_m[progress_], stretch.from_m - kWaitBack_m);
  const std::size_t i = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::lower_bound(l.arc_m.begin(), l.arc_m.end(), at) - l.arc_m.begin()));
  const Vec2 p = l.samples[std::min(i, l.samples.size() - 1)];
  const Vec2 t = l.tangents[std::min(i, l.samples.size() - 1)];
  const Vec2 right(t.y(), -t.x());
  const double reach = kWaitAside_m + kWaitClearance_m;
  // Clear all round, not only across the path: a point by a corner would trap the robot there.
  auto clear_all_round = [&](const Vec2& q) {
    for (int k = 0; k < 8; ++k) {
      const double a = k * 0.7853981633974483;  // every 45 degrees
      if (sight.free_distance(q, Vec2(std::cos(a), std::sin(a)), kWaitClearance_m) < kWaitClearance_m) return false;
    }
    return sight.clear(p, q);
  };
  for (const Vec2& side : {right, Vec2(-right)}) {
    const double room = std::min(sight.free_distance(p, side, reach) - kWaitClearance_m, kWaitAside_m);
    for (double aside = room; aside >= 0.5 * kWaitAside_m; aside -= 0.25 * kWaitAside_m)
      if (clear_all_round(p + side * aside)) return p + side * aside;
  }
  return p;  // no room aside: it waits on the path
}

bool NarrowPassages::in_or_at_exit() const {
  const NarrowPassageLayout& l = *layout_;
  if (l.stretches.empty()) return false;
  const double here = l.arc_m[progress_];
  return std::any_of(l.stretches.begin(), l.stretches.end(),
                     [&](const NarrowStretch& s) { return here >= s.from_m && here < s.to_m + kClearOfExit_m; });
}

const NarrowStretch* NarrowPassages::entrance_ahead(const Vec2& robot) {
  const NarrowPassageLayout& l = *layout_;
  if (l.samples.empty()) return nullptr;
  // Tracked with no stretch too: the situation ahead (width_ahead_m, turn_ahead_rad) reads it.
  const std::size_t from = progress_ > kSearchBack ? progress_ - kSearchBack : 0;
  progress_ = nearest_sample(robot, from, std::min(l.samples.size(), progress_ + kSearchAhead));
  if (l.stretches.empty()) return nullptr;
  const double here = l.arc_m[progress_];
  const auto next = std::find_if(l.stretches.begin(), l.stretches.end(), [&](const NarrowStretch& s) {
    return s.to_m > here && s.to_m - s.from_m >= kMinCorridor_m &&
           waited_s_[static_cast<std::size_t>(&s - l.stretches.data())] < kGiveWayPatience_s;
  });
  if (next == l.stretches.end() || next->from_m <= here || next->from_m - here > kHold_m) return nullptr;
  return &*next;
}

std::size_t NarrowPassages::end_of_look(double ahead_m) const {
  const std::vector<double>& arc = layout_->arc_m;
  const double until = arc[progress_] + ahead_m;
  return static_cast<std::size_t>(
      std::upper_bound(arc.begin() + static_cast<std::ptrdiff_t>(progress_), arc.end(), until) - arc.begin());
}

double NarrowPassages::width_ahead_m(double ahead_m) const {
  const std::vector<double>& width = layout_->width_m;
  if (width.empty()) return std::numeric_limits<double>::infinity();
  const std::size_t end = end_of_look(ahead_m);
  return *std::min_element(width.begin() + static_cast<std::ptrdiff_t>(progress_),
                           width.begin() + static_cast<std::ptrdiff_t>(end));
}

double NarrowPassages::turn_ahead_rad(double ahead_m) const {
  const std::vector<Vec2>& tangents = layout_->tangents;
  if (tangents.empty()) return 0.0;
  // The angle between unit tangents falls as their dot product rises: one acos for the lowest.
  const Vec2 here = tangents[progress_];
  double lowest = 1.0;
  for (std::size_t i = progress_ + 1, end = end_of_look(ahead_m); i < end; ++i)
    lowest = std::min(lowest, here.dot(tangents[i]));
  return std::acos(std::max(-1.0, lowest));
}

}  // namespace sfgm
