// The episode's engine is std::mt19937_64 draw for draw, so switching to it changed no result.
#include <gtest/gtest.h>

#include <random>

#include "core/base/mt19937_64.hpp"

namespace sfgm {
namespace {

TEST(EpisodeEngine, DrawsStdMt19937_64sSequenceForAnySeed) {
  for (std::uint64_t seed : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{5489}, ~std::uint64_t{0},
                             std::uint64_t{0x9e3779b97f4a7c15ULL}}) {
    std::mt19937_64 expected(seed);
    Mt19937_64 engine(seed);
    for (int i = 0; i < 2000; ++i) ASSERT_EQ(engine(), expected()) << "seed " << seed << " draw " << i;
  }
  std::mt19937_64 expected;
  Mt19937_64 engine;
  EXPECT_EQ(engine(), expected());  // the same default seed
}

TEST(EpisodeEngine, StdDistributionsDrawTheSameValuesFromIt) {
  std::mt19937_64 expected(42);
  Mt19937_64 engine(42);
  std::normal_distribution<double> a(0.0, 0.3), b(0.0, 0.3);
  std::uniform_int_distribution<int> c(1, 25), d(1, 25);
  std::uniform_real_distribution<double> e(-1.0, 2.0), f(-1.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(b(engine), a(expected));
    ASSERT_EQ(d(engine), c(expected));
    ASSERT_EQ(f(engine), e(expected));
  }
  Mt19937_64 copy = engine;
  EXPECT_EQ(copy, engine);
  copy.discard(3);
  EXPECT_NE(copy, engine);
  engine.discard(3);
  EXPECT_EQ(copy(), engine());
}

}  // namespace
}  // namespace sfgm
