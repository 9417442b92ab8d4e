#include "common/base/random.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace snakebot {
namespace {

TEST(Random, SameCoordinatesGiveTheSameStream) {
  Rng a = derive_rng(42, 1, 3, 7, StreamPurpose::Variation);
  Rng b = derive_rng(42, 1, 3, 7, StreamPurpose::Variation);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(a(), b());
}

TEST(Random, EveryCoordinateChangesTheStream) {
  const auto first = [](Rng r) { return r(); };
  std::set<std::uint64_t> seen = {
      first(derive_rng(42, 1, 3, 7, StreamPurpose::Variation)),
      first(derive_rng(43, 1, 3, 7, StreamPurpose::Variation)),
      first(derive_rng(42, 2, 3, 7, StreamPurpose::Variation)),
      first(derive_rng(42, 1, 4, 7, StreamPurpose::Variation)),
      first(derive_rng(42, 1, 3, 8, StreamPurpose::Variation)),
      first(derive_rng(42, 1, 3, 7, StreamPurpose::Selection)),
  };
  EXPECT_EQ(seen.size(), 6u);
}

TEST(Random, KnownValueKeepsStreamsStableAcrossBuilds) {
  // The seeding follows SplitMix64, whose published first output for seed 0 is 0xe220a8397b1dcdaf.
  Rng r(0);
  EXPECT_EQ(r.state()[0], 0xe220a8397b1dcdafULL);
  // Pinned so that a change of the engine (which would change every run's results) is noticed.
  EXPECT_EQ(r(), 0x99ec5f36cb75f2b4ULL);
}

TEST(Random, UniformIndexCoversItsRangeAndOnlyIt) {
  Rng r(1);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i)
    ++counts[uniform_index(r, 7)];
  for (int c : counts)
    EXPECT_NEAR(c, 10000, 500);
}

TEST(Random, Uniform01IsInTheHalfOpenUnitInterval) {
  Rng r(2);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform01(r);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

}  // namespace
}  // namespace snakebot
