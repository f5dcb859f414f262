#include "core/sim/crowd_neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/branchless.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

constexpr double kFloatMax = std::numeric_limits<float>::max();

#if !defined(__SSE2__)
// The cell column (or row) of coordinate v; outside the grid, its border cell. One function
// for placing people and for the cells a search covers, so a person within a searched range
// is always in one of its cells (the rounding is monotone).
int cell_index(double v, double origin, double inverse, int count) {
  const double f = (v - origin) * inverse;  // truncated as floor would: f > 0
  return f >= count - 1 ? count - 1 : f > 0.0 ? static_cast<int>(f) : 0;
}

// A float at most v: v less a share far above a float's rounding (2^-24 of it) and less than
// the smallest normal float, so the float nearest to that is still below v (or -inf beyond
// the floats).
float float_at_most(double v) {
  const double below = v - (std::abs(v) * 0x1p-20 + 1e-30);
  const auto f = static_cast<float>(std::min(std::max(below, -kFloatMax), kFloatMax));
  return below < -kFloatMax ? -std::numeric_limits<float>::infinity() : f;
}

#endif

#if defined(__SSE2__)
// float_at_most() of two doubles, in the low half (a value beyond the floats becomes an
// infinity or the largest float, as the conversion rounds).
__m128 floats_at_most(__m128d v) {
  const __m128d magnitude = _mm_andnot_pd(_mm_set1_pd(-0.0), v);
  const __m128d below = _mm_sub_pd(v, _mm_add_pd(_mm_mul_pd(magnitude, _mm_set1_pd(0x1p-20)), _mm_set1_pd(1e-30)));
  return _mm_cvtpd_ps(_mm_min_pd(below, _mm_set1_pd(kFloatMax)));
}
#endif

// Calls f with cell_begin_'s index of the group of each cell the box with these corner cells
// covers, row by row: 0 where the box starts; 1 in its column, a row above; 2 in its row, a
// column to the right; 3 above and to the right.
template <class Cells, class F>
void for_each_group(const Cells& c, int columns, F&& f) {
  std::size_t slot = 4 * static_cast<std::size_t>(c.row * columns + c.column);
  const int width = c.last_column - c.column;
  for (int row = c.row; row <= c.last_row; ++row, slot += 4 * static_cast<std::size_t>(columns)) {
    const std::size_t above = row == c.row ? 0 : 1;
    f(slot + above);
    for (int k = 1; k <= width; ++k) f(slot + 4 * static_cast<std::size_t>(k) + 2 + above);
  }
}

}  // namespace

inline bool CrowdNeighbours::may_interact(const Agent& a, const Agent& b, double clearance_m, double margin_m) {
  // Within reach of each other: the repulsion's cut-off, the headway's and the face-off's.
  const double dx = a.position[0] - b.position[0], dy = a.position[1] - b.position[1];
  const double reach = (a.radius_m + b.radius_m + std::max(a.reach_m, b.reach_m)) * (1.0 + kRelativeSlack) + margin_m;
  const unsigned near = as_bit(!(dx * dx + dy * dy > reach * reach));
  // Or their look-ahead boxes come within the wanted gap: if they close in below it within the
  // horizon, both are in their boxes at that moment. Written `!(... > ...)` so a state that is
  // not finite passes (it never gets here: build() lists all pairs then). No early return: in
  // a crowd, which way a test goes is unpredictable, and a mispredicted branch costs more
  // than the whole test.
  const double w = a.radius_m + b.radius_m + clearance_m + margin_m;
  const unsigned boxes = as_bit(!(a.low[0] - b.high[0] > w)) & as_bit(!(b.low[0] - a.high[0] > w)) &
                         as_bit(!(a.low[1] - b.high[1] > w)) & as_bit(!(b.low[1] - a.high[1] > w));
  return (near | boxes) != 0;
}

