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
// Up to this many people, everyone is listed with everyone: the sums are as cheap as the grid
// would make them, and the lists, which then never change, are kept from step to step.
constexpr std::size_t kSmallCrowd = 24;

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

inline bool CrowdNeighbours::may_interact(const Agent& a, const Agent& b, double clearance_m, double margin_m) {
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
  boxes_.resize(n);
  clearance_m_ = std::max(0.0, m.person_passing_clearance_m);
  const double horizon_s = std::max(0.0, m.anticipation_horizon_s);
  const double fixed_reach_m =
      std::max({0.0, social_detail::kRepulsionCutoffRanges * m.person_range_m, m.face_off_range_m});
  largest_radius_m_ = largest_reach_m_ = 0.0;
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
    largest_radius_m_ = std::max(largest_radius_m_, a.radius_m);
    largest_reach_m_ = std::max(largest_reach_m_, a.reach_m);
    extent_m = std::max({extent_m, std::abs(a.x), std::abs(a.y), std::abs(end_x), std::abs(end_y), a.reach_m});
  }
  margin_m_ = kRelativeSlack * (1.0 + extent_m);
  // Each person's box holds his square of half-width (r + L/2), L the largest reach, and his
  // swept box widened by r + c/2 (c the clearance), both widened by a margin more than the
  // test's. Two people within reach, |p_a - p_b| <= r_a + r_b + max(reach), are within the
  // sum of those half-widths on each axis; two swept boxes within r_a + r_b + c of each other
  // overlap once widened so. So whoever the test can pass, their boxes overlap.
  const double m2 = 2.0 * margin_m_;
  for (std::size_t i = 0; i < n; ++i) {
    const Agent& a = agents_[i];
    const double near = (a.radius_m + 0.5 * largest_reach_m_) * (1.0 + kRelativeSlack) + m2;
    const double wide = a.radius_m + 0.5 * clearance_m_ + m2;
    Box& b = boxes_[i];
    b.low_x = std::min(a.x - near, a.low_x - wide);
    b.low_y = std::min(a.y - near, a.low_y - wide);
    b.high_x = std::max(a.x + near, a.high_x + wide);
    b.high_y = std::max(a.y + near, a.high_y + wide);
    b.index = static_cast<int>(i);
  }
}

// Inline, as may_interact: both run for every box and pair of every step.
inline std::size_t CrowdNeighbours::group_slot(const Box& b, int column, int row) const {
  // 0: the box starts in this cell; 1: in this column, a row below; 2: in this row, a column
  // to the left; 3: below and to the left.
  const std::size_t group = (column == b.column ? 0u : 2u) + (row == b.row ? 0u : 1u);
  return kGroups * static_cast<std::size_t>(row * columns_ + column) + group;
}

void CrowdNeighbours::fill_grid(const Bounds& area) {
  const std::size_t n = boxes_.size();
  const double width = std::max(area.max.x() - area.min.x(), 1e-3);
  const double height = std::max(area.max.y() - area.min.y(), 1e-3);
  // Cells as wide as a standing person's box: a box covers about four of them.
  cell_m_ = std::max(2.0 * largest_radius_m_ + largest_reach_m_, 0.5);
  const double most = std::max<double>(kMinCells, kCellsPerPerson * static_cast<double>(n));
  if (width / cell_m_ * (height / cell_m_) > most) cell_m_ = std::sqrt(width * height / most);
  columns_ = std::max(1, static_cast<int>(std::ceil(width / cell_m_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height / cell_m_)));
  origin_x_ = area.min.x();
  origin_y_ = area.min.y();
  inverse_cell_ = 1.0 / cell_m_;
  // A counting sort of the boxes into every cell each covers, each cell's boxes in four groups
  // by where they start (group_of): a pair is taken in one cell only, the cell of its overlap's
  // low corner, and which groups can meet there is known without a test (pairs_in_cell).
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cell_begin_.assign(kGroups * cells + 1, 0);
  for (Box& b : boxes_) {
    b.column = cell_index(b.low_x, origin_x_, inverse_cell_, columns_);
    b.row = cell_index(b.low_y, origin_y_, inverse_cell_, rows_);
    b.last_column = cell_index(b.high_x, origin_x_, inverse_cell_, columns_);
    b.last_row = cell_index(b.high_y, origin_y_, inverse_cell_, rows_);
    for (int row = b.row; row <= b.last_row; ++row)
      for (int column = b.column; column <= b.last_column; ++column) ++cell_begin_[group_slot(b, column, row) + 1];
  }
  for (std::size_t c = 1; c < cell_begin_.size(); ++c) cell_begin_[c] += cell_begin_[c - 1];
  entries_.resize(static_cast<std::size_t>(cell_begin_.back()));
  cursor_.assign(cell_begin_.begin(), cell_begin_.end() - 1);
  for (const Box& b : boxes_) {
    for (int row = b.row; row <= b.last_row; ++row)
      for (int column = b.column; column <= b.last_column; ++column)
        entries_[static_cast<std::size_t>(cursor_[group_slot(b, column, row)]++)] = b;
  }
}

