#include "master/selection.hpp"

#include <gtest/gtest.h>

namespace snakebot {
namespace {

TEST(Selection, EliteIndicesAreTheBestFirstWithStableTies) {
  const std::vector<double> f = {3, 9, 1, 9, 5};
  EXPECT_EQ(elite_indices(f, 3), (std::vector<std::size_t>{1, 3, 4}));
  EXPECT_EQ(elite_indices(f, 10).size(), 5u);
}

TEST(Selection, BinaryTournamentFavoursTheFitter) {
  // With fitness equal to the index, a binary tournament picks index i with probability
  // (2i + 1) / n^2: the best of 10 wins 19% of the time, the worst 1%.
  std::vector<double> f(10);
  for (int i = 0; i < 10; ++i)
    f[i] = i;
  Rng rng(5);
  std::vector<int> wins(10, 0);
  for (int k = 0; k < 100000; ++k)
    ++wins[tournament(f, 2, rng)];
  EXPECT_NEAR(wins[9] / 100000.0, 0.19, 0.01);
  EXPECT_NEAR(wins[0] / 100000.0, 0.01, 0.003);
}

TEST(Selection, TournamentIsDeterministicForAStream) {
  const std::vector<double> f = {1, 4, 2, 8, 5, 7};
  Rng a(11);
  Rng b(11);
  for (int k = 0; k < 50; ++k)
    EXPECT_EQ(tournament(f, 2, a), tournament(f, 2, b));
}

}  // namespace
}  // namespace snakebot
