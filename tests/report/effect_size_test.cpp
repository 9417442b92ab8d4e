// A12 and the Hodges–Lehmann shifts with their intervals: hand-checked cases, Hollander & Wolfe's
// examples, levels too high for small samples, the exact limits, symmetry and bad input.
#include "report/effect_size.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "common/base/errors.hpp"
#include "report/stats.hpp"

namespace snakebot::report {
namespace {

TEST(VarghaDelaney, ProbabilityOfBeatingWithTiesHalf) {
  // 1 loses twice, 2 ties twice (½ each), 3 wins twice: 3 of 6.
  const std::vector<double> x = {1, 2, 3}, y = {2, 2};
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(x, y), 0.5);
  const std::vector<double> high = {5, 6}, low = {1, 2, 3};
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(high, low), 1.0);
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(low, high), 0.0);
  // U_x / (n_x n_y), and swapping the samples gives 1 − A12.
  const std::vector<double> a = {1, 2, 2, 3, 5}, b = {2, 3, 4, 4, 6, 7};
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(a, b), mann_whitney_u(a, b).u_x / 30.0);
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(b, a), 1.0 - vargha_delaney_a12(a, b));
  EXPECT_THROW(vargha_delaney_a12(a, {}), InternalError);
}

TEST(HodgesLehmannTwoSample, ByHandWithTheLevelItAllows) {
  // {4, 5, 6} − {1, 2, 3}: differences 1 2 2 3 3 3 4 4 5, median 3. U's null for 3 against 3
  // counts 1 1 2 3 ... of 20: the widest interval [1, 5] misses with 2/20, so 90% is the most a
  // 3-against-3 interval has: none at 95%, [1, 5] at 90%, [2, 4] (k = 2, 1 − 4/20) at 80%.
  const std::vector<double> x = {4, 5, 6}, y = {1, 2, 3};
  const ShiftEstimate none = hodges_lehmann_two_sample(x, y, 0.95);
  EXPECT_DOUBLE_EQ(none.estimate, 3.0);
  EXPECT_EQ(none.method, IntervalMethod::Exact);
  EXPECT_FALSE(none.interval.has_value());
  EXPECT_EQ(none.no_interval,
            "too few runs for 95%: the widest interval (smallest to largest difference) has 90%");
  const ShiftEstimate ninety = hodges_lehmann_two_sample(x, y, 0.9);
  ASSERT_TRUE(ninety.interval.has_value());
  EXPECT_TRUE(ninety.no_interval.empty());
  EXPECT_EQ(ninety.interval->rank, 1);
  EXPECT_DOUBLE_EQ(ninety.interval->lower, 1.0);
  EXPECT_DOUBLE_EQ(ninety.interval->upper, 5.0);
  EXPECT_NEAR(ninety.interval->achieved_level, 0.9, 1e-15);
  const ShiftEstimate eighty = hodges_lehmann_two_sample(x, y, 0.8);
  ASSERT_TRUE(eighty.interval.has_value());
  EXPECT_EQ(eighty.interval->rank, 2);
  EXPECT_DOUBLE_EQ(eighty.interval->lower, 2.0);
  EXPECT_DOUBLE_EQ(eighty.interval->upper, 4.0);
  EXPECT_NEAR(eighty.interval->achieved_level, 0.8, 1e-15);
}

TEST(HodgesLehmannTwoSample, HollanderWolfeChorioamnionAndItsMirror) {
  // Hollander & Wolfe (1999), Sections 4.1–4.3: permeability of the chorioamnion at term (x) and
  // at 12–26 weeks (y). The book's estimate 0.305; the interval's rank k = 9 and level
  // 1 − 2 P(U ≤ 8) = 0.96004 by enumerating all C(15, 5) arrangements (Python, itertools).
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const ShiftEstimate e = hodges_lehmann_two_sample(x, y, 0.95);
  EXPECT_NEAR(e.estimate, 0.305, 1e-12);
  ASSERT_TRUE(e.interval.has_value());
  EXPECT_EQ(e.method, IntervalMethod::Exact);
  EXPECT_EQ(e.interval->rank, 9);
  EXPECT_NEAR(e.interval->lower, -0.15, 1e-12);
  EXPECT_NEAR(e.interval->upper, 0.76, 1e-12);
  EXPECT_NEAR(e.interval->achieved_level, 0.9600399600399601, 1e-12);
  EXPECT_GE(e.interval->achieved_level, 0.95);
  // y over x: the shift and the interval mirrored, the same level.
  const ShiftEstimate m = hodges_lehmann_two_sample(y, x, 0.95);
  EXPECT_DOUBLE_EQ(m.estimate, -e.estimate);
  ASSERT_TRUE(m.interval.has_value());
  EXPECT_DOUBLE_EQ(m.interval->lower, -e.interval->upper);
  EXPECT_DOUBLE_EQ(m.interval->upper, -e.interval->lower);
  EXPECT_DOUBLE_EQ(m.interval->achieved_level, e.interval->achieved_level);
}

