#include "core/sim/crowd_neighbours.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/branchless.hpp"

namespace sfgm {
namespace {

// The reach tests widen every bound by this share and by margin_m_: far above the rounding of
// the distances, products and sums the terms test, so a pair the terms act on always passes.
constexpr double kRelativeSlack = 1e-6;
// Cells about half a person's reach wide; never more than this many cells per person (an area
// far larger than the crowd gets coarser cells, not more of them).
constexpr int kCellsPerPerson = 4;
constexpr int kMinCells = 64;

bool finite(const SocialAgent& a) {
  return std::isfinite(a.position.x()) && std::isfinite(a.position.y()) && std::isfinite(a.velocity.x()) &&
         std::isfinite(a.velocity.y()) && std::isfinite(a.radius_m);
}

// The cell column (or row) of coordinate v; outside the grid, its border cell. One function
// for placing people and for the cells a search covers, so a person within a searched range
// is always in one of its cells (the rounding is monotone).
int cell_index(double v, double origin, double inverse, int count) {
  const double f = std::floor((v - origin) * inverse);
  return f >= count - 1 ? count - 1 : f > 0.0 ? static_cast<int>(f) : 0;
}

// Insertion sort: a person's upper neighbours are a handful, gathered nearly in order.
void sort_small(int* v, std::size_t count) {
  for (std::size_t k = 1; k < count; ++k) {
    const int x = v[k];
    std::size_t m = k;
    for (; m > 0 && v[m - 1] > x; --m) v[m] = v[m - 1];
    v[m] = x;
  }
}

}  // namespace

bool CrowdNeighbours::may_interact(const Agent& a, const Agent& b, double clearance_m, double margin_m) {
  // Within reach of each other: the repulsion's cut-off, the headway's and the face-off's.
  const double dx = a.x - b.x, dy = a.y - b.y;
  const double reach = (a.radius_m + b.radius_m + std::max(a.reach_m, b.reach_m)) * (1.0 + kRelativeSlack) + margin_m;
  const unsigned near = as_bit(!(dx * dx + dy * dy > reach * reach));
  // Or their look-ahead boxes come within the wanted gap: if they close in below it within the
  // horizon, both are in their boxes at that moment. Written `!(... > ...)` so a state that is
  // not finite passes (it never gets here: build() lists all pairs then). No early return: in
  // a crowd, which way a test goes is unpredictable, and a mispredicted branch costs more
  // than the whole test.
  const double w = a.radius_m + b.radius_m + clearance_m + margin_m;
  const unsigned boxes = as_bit(!(a.low_x - b.high_x > w)) & as_bit(!(b.low_x - a.high_x > w)) &
                         as_bit(!(a.low_y - b.high_y > w)) & as_bit(!(b.low_y - a.high_y > w));
  return (near | boxes) != 0;
}

bool CrowdNeighbours::may_interact(std::size_t i, std::size_t j) const {
  return may_interact(agents_[i], agents_[j], clearance_m_, margin_m_);
}

void CrowdNeighbours::describe(const std::vector<SocialAgent>& people, const std::vector<double>& speed_bound_mps,
                               const PedestrianModel& m) {
  const std::size_t n = people.size();
  agents_.resize(n);
  clearance_m_ = std::max(0.0, m.person_passing_clearance_m);
  const double horizon_s = std::max(0.0, m.anticipation_horizon_s);
  const double fixed_reach_m =
      std::max({0.0, social_detail::kRepulsionCutoffRanges * m.person_range_m, m.face_off_range_m});
  largest_radius_m_ = largest_reach_m_ = sweep_x_m_ = sweep_y_m_ = 0.0;
  double extent_m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const SocialAgent& p = people[i];
    Agent& a = agents_[i];
    a.x = p.position.x();
    a.y = p.position.y();
    a.radius_m = std::max(0.0, p.radius_m);
    const double speed = i < speed_bound_mps.size() ? std::abs(speed_bound_mps[i]) : 0.0;
    a.reach_m = std::max(fixed_reach_m, std::max(0.0, m.headway_time_s) * speed);
    const double end_x = a.x + horizon_s * p.velocity.x(), end_y = a.y + horizon_s * p.velocity.y();
    a.low_x = std::min(a.x, end_x), a.high_x = std::max(a.x, end_x);
    a.low_y = std::min(a.y, end_y), a.high_y = std::max(a.y, end_y);
    a.index = static_cast<int>(i);
    largest_radius_m_ = std::max(largest_radius_m_, a.radius_m);
    largest_reach_m_ = std::max(largest_reach_m_, a.reach_m);
    sweep_x_m_ = std::max(sweep_x_m_, a.high_x - a.low_x);
    sweep_y_m_ = std::max(sweep_y_m_, a.high_y - a.low_y);
    extent_m = std::max({extent_m, std::abs(a.x), std::abs(a.y), std::abs(end_x), std::abs(end_y), a.reach_m});
  }
  margin_m_ = kRelativeSlack * (1.0 + extent_m);
}

