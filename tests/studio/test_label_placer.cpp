// The viewport's label placement, on hand-placed boxes: a box that would cover one placed before
// moves by whole rows (its height and a pixel) to the nearest free row, below before above, and
// never ends up over another box.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "app/studio/core/label_placer.hpp"

namespace sfgm::studio {
namespace {

bool overlaps_any_before(const LabelPlacer& placer, std::size_t k) {
  for (std::size_t i = 0; i < k; ++i)
    if (placer.placed()[k].overlaps(placer.placed()[i])) return true;
  return false;
}

TEST(LabelPlacer, AFreeSpotIsKept) {
  LabelPlacer placer;
  const LabelBox a = placer.place(10, 20, 50, 14);
  EXPECT_FLOAT_EQ(a.x0, 10);
  EXPECT_FLOAT_EQ(a.y0, 20);
  EXPECT_FLOAT_EQ(a.x1, 60);
  EXPECT_FLOAT_EQ(a.y1, 34);
  // Beside it (touching edges do not overlap): stays.
  const LabelBox b = placer.place(60, 20, 30, 14, LabelKind::zone);
  EXPECT_FLOAT_EQ(b.y0, 20);
  EXPECT_EQ(b.kind, LabelKind::zone);  // what it names is kept, for --info
}

TEST(LabelPlacer, TheNearestFreeRowBelowBeforeAbove) {
  LabelPlacer placer;
  placer.place(0, 100, 100, 14);  // the robot's name
  // Wanted over it: one row (15 px) down is free.
  EXPECT_FLOAT_EQ(placer.place(20, 102, 60, 14).y0, 117);
  // Again: one row down is taken by the second, one row up (87-101) would still cover the
  // name (100-114), two rows down is free.
  EXPECT_FLOAT_EQ(placer.place(20, 102, 60, 14).y0, 132);
  // Again: rows 1 and 2 below taken, row 1 above covers the name, row 2 above is free.
  EXPECT_FLOAT_EQ(placer.place(20, 102, 60, 14).y0, 72);
  for (std::size_t k = 1; k < placer.placed().size(); ++k) EXPECT_FALSE(overlaps_any_before(placer, k)) << k;
}

TEST(LabelPlacer, ACrowdGoesBelowEveryoneAndNeverOverlaps) {
  LabelPlacer placer;
  // Forty labels wanted at one spot, one row allowed each way: a column without overlaps.
  for (int i = 0; i < 40; ++i) placer.place(0, 0, 10, 10, LabelKind::force, 1);
  for (std::size_t k = 1; k < placer.placed().size(); ++k) EXPECT_FALSE(overlaps_any_before(placer, k)) << k;
  EXPECT_FLOAT_EQ(placer.placed()[1].y0, 11);   // one row down
  EXPECT_FLOAT_EQ(placer.placed()[2].y0, -11);  // one row up
  EXPECT_FLOAT_EQ(placer.placed()[3].y0, 22);   // then below the rows tried
  EXPECT_FLOAT_EQ(placer.placed()[4].y0, 33);
}

// An agent's disc and an arrow are avoided like a label: the F_kappa label wanted over the
// robot (a disc of 10 px round (100, 100)) goes to the first row below the disc, and a label
// wanted across an arrow moves off it.
TEST(LabelPlacer, DiscsAndArrowsAreAvoided) {
  LabelPlacer placer;
  placer.avoid_disc(100, 100, 10);
  const LabelBox a = placer.place(95, 95, 40, 14);
  EXPECT_FLOAT_EQ(a.y0, 95 + 15);  // rows of 15 px: 110 is the disc's bottom edge
  placer.avoid_segment({200, 50, 300, 50, 2});
  const LabelBox b = placer.place(240, 45, 30, 10);
  EXPECT_TRUE(b.y1 <= 48 || b.y0 >= 52) << b.y0;
  // A segment that ends before the box does not move it.
  EXPECT_FLOAT_EQ(placer.place(320, 45, 30, 10).y0, 45);
}

// Kept within the viewport: a label wanted past the right edge is shifted in, not cut.
TEST(LabelPlacer, KeptWithinTheViewport) {
  LabelPlacer placer;
  placer.keep_within(0, 20, 400, 300);
  const LabelBox a = placer.place(380, 100, 60, 14);
  EXPECT_FLOAT_EQ(a.x1, 400);
  EXPECT_FLOAT_EQ(a.y0, 100);
  const LabelBox b = placer.place(10, 5, 60, 14);  // above the top: moved down into it
  EXPECT_GE(b.y0, 20);
  // A banner avoided at the top: a label wanted there goes under it.
  placer.avoid_box(100, 20, 300, 50);
  EXPECT_GE(placer.place(150, 25, 40, 14).y0, 50);
}

// A name worth showing only beside what it names: placed near like place(), or not at all
// (nothing taken, so the labels after it see the space it would have used).
TEST(LabelPlacer, PlaceNearTakesANearRowOrNothing) {
  LabelPlacer placer;
  placer.keep_within(0, 0, 400, 300);
  placer.place(0, 100, 100, 14);  // a name: rows of 15 px
  LabelBox box;
  ASSERT_TRUE(placer.place_near(20, 102, 60, 14, LabelKind::agent, 1, box));
  EXPECT_FLOAT_EQ(box.y0, 117);  // one row down, as place() would put it
  ASSERT_EQ(placer.placed().size(), 2u);
  // Wanted there again: one row down is taken, one up covers the first name, two rows are
  // not allowed: not placed.
  EXPECT_FALSE(placer.place_near(20, 102, 60, 14, LabelKind::agent, 1, box));
  EXPECT_EQ(placer.placed().size(), 2u);
  // place() still finds it a row (two down).
  EXPECT_FLOAT_EQ(placer.place(20, 102, 60, 14, LabelKind::agent, 1).y0, 132);
  // A disc under the wanted spot and every near row: not placed either.
  placer.avoid_box(200, 0, 260, 300);
  EXPECT_FALSE(placer.place_near(210, 50, 30, 14, LabelKind::agent, 3, box));
  EXPECT_EQ(placer.placed().size(), 3u);
}

// A crowd of 400 labels among 400 discs, some far off screen and one huge box: the placer (which
// looks only at what is near a box) keeps a label where it is wanted exactly when that spot
// covers no label placed before and no disc, and never overlaps an earlier label.
TEST(LabelPlacer, ACrowdOfLabelsIsPlacedAsByTestingEveryBox) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> x(-300.0f, 1600.0f), y(-200.0f, 900.0f), w(20.0f, 90.0f);
  LabelPlacer placer;
  std::vector<LabelBox> discs;
  for (int k = 0; k < 400; ++k) {
    const float cx = x(rng), cy = y(rng), r = 4.0f + 0.05f * w(rng);
    placer.avoid_disc(cx, cy, r);
    discs.push_back({cx - r, cy - r, cx + r, cy + r});
  }
  placer.avoid_box(5000.0f, 5000.0f, 15000.0f, 15000.0f);  // far larger than the cells: kept apart
  std::size_t kept = 0;
  for (int k = 0; k < 400; ++k) {
    const LabelBox wanted{x(rng), y(rng), 0, 0};
    const float width = w(rng);
    const LabelBox want{wanted.x0, wanted.y0, wanted.x0 + width, wanted.y0 + 14.0f};
    bool free = true;
    for (const LabelBox& p : placer.placed()) free = free && !want.overlaps(p);
    for (const LabelBox& d : discs) free = free && !want.overlaps(d);
    const LabelBox got = placer.place(want.x0, want.y0, width, 14.0f);
    if (free) {
      EXPECT_FLOAT_EQ(got.y0, want.y0) << k;
      ++kept;
    } else {
      EXPECT_NE(got.y0, want.y0) << k;
    }
    EXPECT_FALSE(overlaps_any_before(placer, placer.placed().size() - 1)) << k;
  }
  EXPECT_GT(kept, 100u);
  EXPECT_LT(kept, 400u);
}

}  // namespace
}  // namespace sfgm::studio