TEST(HodgesLehmannTwoSample, ExactAtTheLimitNormalAbove) {
  // x = 0..n−1 against y = x + 10.5: every difference is an integer − 10.5, median −10.5.
  // n = 50, exact: k = 966 from SciPy 1.10's exact Mann–Whitney distribution (_mwu_state.cdf),
  // level 1 − 2 P(U ≤ 965) = 0.9504522764011537. n = 51, normal: k = floor(1300.5 − 1.96 σ + ½)
  // with σ² = 51·51·103/12, level 1 − 2 Q((1300.5 − k + ½) / σ) (scipy.stats.norm).
  for (const int n : {50, 51}) {
    std::vector<double> x, y;
    for (int i = 0; i < n; ++i) {
      x.push_back(i);
      y.push_back(i + 10.5);
    }
    const ShiftEstimate e = hodges_lehmann_two_sample(x, y, 0.95);
    EXPECT_DOUBLE_EQ(e.estimate, -10.5);
    ASSERT_TRUE(e.interval.has_value());
    EXPECT_DOUBLE_EQ(e.interval->lower, -16.5);
    EXPECT_DOUBLE_EQ(e.interval->upper, -4.5);
    if (n == 50) {
      EXPECT_EQ(e.method, IntervalMethod::Exact);
      EXPECT_EQ(e.interval->rank, 966);
      EXPECT_NEAR(e.interval->achieved_level, 0.9504522764011537, 1e-12);
    } else {
      EXPECT_EQ(e.method, IntervalMethod::NormalApproximation);
      EXPECT_EQ(e.interval->rank, 1008);
      EXPECT_NEAR(e.interval->achieved_level, 0.9501166900602861, 1e-12);
    }
  }
}

TEST(HodgesLehmannTwoSample, TiesUseTheNormalApproximation) {
  // Pooled ties: the rank comes from the tie-corrected normal. {1, 2, 2, 3, 5} − {2, 3, 4, 4, 6,
  // 7}: σ² = 30/12 · (12 − 36/110) as in Mann–Whitney; k = floor(15 − 1.96 σ + ½) = 4, level 1 − 2
  // Q((15 − 4 + ½) / σ) = 0.9667319499783602 (scipy.stats.norm).
  const std::vector<double> x = {1, 2, 2, 3, 5}, y = {2, 3, 4, 4, 6, 7};
  const ShiftEstimate e = hodges_lehmann_two_sample(x, y, 0.95);
  EXPECT_EQ(e.method, IntervalMethod::NormalApproximation);
  EXPECT_DOUBLE_EQ(e.estimate, -2.0);
  ASSERT_TRUE(e.interval.has_value());
  EXPECT_EQ(e.interval->rank, 4);
  // The 30 differences sorted: −6 −5 −5 −5 −4 ... 0 1 1 1 2 3: 4th smallest −5, 4th largest 1.
  EXPECT_DOUBLE_EQ(e.interval->lower, -5.0);
  EXPECT_DOUBLE_EQ(e.interval->upper, 1.0);
  EXPECT_NEAR(e.interval->achieved_level, 0.9667319499783602, 1e-12);
  EXPECT_THROW(hodges_lehmann_two_sample(x, {}, 0.95), InternalError);
  EXPECT_THROW(hodges_lehmann_two_sample(x, y, 1.0), InternalError);
  EXPECT_THROW(hodges_lehmann_two_sample(x, y, 0.0), InternalError);
}

