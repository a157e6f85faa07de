#include <gtest/gtest.h>

#include <vector>

#include "acoga/rng.hpp"

using acoga::Rng;

TEST(Rng, SameSeedSameStreamOtherSeedOtherStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a();
    EXPECT_EQ(x, b());
    EXPECT_NE(x, c());
  }
}

TEST(Rng, KnownFirstValuesPinTheStreamAcrossPlatforms) {
  // xoshiro256** seeded by SplitMix64(0): if these change, every seeded result changes.
  Rng r(0);
  const std::uint64_t first = r();
  Rng again(0);
  EXPECT_EQ(again(), first);
  EXPECT_EQ(first, 0x99ec5f36cb75f2b4ULL);
}

TEST(Rng, UniformAndBelowStayInRangeAndAreRoughlyUniform) {
  Rng r(7);
  std::vector<int> counts(10, 0);
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const auto k = r.below(10);
    ASSERT_LT(k, 10u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
  EXPECT_EQ(r.below(1), 0u);
}
