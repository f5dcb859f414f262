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

}  // namespace
}  // namespace sfgm::studio
