#pragma once
// Who may act on whom in the crowd's pair terms at one moment: for each person, the other
// people whose repulsion, look-ahead, headway or face-off test can come out non-zero, by a
// bound on each term's reach (docs/MODEL.md, "Neighbours"). They are found through a uniform
// grid of cells rebuilt from every snapshot, so a step costs about the crowd's size times the
// people within reach instead of its square. Every list is in ascending index order and every
// pair left out adds exactly nothing, so the crowd's sums over the lists are bit for bit its
// sums over everyone.
#include <cstddef>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/sim/pedestrian_model.hpp"
#include "core/sim/social_terms.hpp"

namespace sfgm {

enum class NeighbourSearch : unsigned char {
  grid,       // the cells round each person (the default)
  all_pairs,  // everyone with everyone: the reference the grid is tested against
};

class CrowdNeighbours {
 public:
  // A neighbour of lower index than the person, and where their shared pair terms are
  // (the slot the lower one of the two writes).
  struct Lower {
    int index = 0;
    int slot = 0;
  };
  template <class T>
  struct Span {
    const T* first = nullptr;
    const T* last = nullptr;
    const T* begin() const { return first; }
    const T* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
    const T& operator[](std::size_t k) const { return first[k]; }
  };

  // The lists of `people` at one moment (a crowd of up to 24 lists everyone with everyone).
  // `area` places the grid (people outside it fall into its border cells, still found); `speed_bound_mps` holds each
  // person's largest desired speed (the headway's reach). Buffers are reused: no allocation once they have held a crowd
  // this large.
  void build(const std::vector<SocialAgent>& people, const std::vector<double>& speed_bound_mps,
             const PedestrianModel& model, const Bounds& area, NeighbourSearch search = NeighbourSearch::grid);

  std::size_t size() const { return upper_begin_.empty() ? 0 : upper_begin_.size() - 1; }
  // Person i's neighbours below and above him, each in ascending index order.
  Span<Lower> lower(std::size_t i) const {
    return {lower_.data() + lower_begin_[i], lower_.data() + lower_begin_[i + 1]};
  }
  Span<int> upper(std::size_t i) const {
    return {upper_.data() + upper_begin_[i], upper_.data() + upper_begin_[i + 1]};
  }
  // The slot of (i, upper(i)[k]) is upper_slot(i) + k; slots run from 0 to pair_count().
  int upper_slot(std::size_t i) const { return upper_begin_[i]; }
  std::size_t pair_count() const { return upper_.size(); }
  // The lists hold everyone with everyone (a small crowd, all_pairs, a state not finite).
  bool lists_everyone() const { return listing_all_; }

  // The test each listed pair passed (symmetric in i and j; true for every pair any of the
  // terms can act on), on the last build's snapshot if it used the grid (more than 24 people,
  // every state finite). The grid lists exactly the pairs it holds.
  bool may_interact(std::size_t i, std::size_t j) const;

 private:
  // One person as the test sees him; x and y side by side, so that one 2-lane operation does
  // both (may_interact_by_lanes).
  struct alignas(64) Agent {
    double position[2] = {0, 0};
    double radius_m = 0;
    double reach_m = 0;      // beyond the two radii: repulsion, headway, face-off
    double low[2] = {0, 0};  // the box swept by his look-ahead: p .. p + horizon v
    double high[2] = {0, 0};
  };
  static bool may_interact(const Agent& a, const Agent& b, double clearance_m, double margin_m);
  // The same test: the same operations on each coordinate, two coordinates at a time.
  static bool may_interact_by_lanes(const Agent& a, const Agent& b, double clearance_m, double margin_m);
  // Two boxes round everything of one person the test reads, his reach's square and his
  // widened swept box, so that two people neither of whose boxes overlap never pass it
  // (crowd_neighbours.cpp, place_grid()). In floats rounded outwards, each as (low x, low y,
  // -high x, -high y): still never smaller than the box, and one 4-lane comparison tests an
  // overlap (pretest_pairs). Kept in every cell the person's grid box, round both, covers.
  struct alignas(32) Pretest {
    float square[4] = {0, 0, 0, 0};
    float swept[4] = {0, 0, 0, 0};
  };
  struct Cells {  // the cells of a box's low corner and of its high corner
    int column = 0, row = 0, last_column = 0, last_row = 0;
  };
  void describe(const std::vector<SocialAgent>& people, const std::vector<double>& speed_bound_mps,
                const PedestrianModel& model);
  void place_grid(const Bounds& area);
  void fill_grid();
  // The boxes covering each cell are in kGroups groups by where they start (fill_grid).
  static constexpr std::size_t kGroups = 4;
  // The pairs of one cell's boxes whose overlap starts there and that pass the pretest: entry
  // k with each of the entries [first, last). Then the test on all of them.
  void pairs_in_cell(std::size_t cell);
  void pretest_pairs(int k, int first, int last);
  void pass_test();
  void list_by_grid(const Bounds& area);
  void list_found_pairs();
  void list_all_pairs(std::size_t people);
  void list_lower();

  std::vector<Agent> agents_;      // by person index
  std::vector<Pretest> pretests_;  // by person index
  std::vector<Cells> cells_;       // by person index
  double clearance_m_ = 0.0;       // the look-ahead's wanted gap beyond the radii
  double margin_m_ = 0.0;          // far above the rounding of every distance and time tested
  double largest_radius_m_ = 0.0, largest_reach_m_ = 0.0;
  double mean_walk_m_ = 0.0;  // the look-ahead's walk at the crowd's mean desired speed

  // The grid: cells of cell_m_, row-major from origin; cell_begin_ indexes the entries (the
  // boxes covering each cell: person and pretest boxes) cell by cell, each cell's in kGroups
  // groups (fill_grid).
  double origin_x_ = 0.0, origin_y_ = 0.0, cell_m_ = 1.0, inverse_cell_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<int> cell_begin_;
  std::vector<int> entry_index_;
  std::vector<Pretest> entry_pretest_;
  std::vector<int> pair_low_, pair_high_;      // the pairs found, in cell order (room for all)
  std::size_t pairs_found_ = 0;                // how many passed (the pretest, then the test)
  std::vector<int> staged_low_, staged_high_;  // the pairs by upper person (list_found_pairs)

  std::vector<int> upper_begin_, upper_;
  std::vector<int> lower_begin_;
  std::vector<Lower> lower_;
  bool listing_all_ = false;  // the lists hold every pair (all_pairs, a small crowd)
  std::vector<int> cursor_;   // each cell's or list's next free place while they are filled
};

}  // namespace sfgm
