// The Wilcoxon signed-rank test: hand-checked cases, Hollander & Wolfe's example, ties and zeros
// against SciPy, the exact limit, symmetry and bad input.
#include "report/paired_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "common/base/errors.hpp"

namespace snakebot::report {
namespace {

TEST(SignedRankNullCounts, AreTheSignPatternsByTheirSum) {
  // n = 3: the subsets of {1, 2, 3} by sum: {}, {1}, {2}, {3}/{1,2}, {1,3}, {2,3}, {1,2,3}.
  EXPECT_EQ(signed_rank_null_counts(3), (std::vector<double>{1, 1, 1, 2, 1, 1, 1}));
  const std::vector<double> c = signed_rank_null_counts(50);
  ASSERT_EQ(c.size(), 50u * 51u / 2u + 1u);
  EXPECT_EQ(std::accumulate(c.begin(), c.end(), 0.0), std::ldexp(1.0, 50));
  EXPECT_EQ(c[100], c[c.size() - 1 - 100]) << "symmetric about n(n+1)/4";
  EXPECT_THROW(signed_rank_null_counts(0), InternalError);
}

TEST(Wilcoxon, AllPositiveDifferencesByHand) {
  // d = 1..5: W+ = 15 has one pattern of 2^5 = 32, so p = 2/32 (SciPy: 0.0625).
  const std::vector<double> x = {2, 4, 6, 8, 10}, y = {1, 2, 3, 4, 5};
  const WilcoxonResult r = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(r.method, WilcoxonMethod::Exact);
  EXPECT_EQ(r.pairs, 5);
  EXPECT_EQ(r.zero_differences, 0);
  EXPECT_DOUBLE_EQ(r.w_plus, 15.0);
  EXPECT_DOUBLE_EQ(r.w_minus, 0.0);
  EXPECT_NEAR(r.p_value, 0.0625, 1e-15);
}

TEST(Wilcoxon, HollanderWolfeExample31) {
  // Hollander & Wolfe (1999), Example 3.1, the Hamilton depression scale before (x) and after (y)
  // tranquilizer: T+ = 40 of 45, exact two-sided p = 2 · 10/512 = 0.0390625 (SciPy agrees).
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const WilcoxonResult r = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(r.method, WilcoxonMethod::Exact);
  EXPECT_DOUBLE_EQ(r.w_plus, 40.0);
  EXPECT_DOUBLE_EQ(r.w_minus, 5.0);
  EXPECT_NEAR(r.p_value, 0.0390625, 1e-15);
  // Swapping the samples swaps W+ and W−, p stays.
  const WilcoxonResult s = wilcoxon_signed_rank(y, x);
  EXPECT_DOUBLE_EQ(s.w_plus, 5.0);
  EXPECT_DOUBLE_EQ(s.w_minus, 40.0);
  EXPECT_DOUBLE_EQ(s.p_value, r.p_value);
}

TEST(Wilcoxon, ZerosAreDroppedAndTiesUseTheCorrectedNormal) {
  // d = 1 2 2 3 0 0 −1 4 5 −2 3 6: two zeros dropped, n = 10; mid-ranks 1.5 (|1|), 4 (|2|), 6.5
  // (|3|): W− = 1.5 + 4 = 5.5, W+ = 49.5; var = 10·11·21/24 − (6 + 24 + 6)/48 = 95.5,
  // z = (22 − 0.5)/√95.5. SciPy 1.10 wilcoxon(zero_method="wilcox", correction=True,
  // method="approx"): p = 0.027801830120072507.
  const std::vector<double> d = {1, 2, 2, 3, 0, 0, -1, 4, 5, -2, 3, 6};
  std::vector<double> x, y;
  for (const double v : d) {
    x.push_back(10.0 + v);
    y.push_back(10.0);
  }
  const WilcoxonResult r = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(r.method, WilcoxonMethod::NormalApproximation);
  EXPECT_TRUE(r.ties);
  EXPECT_EQ(r.pairs, 10);
  EXPECT_EQ(r.zero_differences, 2);
  EXPECT_DOUBLE_EQ(r.w_plus, 49.5);
  EXPECT_DOUBLE_EQ(r.w_minus, 5.5);
  EXPECT_NEAR(r.z, 21.5 / std::sqrt(95.5), 1e-12);
  EXPECT_NEAR(r.p_value, 0.027801830120072507, 1e-12);
  EXPECT_NEAR(wilcoxon_signed_rank(y, x).p_value, r.p_value, 1e-15);
}

// d_i = ±(i + 1), negative for every fourth i: |d| = 1..n without ties or zeros.
std::vector<double> signed_ranks(int n) {
  std::vector<double> d;
  for (int i = 0; i < n; ++i)
    d.push_back((i % 4 == 0 ? -1.0 : 1.0) * (i + 1));
  return d;
}

TEST(Wilcoxon, ExactUpToTheLimitNormalAbove) {
  // SciPy 1.10: wilcoxon(d, method="exact") for n = 50 (W+ = 950): p = 0.0021224348550905603;
  // wilcoxon(d, method="approx", correction=True) for n = 51 (W+ = 1001): 0.0015586021802853137.
  const std::vector<double> d50 = signed_ranks(50), d51 = signed_ranks(51);
  const std::vector<double> zero50(50, 0.0), zero51(51, 0.0);
  const WilcoxonResult at = wilcoxon_signed_rank(d50, zero50);
  EXPECT_EQ(at.method, WilcoxonMethod::Exact);
  EXPECT_DOUBLE_EQ(at.w_plus, 950.0);
  EXPECT_NEAR(at.p_value, 0.0021224348550905603, 1e-14);
  const WilcoxonResult above = wilcoxon_signed_rank(d51, zero51);
  EXPECT_EQ(above.method, WilcoxonMethod::NormalApproximation);
  EXPECT_FALSE(above.ties);
  EXPECT_DOUBLE_EQ(above.w_plus, 1001.0);
  EXPECT_NEAR(above.p_value, 0.0015586021802853137, 1e-12);
}

TEST(Wilcoxon, AllZeroDifferencesGiveOne) {
  const std::vector<double> x = {3, 4, 5};
  const WilcoxonResult r = wilcoxon_signed_rank(x, x);
  EXPECT_EQ(r.method, WilcoxonMethod::NoDifference);
  EXPECT_EQ(r.pairs, 0);
  EXPECT_EQ(r.zero_differences, 3);
  EXPECT_DOUBLE_EQ(r.p_value, 1.0);
}

TEST(Wilcoxon, UnequalLengthsOrNoPairsAreAnInternalError) {
  const std::vector<double> x = {1, 2}, y = {1};
  EXPECT_THROW(wilcoxon_signed_rank(x, y), InternalError);
  EXPECT_THROW(wilcoxon_signed_rank({}, {}), InternalError);
}

}  // namespace
}  // namespace snakebot::report
