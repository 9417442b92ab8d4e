// The order of dispatch: the predicted cost falls with the genome's size, and longest_first sorts
// by it, largest first, ties in index order.
#include "master/trial_order.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace snakebot {
namespace {

TEST(TrialOrder, LongestFirstIsAStableSortByDecreasingCost) {
  EXPECT_THAT(longest_first({}), ::testing::IsEmpty());
  EXPECT_THAT(longest_first({1.0, 3.0, 2.0, 3.0, 0.5}), ::testing::ElementsAre(1, 3, 2, 0, 4));
}

TEST(TrialOrder, TheFitPredictsSmallTreesAsTheLongerTrials) {
  EXPECT_GT(predicted_trial_cost_ms(2), predicted_trial_cost_ms(20));
  EXPECT_GT(predicted_trial_cost_ms(20), predicted_trial_cost_ms(200));
  // The fit's own values (bench/data/trial-times.csv): 123.06 - 3.07 ln(n).
  EXPECT_NEAR(predicted_trial_cost_ms(1), 123.06, 1e-9);
  EXPECT_NEAR(predicted_trial_cost_ms(100), 123.06 - 3.07 * std::log(100.0), 1e-9);
  Genome g;
  g.horizontal.nodes.resize(3);
  g.vertical.nodes.resize(7);
  EXPECT_EQ(predicted_trial_cost_ms(g), predicted_trial_cost_ms(10));
}

}  // namespace
}  // namespace snakebot