void CrowdNeighbours::fill_grid(const Bounds& area) {
  const std::size_t n = agents_.size();
  const double width = std::max(area.max.x() - area.min.x(), 1e-3);
  const double height = std::max(area.max.y() - area.min.y(), 1e-3);
  cell_m_ = std::max(0.5 * (2.0 * largest_radius_m_ + largest_reach_m_), 0.5);
  const double most = std::max<double>(kMinCells, kCellsPerPerson * static_cast<double>(n));
  if (width / cell_m_ * (height / cell_m_) > most) cell_m_ = std::sqrt(width * height / most);
  columns_ = std::max(1, static_cast<int>(std::ceil(width / cell_m_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height / cell_m_)));
  origin_x_ = area.min.x();
  origin_y_ = area.min.y();
  inverse_cell_ = 1.0 / cell_m_;
  // A counting sort by cell: stable, so each cell holds its people in ascending order.
  cell_begin_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_) + 1, 0);
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = cell_index(agents_[i].y, origin_y_, inverse_cell_, rows_) * columns_ +
                  cell_index(agents_[i].x, origin_x_, inverse_cell_, columns_);
    ++cell_begin_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (std::size_t c = 1; c < cell_begin_.size(); ++c) cell_begin_[c] += cell_begin_[c - 1];
  sorted_.resize(n);
  found_.assign(cell_begin_.begin(), cell_begin_.end() - 1);  // each cell's next free place
  for (std::size_t i = 0; i < n; ++i)
    sorted_[static_cast<std::size_t>(found_[static_cast<std::size_t>(cell_of_[i])]++)] = agents_[i];
}

std::size_t CrowdNeighbours::gather_upper(std::size_t i, int* out) const {
  std::size_t count = 0;
  const Agent& a = agents_[i];
  // Everyone the test can pass lies in this box: within the largest reach, or with a box that
  // can come within the widest gap of his box (its person is at most the widest sweep from it).
  const double m = margin_m_;
  const double reach =
      (a.radius_m + largest_radius_m_ + std::max(a.reach_m, largest_reach_m_)) * (1.0 + kRelativeSlack) + m;
  const double wide = a.radius_m + largest_radius_m_ + clearance_m_ + m;
  const double x0 = std::min(a.x - reach, a.low_x - wide - sweep_x_m_) - m;
  const double x1 = std::max(a.x + reach, a.high_x + wide + sweep_x_m_) + m;
  const double y0 = std::min(a.y - reach, a.low_y - wide - sweep_y_m_) - m;
  const double y1 = std::max(a.y + reach, a.high_y + wide + sweep_y_m_) + m;
  const int c0 = cell_index(x0, origin_x_, inverse_cell_, columns_);
  const int c1 = cell_index(x1, origin_x_, inverse_cell_, columns_);
  const int r0 = cell_index(y0, origin_y_, inverse_cell_, rows_);
  const int r1 = cell_index(y1, origin_y_, inverse_cell_, rows_);
  const int self = static_cast<int>(i);
  for (int row = r0; row <= r1; ++row) {
    const std::size_t first = static_cast<std::size_t>(row * columns_ + c0);
    const std::size_t last = static_cast<std::size_t>(row * columns_ + c1) + 1;
    for (int k = cell_begin_[first]; k < cell_begin_[last]; ++k) {
      // Written always, kept when it passes (no branch, as in may_interact).
      const Agent& b = sorted_[static_cast<std::size_t>(k)];
      out[count] = b.index;
      count += as_bit(b.index > self) & as_bit(may_interact(a, b, clearance_m_, m));
    }
  }
  sort_small(out, count);
  return count;
}

void CrowdNeighbours::list_all_pairs() {
  const std::size_t n = agents_.size();
  upper_begin_.resize(n + 1);
  upper_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    upper_begin_[i] = static_cast<int>(upper_.size());
    for (std::size_t j = i + 1; j < n; ++j) upper_.push_back(static_cast<int>(j));
  }
  upper_begin_[n] = static_cast<int>(upper_.size());
}

void CrowdNeighbours::list_lower() {
  // Transposed from the upper lists: i ascending, so each lower list comes out ascending too,
  // and the lists are symmetric by construction.
  const std::size_t n = agents_.size();
  lower_begin_.assign(n + 1, 0);
  for (int j : upper_) ++lower_begin_[static_cast<std::size_t>(j) + 1];
  for (std::size_t i = 1; i <= n; ++i) lower_begin_[i] += lower_begin_[i - 1];
  lower_.resize(upper_.size());
  cursor_.assign(lower_begin_.begin(), lower_begin_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (int slot = upper_begin_[i]; slot < upper_begin_[i + 1]; ++slot) {
      const auto j = static_cast<std::size_t>(upper_[static_cast<std::size_t>(slot)]);
      lower_[static_cast<std::size_t>(cursor_[j]++)] = {static_cast<int>(i), slot};
    }
}

void CrowdNeighbours::build(const std::vector<SocialAgent>& people, const std::vector<double>& speed_bound_mps,
                            const PedestrianModel& model, const Bounds& area, NeighbourSearch search) {
  describe(people, speed_bound_mps, model);
  const bool all_finite = std::all_of(people.begin(), people.end(), finite);
  if (search == NeighbourSearch::all_pairs || !all_finite) {
    list_all_pairs();
  } else {
    fill_grid(area);
    const std::size_t n = agents_.size();
    upper_begin_.resize(n + 1);
    upper_.clear();
    found_.resize(n + 1);  // room for everyone gathered round one person
    for (std::size_t i = 0; i < n; ++i) {
      upper_begin_[i] = static_cast<int>(upper_.size());
      const std::size_t count = gather_upper(i, found_.data());
      upper_.insert(upper_.end(), found_.begin(), found_.begin() + static_cast<std::ptrdiff_t>(count));
    }
    upper_begin_[n] = static_cast<int>(upper_.size());
  }
  list_lower();
}

}  // namespace sfgm