inline bool CrowdNeighbours::may_interact_by_lanes(const Agent& a, const Agent& b, double clearance_m,
                                                   double margin_m) {
#if defined(__SSE2__)
  // Lane by lane the same IEEE operations as may_interact(), so the same result to the bit.
  const __m128d d = _mm_sub_pd(_mm_load_pd(a.position), _mm_load_pd(b.position));
  const __m128d d2 = _mm_mul_pd(d, d);
  const double distance2 = _mm_cvtsd_f64(_mm_add_sd(d2, _mm_unpackhi_pd(d2, d2)));
  const double reach = (a.radius_m + b.radius_m + std::max(a.reach_m, b.reach_m)) * (1.0 + kRelativeSlack) + margin_m;
  const unsigned near = as_bit(!(distance2 > reach * reach));
  const __m128d w = _mm_set1_pd(a.radius_m + b.radius_m + clearance_m + margin_m);
  const __m128d apart = _mm_or_pd(_mm_cmpgt_pd(_mm_sub_pd(_mm_load_pd(a.low), _mm_load_pd(b.high)), w),
                                  _mm_cmpgt_pd(_mm_sub_pd(_mm_load_pd(b.low), _mm_load_pd(a.high)), w));
  return (near | as_bit(_mm_movemask_pd(apart) == 0)) != 0;
#else
  return may_interact(a, b, clearance_m, margin_m);
#endif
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
  largest_radius_m_ = largest_reach_m_ = mean_walk_m_ = 0.0;
  double extent_m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const SocialAgent& p = people[i];
    Agent& a = agents_[i];
    a.position[0] = p.position.x();
    a.position[1] = p.position.y();
    a.radius_m = std::max(0.0, p.radius_m);
    const double speed = i < speed_bound_mps.size() ? std::abs(speed_bound_mps[i]) : 0.0;
    a.reach_m = std::max(fixed_reach_m, std::max(0.0, m.headway_time_s) * speed);
    const double x = a.position[0], y = a.position[1];
    const double end_x = x + horizon_s * p.velocity.x(), end_y = y + horizon_s * p.velocity.y();
    a.low[0] = std::min(x, end_x), a.high[0] = std::max(x, end_x);
    a.low[1] = std::min(y, end_y), a.high[1] = std::max(y, end_y);
    largest_radius_m_ = std::max(largest_radius_m_, a.radius_m);
    largest_reach_m_ = std::max(largest_reach_m_, a.reach_m);
    mean_walk_m_ += horizon_s * speed;
    extent_m = std::max({extent_m, std::abs(x), std::abs(y), std::abs(end_x), std::abs(end_y), a.reach_m});
  }
  margin_m_ = kRelativeSlack * (1.0 + extent_m);
  mean_walk_m_ /= static_cast<double>(std::max<std::size_t>(n, 1));
}