void CrowdNeighbours::pairs_in_cell(std::size_t cell) {
  // The overlap of two boxes starts in the later of their low-corner cells on each axis
  // (cell_index is monotone): here for a box starting here with any other (groups 0 with 0,
  // 1, 2 and 3), and for a box from below with one from the left (1 with 2); any other two
  // overlap first in a cell below or to the left of this one, where they are taken.
  const int* begin = cell_begin_.data() + kGroups * cell;
  const int here_end = begin[1], below_end = begin[2], left_end = begin[3], last = begin[4];
  // Written always, kept when they overlap (no branch: in a crowd which way a test goes is
  // unpredictable, and a mispredicted branch costs more than the test). list_by_grid made
  // room for every pair of every cell.
  std::size_t found = pairs_found_;
  auto consider = [&](const Box& a, const Box& b) {
    const unsigned overlap = as_bit(a.low_x <= b.high_x) & as_bit(b.low_x <= a.high_x) & as_bit(a.low_y <= b.high_y) &
                             as_bit(b.low_y <= a.high_y);
    pair_low_[found] = std::min(a.index, b.index);
    pair_high_[found] = std::max(a.index, b.index);
    found += overlap;
  };
  for (int k = begin[0]; k < here_end; ++k)
    for (int l = k + 1; l < last; ++l)
      consider(entries_[static_cast<std::size_t>(k)], entries_[static_cast<std::size_t>(l)]);
  for (int k = here_end; k < below_end; ++k)
    for (int l = below_end; l < left_end; ++l)
      consider(entries_[static_cast<std::size_t>(k)], entries_[static_cast<std::size_t>(l)]);
  // Then the test itself on those.
  std::size_t kept = pairs_found_;
  for (std::size_t k = pairs_found_; k < found; ++k) {
    const int low = pair_low_[k], high = pair_high_[k];
    pair_low_[kept] = low;
    pair_high_[kept] = high;
    kept += as_bit(may_interact(agents_[static_cast<std::size_t>(low)], agents_[static_cast<std::size_t>(high)],
                                clearance_m_, margin_m_));
  }
  pairs_found_ = kept;
}

void CrowdNeighbours::list_all_pairs(std::size_t n) {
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
  const std::size_t n = upper_begin_.size() - 1;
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
  const bool all_finite = std::all_of(people.begin(), people.end(), finite);
  if (search == NeighbourSearch::all_pairs || people.size() <= kSmallCrowd || !all_finite) {
    // The same lists as last step when they already hold everyone: nothing to do.
    if (listing_all_ && size() == people.size()) return;
    list_all_pairs(people.size());
    list_lower();
    listing_all_ = true;
    return;
  }
  listing_all_ = false;
  describe(people, speed_bound_mps, model);
  list_by_grid(area);
  list_lower();
}

void CrowdNeighbours::list_by_grid(const Bounds& area) {
  fill_grid(area);
  const std::size_t cells = (cell_begin_.size() - 1) / kGroups;
  std::size_t room = 0;
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const auto count = static_cast<std::size_t>(cell_begin_[kGroups * (cell + 1)] - cell_begin_[kGroups * cell]);
    room = std::max(room, count * (count - (count > 0 ? 1 : 0)) / 2);
  }
  // Kept from build to build: no allocation once they have held a crowd this large.
  pairs_found_ = 0;
  for (std::size_t cell = 0; cell < cells; ++cell) {
    if (pair_low_.size() < pairs_found_ + room) {
      pair_low_.resize(2 * (pairs_found_ + room));
      pair_high_.resize(pair_low_.size());
    }
    pairs_in_cell(cell);
  }
  // Each person's upper neighbours: counted, placed, then put in ascending order (a handful
  // each, found nearly in order).
  const std::size_t n = boxes_.size();
  upper_begin_.assign(n + 1, 0);
  for (std::size_t k = 0; k < pairs_found_; ++k) ++upper_begin_[static_cast<std::size_t>(pair_low_[k]) + 1];
  for (std::size_t i = 1; i <= n; ++i) upper_begin_[i] += upper_begin_[i - 1];
  upper_.resize(pairs_found_);
  cursor_.assign(upper_begin_.begin(), upper_begin_.end() - 1);
  for (std::size_t k = 0; k < pairs_found_; ++k)
    upper_[static_cast<std::size_t>(cursor_[static_cast<std::size_t>(pair_low_[k])]++)] = pair_high_[k];
  for (std::size_t i = 0; i < n; ++i)
    sort_small(upper_.data() + upper_begin_[i], static_cast<std::size_t>(upper_begin_[i + 1] - upper_begin_[i]));
}

}  // namespace sfgm
