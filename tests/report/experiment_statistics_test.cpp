// Table 2's statistics over a synthetic experiment folder: the best-of-run summary, successes,
// Koza's effort, the population it needs, the robust value, the Mann–Whitney tests on both metrics.
#include "report/experiment_statistics.hpp"
#include "report/report_markdown.hpp"
#include "support/experiment_fixture.hpp"
#include "support/run_folder_fixture.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

class ExperimentStatisticsTest : public testing::ExperimentFolderTest {};

TEST_F(ExperimentStatisticsTest, Table2Values) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ASSERT_EQ(ex.arms.size(), 2u);
  EXPECT_EQ(ex.arms[0].name, "canonical");
  EXPECT_EQ(ex.arms[1].name, "gt");
  const auto rows = table2(ex, {});
  const ApproachStatistics& c = rows[0];
  EXPECT_EQ(c.finished_runs, 4);
  EXPECT_DOUBLE_EQ(c.best_of_run.mean, 56.25);
  EXPECT_DOUBLE_EQ(c.best_of_run.median, 50.0);
  EXPECT_EQ(c.successes, 1);
  EXPECT_DOUBLE_EQ(c.success_percent, 25.0);
  ASSERT_TRUE(c.population.has_value());
  EXPECT_EQ(*c.population, 20);
  // One run of four succeeds at generation 4: P = 0.25, R = ceil(ln 0.01 / ln 0.75) = 17,
  // E = 20 · 5 · 17.
  ASSERT_TRUE(c.effort.effort.has_value());
  EXPECT_DOUBLE_EQ(*c.effort.effort, 20.0 * 5 * 17);
  const ApproachStatistics& g = rows[1];
  EXPECT_EQ(g.successes, 2);
  // gt successes: run 1 crosses 100 at stage-2 generation 3 (10 + 100·3/3 = 110 > 100; at 2 it
  // is 76.7), run 2 at generation 2 (125; at 1 it is 67.5); plus 3 stage-1 generations each:
  // cumulative generations 6 and 5. P(5) = 1/3 → R = 12, I = 20·6·12 = 1440; P(6) = 2/3 → R = 5,
  // I = 20·7·5 = 700.
  ASSERT_TRUE(g.effort.effort.has_value());
  EXPECT_DOUBLE_EQ(*g.effort.effort, 700.0);
  EXPECT_EQ(g.effort.best_generation, 6);
  EXPECT_EQ(g.effort.runs_needed, 5);
}

TEST_F(ExperimentStatisticsTest, Table2HasTheRobustValueAndMannWhitneyOnBothMetrics) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  const std::vector<RunRobustValue> robust = testing::fixture_robust_values();
  const auto rows = table2(ex, {}, robust);
  EXPECT_EQ(rows[0].robust.n, 4);
  EXPECT_EQ(rows[0].robust_trials, 10);
  EXPECT_DOUBLE_EQ(rows[0].robust.mean, 12.75);
  EXPECT_DOUBLE_EQ(rows[0].robust.median, 8.0);
  EXPECT_EQ(rows[1].robust.n, 3) << "gt run 9 is not a finished run";
  EXPECT_DOUBLE_EQ(rows[1].robust.mean, 50.0);
  EXPECT_DOUBLE_EQ(rows[1].robust.std_dev, 10.0);
  EXPECT_EQ(table2(ex, {})[0].robust.n, 0) << "no robust values, no robust rows";

  const std::vector<PairTest> tests = pairwise_tests(ex, robust);
  ASSERT_EQ(tests.size(), 2u);
  EXPECT_EQ(tests[0].metric, PairMetric::BestOfRun);
  EXPECT_EQ(tests[1].metric, PairMetric::Robust);
  // canonical {5, 7, 9, 30} against gt {40, 50, 60}: U = 0, exact p = 2 · 1/35.
  EXPECT_DOUBLE_EQ(tests[1].test.u_x, 0.0);
  EXPECT_NEAR(tests[1].test.p_value, 2.0 / 35.0, 1e-15);
  EXPECT_EQ(pairwise_tests(ex).size(), 1u);
}

TEST(SuccessGeneration, CountsStageOneGenerations) {
  RunFolder r;
  r.rows = {testing::stats_row(Stage::Locomotion, 0, 150),
            testing::stats_row(Stage::Locomotion, 1, 160),
            testing::stats_row(Stage::Sensing, 0, 90), testing::stats_row(Stage::Sensing, 1, 100),
            testing::stats_row(Stage::Sensing, 2, 101)};
  EXPECT_EQ(stage1_generations(r), 2);
  // Stage-1 fitness on the plain never counts; 100 is not > 100; 101 at stage-2 generation 2.
  EXPECT_EQ(success_generation(r, 100.0), 4);
  EXPECT_FALSE(success_generation(r, 120.0).has_value());
}

TEST_F(ExperimentStatisticsTest, PopulationOptionOverridesAndMissingPopulationIsSaid) {
  fs::remove(dir_ / "gt" / "run-00" / "config.toml");
  fs::remove(dir_ / "gt" / "run-01" / "config.toml");
  fs::remove(dir_ / "gt" / "run-02" / "config.toml");
  const ExperimentFolder ex = read_experiment_folder(dir_);
  const auto rows = table2(ex, {});
  EXPECT_FALSE(rows[1].population.has_value());
  EXPECT_FALSE(rows[1].effort.effort.has_value());
  ReportOptions o;
  o.population = 200;
  const auto forced = table2(ex, o);
  EXPECT_DOUBLE_EQ(*forced[1].effort.effort, 200.0 * 7 * 5);
  EXPECT_NE(
      table2_markdown(rows, {}).find("n/a (no population_size in config.toml; pass --population)"),
      std::string::npos);
}

}  // namespace
}  // namespace snakebot::report