void CrowdNeighbours::place_grid(const Bounds& area) {
  const std::size_t n = agents_.size();
  const double width = std::max(area.max.x() - area.min.x(), 1e-3);
  const double height = std::max(area.max.y() - area.min.y(), 1e-3);
  // Cells as wide as the grid box of a walker at the crowd's mean desired speed, or of one
  // standing if wider: about the size of most boxes (smaller cells hand each box to more
  // cells, larger ones pair more boxes in each; the mean, so that one runner does not widen
  // them all).
  cell_m_ = std::max(2.0 * largest_radius_m_ + std::max(largest_reach_m_, clearance_m_ + mean_walk_m_), 0.5);
  const double most = std::max<double>(kMinCells, kCellsPerPerson * static_cast<double>(n));
  if (width / cell_m_ * (height / cell_m_) > most) cell_m_ = std::sqrt(width * height / most);
  columns_ = std::max(1, static_cast<int>(std::ceil(width / cell_m_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height / cell_m_)));
  origin_x_ = area.min.x();
  origin_y_ = area.min.y();
  inverse_cell_ = 1.0 / cell_m_;
  // Each person's box holds his square of half-width (r + L/2), L the largest reach, and his
  // swept box widened by r + c/2 (c the clearance), both widened by a margin more than the
  // test's. Two people within reach, |p_a - p_b| <= r_a + r_b + max(reach), are within the
  // sum of those half-widths on each axis; two swept boxes within r_a + r_b + c of each other
  // overlap once widened so. So whoever the test can pass, their boxes overlap.
  pretests_.resize(n);
  cells_.resize(n);
  const double m2 = 2.0 * margin_m_;
  for (std::size_t i = 0; i < n; ++i) {
    const Agent& a = agents_[i];
    const double near = (a.radius_m + 0.5 * largest_reach_m_) * (1.0 + kRelativeSlack) + m2;
    const double wide = a.radius_m + 0.5 * clearance_m_ + m2;
#if defined(__SSE2__)
    // Two coordinates at a time: float_at_most() and cell_index() lane by lane.
    const __m128d position = _mm_load_pd(a.position);
    const __m128d square_low = _mm_sub_pd(position, _mm_set1_pd(near));
    const __m128d square_high = _mm_add_pd(position, _mm_set1_pd(near));
    const __m128d swept_low = _mm_sub_pd(_mm_load_pd(a.low), _mm_set1_pd(wide));
    const __m128d swept_high = _mm_add_pd(_mm_load_pd(a.high), _mm_set1_pd(wide));
    const __m128d zero = _mm_setzero_pd();
    _mm_store_ps(pretests_[i].square,
                 _mm_movelh_ps(floats_at_most(square_low), floats_at_most(_mm_sub_pd(zero, square_high))));
    _mm_store_ps(pretests_[i].swept,
                 _mm_movelh_ps(floats_at_most(swept_low), floats_at_most(_mm_sub_pd(zero, swept_high))));
    const __m128d origin = _mm_set_pd(origin_y_, origin_x_), inverse = _mm_set1_pd(inverse_cell_);
    const __m128d top = _mm_set_pd(rows_ - 1, columns_ - 1);
    const auto cells = [&](__m128d v) {
      return _mm_cvttpd_epi32(_mm_min_pd(_mm_max_pd(_mm_mul_pd(_mm_sub_pd(v, origin), inverse), zero), top));
    };
    const __m128i low = cells(_mm_min_pd(square_low, swept_low)), high = cells(_mm_max_pd(square_high, swept_high));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(&cells_[i]), _mm_unpacklo_epi64(low, high));
#else
    const double x = a.position[0], y = a.position[1];
    const double square[4] = {x - near, y - near, x + near, y + near};
    const double swept[4] = {a.low[0] - wide, a.low[1] - wide, a.high[0] + wide, a.high[1] + wide};
    Pretest& t = pretests_[i];
    for (int k = 0; k < 2; ++k) {
      t.square[k] = float_at_most(square[k]);
      t.square[k + 2] = float_at_most(-square[k + 2]);
      t.swept[k] = float_at_most(swept[k]);
      t.swept[k + 2] = float_at_most(-swept[k + 2]);
    }
    cells_[i] = {cell_index(std::min(square[0], swept[0]), origin_x_, inverse_cell_, columns_),
                 cell_index(std::min(square[1], swept[1]), origin_y_, inverse_cell_, rows_),
                 cell_index(std::max(square[2], swept[2]), origin_x_, inverse_cell_, columns_),
                 cell_index(std::max(square[3], swept[3]), origin_y_, inverse_cell_, rows_)};
#endif
  }
}