TEST(HodgesLehmannPaired, HollanderWolfeExample33AndItsMirror) {
  // Hollander & Wolfe (1999), Examples 3.2–3.3 (the data of Example 3.1): estimate 0.46 and the
  // interval (0.010, 0.786) at 96.1% = 1 − 2 · 20/512, k = 6 (checked by enumerating the 2^9
  // sign patterns in Python).
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const ShiftEstimate e = hodges_lehmann_paired(x, y, 0.95);
  EXPECT_EQ(e.method, IntervalMethod::Exact);
  EXPECT_NEAR(e.estimate, 0.46, 1e-12);
  ASSERT_TRUE(e.interval.has_value());
  EXPECT_EQ(e.interval->rank, 6);
  EXPECT_NEAR(e.interval->lower, 0.010, 1e-12);
  EXPECT_NEAR(e.interval->upper, 0.786, 1e-12);
  EXPECT_NEAR(e.interval->achieved_level, 0.9609375, 1e-15);
  const ShiftEstimate m = hodges_lehmann_paired(y, x, 0.95);
  EXPECT_DOUBLE_EQ(m.estimate, -e.estimate);
  ASSERT_TRUE(m.interval.has_value());
  EXPECT_DOUBLE_EQ(m.interval->lower, -e.interval->upper);
  EXPECT_DOUBLE_EQ(m.interval->upper, -e.interval->lower);
}

TEST(HodgesLehmannPaired, SmallSamplesHaveNoIntervalAtTheLevel) {
  // d = 10, 6, 3: Walsh averages 3 4.5 6 6.5 8 10, median 6.25; with 2^3 = 8 sign patterns the
  // widest interval has 1 − 2/8 = 75%.
  const std::vector<double> x = {20, 16, 13}, y = {10, 10, 10};
  const ShiftEstimate e = hodges_lehmann_paired(x, y, 0.95);
  EXPECT_DOUBLE_EQ(e.estimate, 6.25);
  EXPECT_FALSE(e.interval.has_value());
  EXPECT_EQ(e.no_interval,
            "too few runs for 95%: the widest interval (smallest to largest Walsh average) has "
            "75%");
  const ShiftEstimate wide = hodges_lehmann_paired(x, y, 0.75);
  ASSERT_TRUE(wide.interval.has_value());
  EXPECT_DOUBLE_EQ(wide.interval->lower, 3.0);
  EXPECT_DOUBLE_EQ(wide.interval->upper, 10.0);
}

TEST(HodgesLehmannPaired, ExactAtTheLimitNormalAboveAndZerosCount) {
  // d_i = ±(i + 1), negative for every fourth i. n = 50, exact: k = 435 from SciPy 1.10's exact
  // signed-rank distribution (_get_wilcoxon_distr), level 0.9505535931993983; n = 51, normal:
  // k = floor(663 − 1.96 σ + ½) = 454, σ² = 51·52·103/24, level 0.9504399005207006.
  for (const int n : {50, 51}) {
    std::vector<double> x, y(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i)
      x.push_back((i % 4 == 0 ? -1.0 : 1.0) * (i + 1));
    const ShiftEstimate e = hodges_lehmann_paired(x, y, 0.95);
    ASSERT_TRUE(e.interval.has_value());
    EXPECT_EQ(e.method, n == 50 ? IntervalMethod::Exact : IntervalMethod::NormalApproximation);
    EXPECT_DOUBLE_EQ(e.estimate, n == 50 ? 15.0 : 15.5);
    EXPECT_EQ(e.interval->rank, n == 50 ? 435 : 454);
    EXPECT_DOUBLE_EQ(e.interval->lower, n == 50 ? 5.5 : 6.5);
    EXPECT_DOUBLE_EQ(e.interval->upper, n == 50 ? 22.5 : 23.5);
    EXPECT_NEAR(e.interval->achieved_level, n == 50 ? 0.9505535931993983 : 0.9504399005207006,
                1e-12);
  }
  // A zero difference stays in (Walsh averages of all n) and makes the rank normal.
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 0}, y(8, 0.0);
  const ShiftEstimate z = hodges_lehmann_paired(x, y, 0.95);
  EXPECT_EQ(z.method, IntervalMethod::NormalApproximation);
  EXPECT_DOUBLE_EQ(z.estimate, 3.5);
  EXPECT_THROW(hodges_lehmann_paired(x, std::vector<double>{1.0}, 0.95), InternalError);
  EXPECT_THROW(hodges_lehmann_paired({}, {}, 0.95), InternalError);
}

}  // namespace
}  // namespace snakebot::report
