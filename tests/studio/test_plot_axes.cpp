// Plot ticks and the moving average, on hand-computed values.
#include <gtest/gtest.h>

#include "app/studio/core/plot_axes.hpp"

namespace sfgm::studio {
namespace {

TEST(PlotAxes, TicksAtOneTwoFiveSteps) {
  const std::vector<double> unit = nice_ticks(0.0, 1.0, 6);
  ASSERT_EQ(unit.size(), 6u);
  for (std::size_t i = 0; i < unit.size(); ++i) EXPECT_NEAR(unit[i], 0.2 * static_cast<double>(i), 1e-12);
  EXPECT_DOUBLE_EQ(nice_step(0.0, 1.0, 6), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(-380.0, -30.0, 5), 100.0);
  EXPECT_EQ(nice_ticks(-380.0, -30.0, 5), (std::vector<double>{-300.0, -200.0, -100.0}));
  EXPECT_DOUBLE_EQ(nice_step(0.0, 1333.0, 5), 500.0);
  EXPECT_EQ(nice_ticks(0.0, 1333.0, 5), (std::vector<double>{0.0, 500.0, 1000.0}));
  EXPECT_DOUBLE_EQ(nice_step(1.0, 200.0, 5), 50.0);
  EXPECT_EQ(nice_ticks(3.0, 3.0, 5), (std::vector<double>{3.0}));
}

TEST(PlotAxes, LabelsCarryTheDigitsOfTheStep) {
  EXPECT_EQ(tick_label(0.4, 0.2), "0.4");
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(1500.0, 500.0), "1500");
  EXPECT_EQ(tick_label(-300.0, 100.0), "-300");
}

TEST(PlotAxes, MovingAverageOverTheLastWindow) {
  const std::vector<float> v{1, 2, 3, 4, 10};
  EXPECT_EQ(moving_average(v, 2), (std::vector<float>{1.0f, 1.5f, 2.5f, 3.5f, 7.0f}));
  EXPECT_EQ(moving_average(v, 3), (std::vector<float>{1.0f, 1.5f, 2.0f, 3.0f, 17.0f / 3.0f}));
  EXPECT_EQ(moving_average(v, 1), v);
  EXPECT_TRUE(moving_average({}, 5).empty());
}

TEST(PlotAxes, YRangeHasHeadRoomAndItsFloors) {
  // 2..12: span 10, top 12.5, then the bottom 2 - 0.05 * 10.5.
  const std::array<double, 2> r = plot_y_range({2.0f, 12.0f, 7.0f}, false, false);
  EXPECT_DOUBLE_EQ(r[1], 12.5);
  EXPECT_DOUBLE_EQ(r[0], 2.0 - 0.525);
  // From zero: 0..10 has head room above only.
  const std::array<double, 2> z = plot_y_range({4.0f, 10.0f}, true, false);
  EXPECT_DOUBLE_EQ(z[0], 0.0);
  EXPECT_DOUBLE_EQ(z[1], 10.5);
  // A rate: always -0.05..1.05.
  const std::array<double, 2> u = plot_y_range({0.5f, 1.0f}, false, true);
  EXPECT_DOUBLE_EQ(u[0], -0.05);
  EXPECT_DOUBLE_EQ(u[1], 1.05);
  // Flat at 4: half a unit and 5 % either side.
  const std::array<double, 2> f = plot_y_range({4.0f, 4.0f}, false, false);
  EXPECT_DOUBLE_EQ(f[1], 4.0 + 0.5 + 0.2);
  EXPECT_DOUBLE_EQ(f[0], 4.0 - 0.5 - 0.2);
}

}  // namespace
}  // namespace sfgm::studio