void CrowdNeighbours::fill_grid() {
  // A counting sort of the boxes into every cell each covers, each cell's boxes in four groups
  // by where they start (for_each_group): a pair is taken in one cell only, the cell of its
  // overlap's low corner, and which groups can meet there is known without a test
  // (pairs_in_cell). People in index order, so each group is in ascending index order.
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cell_begin_.assign(kGroups * cells + 1, 0);
  int* count = cell_begin_.data() + 1;
  for (const Cells& c : cells_) for_each_group(c, columns_, [count](std::size_t slot) { ++count[slot]; });
  for (std::size_t c = 1; c < cell_begin_.size(); ++c) cell_begin_[c] += cell_begin_[c - 1];
  entry_index_.resize(static_cast<std::size_t>(cell_begin_.back()));
  entry_pretest_.resize(entry_index_.size());
  cursor_.assign(cell_begin_.begin(), cell_begin_.end() - 1);
  int* cursor = cursor_.data();
  int* index = entry_index_.data();
  Pretest* pretest = entry_pretest_.data();
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const Pretest t = pretests_[i];
    for_each_group(cells_[i], columns_, [&](std::size_t slot) {
      const auto k = static_cast<std::size_t>(cursor[slot]++);
      index[k] = static_cast<int>(i);
      pretest[k] = t;
    });
  }
  // Room for every pair any cell can hand on (pairs_in_cell writes before it tests).
  std::size_t room = 0;
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const int* b = cell_begin_.data() + kGroups * cell;
    const auto here = static_cast<std::size_t>(b[1] - b[0]), all = static_cast<std::size_t>(b[4] - b[0]);
    room += here * all - here * (here + 1) / 2 +
            static_cast<std::size_t>(b[2] - b[1]) * static_cast<std::size_t>(b[3] - b[2]);
  }
  if (pair_low_.size() < room) {
    pair_low_.resize(room);
    pair_high_.resize(room);
  }
}

// Inline: it runs for every box of every cell.
inline void CrowdNeighbours::pretest_pairs(int k, int first, int last) {
  // Entry k with each of [first, last): whether the square or the swept box of one overlaps
  // the other's. Each pair written always and kept when it passes (no branch: in a crowd
  // which way a test goes is unpredictable, and a mispredicted branch costs more than the
  // test).
  const Pretest* entry = entry_pretest_.data();
  const int* index = entry_index_.data();
  int* low = pair_low_.data();
  int* high = pair_high_.data();
  const int i = index[k];
  std::size_t found = pairs_found_;
#if defined(__SSE2__)
  // Box b overlaps box a when (b low x, b low y, -b high x, -b high y) <= (a high x, a high y,
  // -a low x, -a low y) lane by lane: when the 4-bit mask of the comparisons is 15.
  const __m128 flip = _mm_set1_ps(-0.0f);
  const __m128 square = _mm_load_ps(entry[k].square), swept = _mm_load_ps(entry[k].swept);
  const __m128 square_q = _mm_xor_ps(_mm_shuffle_ps(square, square, 0x4e), flip);
  const __m128 swept_q = _mm_xor_ps(_mm_shuffle_ps(swept, swept, 0x4e), flip);
  for (int l = first; l < last; ++l) {
    const int near = _mm_movemask_ps(_mm_cmple_ps(_mm_load_ps(entry[l].square), square_q)) + 1;
    const int ahead = _mm_movemask_ps(_mm_cmple_ps(_mm_load_ps(entry[l].swept), swept_q)) + 1;
    low[found] = i;
    high[found] = index[l];
    found += static_cast<unsigned>(near | ahead) >> 4;
  }
#else
  const Pretest& a = entry[k];
  for (int l = first; l < last; ++l) {
    const Pretest& b = entry[l];
    const unsigned near = as_bit(b.square[0] <= -a.square[2]) & as_bit(b.square[1] <= -a.square[3]) &
                          as_bit(b.square[2] <= -a.square[0]) & as_bit(b.square[3] <= -a.square[1]);
    const unsigned ahead = as_bit(b.swept[0] <= -a.swept[2]) & as_bit(b.swept[1] <= -a.swept[3]) &
                           as_bit(b.swept[2] <= -a.swept[0]) & as_bit(b.swept[3] <= -a.swept[1]);
    low[found] = i;
    high[found] = index[l];
    found += near | ahead;
  }
#endif
  pairs_found_ = found;
}

