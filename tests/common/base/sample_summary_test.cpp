#include "common/base/sample_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace snakebot {
namespace {

TEST(Summarize, MeanMedianSampleStdDev) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};
  const SampleSummary s = summarize(v);
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  // Σ(v − 5)² = 32; sample variance 32 / 7.
  EXPECT_DOUBLE_EQ(s.std_dev, std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
}

TEST(Summarize, OddCountAndSingleValue) {
  const std::vector<double> odd = {9, 1, 5};
  EXPECT_DOUBLE_EQ(summarize(odd).median, 5.0);
  const std::vector<double> one = {3.5};
  const SampleSummary s = summarize(one);
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_DOUBLE_EQ(s.std_dev, 0.0);
  EXPECT_EQ(summarize({}).n, 0);
}

TEST(MedianOfSorted, EvenOddAndEmpty) {
  const std::vector<double> even = {1, 2, 4, 10};
  EXPECT_DOUBLE_EQ(median_of_sorted(even), 3.0);
  const std::vector<double> odd = {1, 2, 10};
  EXPECT_DOUBLE_EQ(median_of_sorted(odd), 2.0);
  EXPECT_DOUBLE_EQ(median_of_sorted({}), 0.0);
}

// R's type 7 (NumPy's default): h = (n − 1) q, linear between the order statistics around it.
TEST(QuantileOfSorted, LinearBetweenOrderStatisticsAsRType7) {
  const std::vector<double> v = {1, 2, 4, 10};
  EXPECT_DOUBLE_EQ(quantile_of_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_of_sorted(v, 0.25), 1.75);  // h = 0.75
  EXPECT_DOUBLE_EQ(quantile_of_sorted(v, 0.5), median_of_sorted(v));
  EXPECT_DOUBLE_EQ(quantile_of_sorted(v, 0.75), 5.5);  // h = 2.25
  EXPECT_DOUBLE_EQ(quantile_of_sorted(v, 1.0), 10.0);
  const std::vector<double> one = {7};
  EXPECT_DOUBLE_EQ(quantile_of_sorted(one, 0.25), 7.0);
  EXPECT_DOUBLE_EQ(quantile_of_sorted({}, 0.5), 0.0);
}

TEST(Summarize, MeanSumsInAscendingOrder) {
  // 1e16 + 1 + 1 loses both ones when summed in this order, keeps them when the ones come first.
  const std::vector<double> v = {1e16, 1.0, 1.0};
  EXPECT_EQ(summarize(v).mean, (1.0 + 1.0 + 1e16) / 3.0);
  EXPECT_NE(summarize(v).mean, (1e16 + 1.0 + 1.0) / 3.0);
}

}  // namespace
}  // namespace snakebot
