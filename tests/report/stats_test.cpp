#include "report/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "common/base/errors.hpp"

namespace snakebot::report {
namespace {

TEST(MannWhitney, ExactCompletelySeparatedSamples) {
  // U = 0 has one arrangement of C(6, 3) = 20: p = 2 / 20.
  const std::vector<double> x = {1, 2, 3}, y = {4, 5, 6};
  const MannWhitneyResult r = mann_whitney_u(x, y);
  EXPECT_EQ(r.method, MannWhitneyMethod::Exact);
  EXPECT_DOUBLE_EQ(r.u_x, 0.0);
  EXPECT_DOUBLE_EQ(r.u_y, 9.0);
  EXPECT_NEAR(r.p_value, 0.1, 1e-12);
  // 5 against 5: 2 / C(10, 5) = 2 / 252.
  const std::vector<double> a = {1, 2, 3, 4, 5}, b = {6, 7, 8, 9, 10};
  EXPECT_NEAR(mann_whitney_u(b, a).p_value, 2.0 / 252.0, 1e-12);
}

TEST(MannWhitney, TextbookExampleExactAndAsymptotic) {
  // Mann & Whitney's classic example as in SciPy's documentation: U = 17, exact p = 1/9 (7 of the
  // 126 arrangements have U ≤ 3, doubled), asymptotic p = 0.11134688653314041.
  const std::vector<double> males = {19, 22, 16, 29, 24}, females = {20, 11, 17, 12};
  const MannWhitneyResult r = mann_whitney_u(males, females);
  EXPECT_DOUBLE_EQ(r.u_x, 17.0);
  EXPECT_DOUBLE_EQ(r.u_y, 3.0);
  EXPECT_EQ(r.method, MannWhitneyMethod::Exact);
  EXPECT_NEAR(r.p_value, 1.0 / 9.0, 1e-12);
}

TEST(MannWhitney, NormalApproximationWithTiesAndContinuity) {
  // By hand: U_x = 6.5; tie groups {2,2,2} and {3,3} and {4,4}: Σ(t³ − t) = 24 + 6 + 6 = 36;
  // var = 30/12 · (12 − 36/110) = 29.181818…; z = (|6.5 − 15| − 0.5) / √var = 1.48092755;
  // p = erfc(z/√2) = 0.13862587987892772.
  const std::vector<double> x = {1, 2, 2, 3, 5}, y = {2, 3, 4, 4, 6, 7};
  const MannWhitneyResult r = mann_whitney_u(x, y);
  EXPECT_EQ(r.method, MannWhitneyMethod::NormalApproximation);
  EXPECT_TRUE(r.ties);
  EXPECT_DOUBLE_EQ(r.u_x, 6.5);
  EXPECT_NEAR(r.z, 1.4809275530712105, 1e-12);
  EXPECT_NEAR(r.p_value, 0.13862587987892772, 1e-12);
}

TEST(MannWhitney, LargeSamplesUseTheNormalApproximation) {
  // 51 values each (above the exact limit), interleaved x < y pairs: compare with the formula.
  std::vector<double> x, y;
  for (int i = 0; i < 51; ++i) {
    x.push_back(2.0 * i);
    y.push_back(2.0 * i + 1.0 + (i < 10 ? 100.5 : 0.0));
  }
  const MannWhitneyResult r = mann_whitney_u(x, y);
  EXPECT_EQ(r.method, MannWhitneyMethod::NormalApproximation);
  EXPECT_FALSE(r.ties);
  const double mean = 51.0 * 51.0 / 2.0;
  const double sigma = std::sqrt(51.0 * 51.0 * 103.0 / 12.0);
  const double z = (std::abs(r.u_x - mean) - 0.5) / sigma;
  EXPECT_NEAR(r.p_value, std::erfc(z / std::sqrt(2.0)), 1e-12);
  EXPECT_DOUBLE_EQ(r.u_x + r.u_y, 51.0 * 51.0);
}

TEST(MannWhitney, ExactIsSymmetricAndIdenticalSamplesGiveOne) {
  const std::vector<double> x = {1.5, 3.2, 8.0, 9.1}, y = {2.0, 4.4, 5.0, 7.7, 10.0};
  EXPECT_NEAR(mann_whitney_u(x, y).p_value, mann_whitney_u(y, x).p_value, 1e-15);
  const std::vector<double> same = {5, 5, 5};
  EXPECT_DOUBLE_EQ(mann_whitney_u(same, same).p_value, 1.0);
  EXPECT_THROW(mann_whitney_u(same, {}), InternalError);
}

TEST(MannWhitney, ExactTailAgreesWithTheNormalApproximationForLargerSamples) {
  // 30 against 30 without ties: the exact p and the continuity-corrected normal p are close.
  std::vector<double> x, y;
  for (int i = 0; i < 30; ++i) {
    x.push_back(i * 1.0);
    y.push_back(i * 1.0 + 7.5);
  }
  const MannWhitneyResult exact = mann_whitney_u(x, y);
  ASSERT_EQ(exact.method, MannWhitneyMethod::Exact);
  const double sigma = std::sqrt(30.0 * 30.0 * 61.0 / 12.0);
  const double z = (std::abs(exact.u_x - 450.0) - 0.5) / sigma;
  EXPECT_NEAR(exact.p_value, std::erfc(z / std::sqrt(2.0)), 0.002);
  EXPECT_LT(exact.p_value, 0.05);
}

TEST(MannWhitney, NullCountsAreTheArrangementsByU) {
  // 3 against 3: C(6, 3) = 20 arrangements, U = 0 .. 9, symmetric (counted by hand).
  const std::vector<double> counts = mann_whitney_null_counts(3, 3);
  EXPECT_EQ(counts, (std::vector<double>{1, 1, 2, 3, 3, 3, 3, 2, 1, 1}));
  EXPECT_DOUBLE_EQ(mann_whitney_null_counts(2, 5)[5], mann_whitney_null_counts(5, 2)[5]);
  EXPECT_THROW(mann_whitney_null_counts(0, 3), InternalError);
}

TEST(NormalUpperQuantile, InvertsTheUpperTail) {
  EXPECT_NEAR(normal_upper_quantile(0.025), 1.959963984540054, 1e-12);  // the 97.5% quantile
  EXPECT_NEAR(normal_upper_quantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(normal_upper_quantile(0.975), -1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_upper_tail(normal_upper_quantile(1e-9)), 1e-9, 1e-20);
  EXPECT_THROW(normal_upper_quantile(0.0), InternalError);
  EXPECT_THROW(normal_upper_quantile(1.0), InternalError);
}

TEST(Holm, StepDownIsMonotoneCappedAndInInputOrder) {
  // By hand, sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04; the running
  // maximum makes the last 0.06 (not 0.04): the adjusted values keep the raw values' order.
  const std::vector<double> p = {0.03, 0.04, 0.01, 0.005};
  const std::vector<double> adjusted = holm_adjust(p);
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[2], 0.03);
  EXPECT_DOUBLE_EQ(adjusted[3], 0.02);
  // Capped at 1; equal p-values get equal adjusted values; one test is its own family.
  EXPECT_EQ(holm_adjust(std::vector<double>{0.6, 0.5}), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(holm_adjust(std::vector<double>{0.02, 0.02}), (std::vector<double>{0.04, 0.04}));
  EXPECT_EQ(holm_adjust(std::vector<double>{0.3}), (std::vector<double>{0.3}));
  EXPECT_TRUE(holm_adjust(std::vector<double>{}).empty());
}

TEST(ComputationalEffort, KozaFormulaOnAWorkedExample) {
  // 10 runs, M = 500, successes at generations 3, 5, 5, 8. P = 0.1 from i = 3 (R = 44),
  // 0.3 from i = 5 (R = 13), 0.4 from i = 8 (R = 10): I(3) = 88000, I(5) = 39000,
  // I(7) = 52000, I(8) = 45000, so E = 39000 at i = 5.
  std::vector<std::optional<int>> g(10);
  g[0] = 3;
  g[1] = 5;
  g[2] = 5;
  g[3] = 8;
  const EffortResult e = computational_effort(g, 9, 500, 0.99);
  ASSERT_TRUE(e.effort.has_value());
  EXPECT_DOUBLE_EQ(*e.effort, 39000.0);
  EXPECT_EQ(e.best_generation, 5);
  EXPECT_EQ(e.runs_needed, 13);
  EXPECT_EQ(e.successes, 4);
  ASSERT_EQ(e.cumulative_p.size(), 10u);
  EXPECT_DOUBLE_EQ(e.cumulative_p[2], 0.0);
  EXPECT_TRUE(std::isinf(e.individuals[2]));
  EXPECT_DOUBLE_EQ(e.individuals[3], 88000.0);
  EXPECT_DOUBLE_EQ(e.individuals[7], 52000.0);
  EXPECT_DOUBLE_EQ(e.individuals[8], 45000.0);
}

TEST(ComputationalEffort, AllSucceedNeedsOneRunNoneSucceedHasNoEffort) {
  const std::vector<std::optional<int>> all = {0, 0, 2};
  const EffortResult e = computational_effort(all, 3, 200, 0.99);
  EXPECT_DOUBLE_EQ(*e.effort, 200.0 * 3 * 1);  // i = 2, P = 1, R = 1
  EXPECT_EQ(e.best_generation, 2);
  const std::vector<std::optional<int>> none(5);
  EXPECT_FALSE(computational_effort(none, 40, 200, 0.99).effort.has_value());
  // An exact ratio (z = 0.75, P = 0.5: R = 2) is not rounded up.
  const std::vector<std::optional<int>> half = {0, std::nullopt};
  EXPECT_EQ(computational_effort(half, 0, 10, 0.75).runs_needed, 2);
}

}  // namespace
}  // namespace snakebot::report