void CrowdNeighbours::pairs_in_cell(std::size_t cell) {
  // The overlap of two grid boxes starts in the later of their low-corner cells on each axis
  // (cell_index is monotone): here for a box starting here with any other (groups 0 with 0,
  // 1, 2 and 3), and for a box from below with one from the left (1 with 2); any other two
  // overlap first in a cell below or to the left of this one, where they are taken.
  const int* begin = cell_begin_.data() + kGroups * cell;
  const int here_end = begin[1], below_end = begin[2], left_end = begin[3], last = begin[4];
  for (int k = begin[0]; k < here_end; ++k) pretest_pairs(k, k + 1, last);
  for (int k = here_end; k < below_end; ++k) pretest_pairs(k, below_end, left_end);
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
}

void CrowdNeighbours::list_by_grid(const Bounds& area) {
  place_grid(area);
  fill_grid();
  pairs_found_ = 0;
  const std::size_t cells = (cell_begin_.size() - 1) / kGroups;
  for (std::size_t cell = 0; cell < cells; ++cell) pairs_in_cell(cell);
  pass_test();
  list_found_pairs();
}

void CrowdNeighbours::pass_test() {
  // The test itself on the pairs whose boxes overlap (kept in the same arrays, lower first),
  // each person's upper and lower neighbours counted on the way.
  const std::size_t n = agents_.size();
  upper_begin_.assign(n + 1, 0);
  lower_begin_.assign(n + 1, 0);
  int* upper_count = upper_begin_.data() + 1;
  int* lower_count = lower_begin_.data() + 1;
  int* low = pair_low_.data();
  int* high = pair_high_.data();
  const Agent* agent = agents_.data();
  std::size_t kept = 0;
  for (std::size_t k = 0; k < pairs_found_; ++k) {
    const int i = low[k], j = high[k];
    const unsigned pass = as_bit(may_interact_by_lanes(agent[i], agent[j], clearance_m_, margin_m_));
    const int first = std::min(i, j), second = std::max(i, j);
    low[kept] = first;
    high[kept] = second;
    upper_count[first] += static_cast<int>(pass);
    lower_count[second] += static_cast<int>(pass);
    kept += pass;
  }
  pairs_found_ = kept;
}

void CrowdNeighbours::list_found_pairs() {
  // Two stable counting sorts, by the upper person then by the lower one, put the pairs in
  // (lower, upper) order: the upper lists, each ascending, and their slots. The lower lists are
  // then filled from them in slot order, so each comes out ascending too. Every loop runs over
  // all the pairs or all the people: no loop per list, whose length, and so whose end, a
  // branch predictor could not foresee.
  const std::size_t n = agents_.size(), found = pairs_found_;
  for (std::size_t i = 1; i <= n; ++i) {
    upper_begin_[i] += upper_begin_[i - 1];
    lower_begin_[i] += lower_begin_[i - 1];
  }
  staged_low_.resize(found);
  staged_high_.resize(found);
  upper_.resize(found);
  lower_.resize(found);
  const int* low = pair_low_.data();
  const int* high = pair_high_.data();
  int* staged_low = staged_low_.data();
  int* staged_high = staged_high_.data();
  cursor_.assign(lower_begin_.begin(), lower_begin_.end() - 1);
  int* cursor = cursor_.data();
  for (std::size_t k = 0; k < found; ++k) {
    const auto at = static_cast<std::size_t>(cursor[high[k]]++);
    staged_low[at] = low[k];
    staged_high[at] = high[k];
  }
  std::copy(upper_begin_.begin(), upper_begin_.end() - 1, cursor_.begin());
  int* slot_low = pair_low_.data();  // the lower person of each slot
  int* upper = upper_.data();
  for (std::size_t k = 0; k < found; ++k) {
    const auto slot = static_cast<std::size_t>(cursor[staged_low[k]]++);
    upper[slot] = staged_high[k];
    slot_low[slot] = staged_low[k];
  }
  std::copy(lower_begin_.begin(), lower_begin_.end() - 1, cursor_.begin());
  Lower* lower = lower_.data();
  for (std::size_t slot = 0; slot < found; ++slot)
    lower[cursor[upper[slot]]++] = {slot_low[slot], static_cast<int>(slot)};
}

}  // namespace sfgm
