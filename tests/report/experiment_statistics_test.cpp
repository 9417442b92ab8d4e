// Table 2's statistics over a synthetic experiment folder: the best-of-run summary, successes,
// Koza's effort, the population it needs, the robust value, the pairwise tests on both metrics:
// Mann–Whitney, or Wilcoxon signed-rank for arms sharing stage 1, with Holm's p, A12 and the shift.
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
  EXPECT_EQ(c.at_exit, 0);
  EXPECT_EQ(rows[1].at_exit, 1);  // gt's 125
  EXPECT_EQ(c.best_on_smooth, 0);
  EXPECT_EQ(c.best_terrain_unknown, 4) << "the fixture's summaries have no best_trials";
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
  ASSERT_TRUE(tests[1].mann_whitney.has_value());
  EXPECT_DOUBLE_EQ(tests[1].mann_whitney->u_x, 0.0);
  EXPECT_NEAR(tests[1].p_value, 2.0 / 35.0, 1e-15);
  EXPECT_EQ(pairwise_tests(ex).size(), 1u);
}

// A run that reached 120 before the curriculum's rough terrain came, or never got it, found its
// best on smooth terrain: Table 2 counts those runs; a summary without best_trials is unknown.
TEST_F(ExperimentStatisticsTest, CountsTheRunsWhoseBestIsOnSmoothTerrain) {
  fs::remove_all(dir_);
  const auto run = [&](int index, double best, std::optional<Terrain> terrain, RunStatus status) {
    RunSummary s = testing::corridor_summary(best, 3, status);
    if (terrain) {
      BestTrials b;
      b.scene.kind = SceneKind::Corridor;
      b.scene.terrain = *terrain;
      b.scene.map_seed = 3;
      b.trial_seeds = {7};
      s.best_trials = b;
    }
    testing::write_run_folder(run_folder_path(dir_, "gt", index), s,
                              {testing::stats_row(Stage::Sensing, 0, best)},
                              {"run.approach=\"gt\""});
  };
  run(0, 120, Terrain::Smooth, RunStatus::Finished);
  run(1, 55, Terrain::Smooth, RunStatus::Finished);
  run(2, 120, Terrain::Rough, RunStatus::Finished);
  run(3, 90, Terrain::Smooth, RunStatus::Stopped);  // not finished: not counted
  run(4, 80, std::nullopt, RunStatus::Finished);
  const std::vector<ApproachStatistics> rows = table2(read_experiment_folder(dir_), {});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].best_on_smooth, 2);
  EXPECT_EQ(rows[0].best_terrain_unknown, 1);
  EXPECT_EQ(rows[0].at_exit, 2);
  const std::string md = table2_markdown(rows, {});
  EXPECT_NE(md.find("| Runs whose best is on smooth terrain | 2 (1 unknown) |"), std::string::npos)
      << md;
}

TEST_F(ExperimentStatisticsTest, ArmsSharingStageOneArePairedAndHolmAdjustsEachMetric) {
  // seeding: 80, 104, 122 in runs 0..2 (gt: 90, 110, 125) and 70 in run 3, which gt lacks.
  testing::write_linear_run(dir_, "seeding", 0, 80, 4, 3);
  testing::write_linear_run(dir_, "seeding", 1, 104, 4, 3);
  testing::write_linear_run(dir_, "seeding", 2, 122, 4, 3);
  testing::write_linear_run(dir_, "seeding", 3, 70, 4, 3);
  const DesignedRuns design{
      "exp/experiment.toml", {"canonical", "seeding", "gt"}, 4, {"seeding", "gt"}};
  ExperimentFolder found = read_experiment_folder(dir_);
  found.stage1.push_back(found.arms[0].runs[0]);
  const ExperimentFolder ex = against_design(found, design);
  EXPECT_EQ(ex.stage1.size(), 1u) << "the shared stage-1 runs are kept";
  // Robust values: seeding's runs 0, 1 and 3; gt's 0..2 (40, 50, 60); canonical 5, 7, 9, 30.
  std::vector<RunRobustValue> robust = testing::fixture_robust_values();
  robust.push_back({"seeding", 0, 10, 45.0});
  robust.push_back({"seeding", 1, 10, 52.0});
  robust.push_back({"seeding", 3, 10, 1.0});
  const std::vector<PairTest> tests = pairwise_tests(ex, robust, design);
  ASSERT_EQ(tests.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(tests[i].metric, i < 3 ? PairMetric::BestOfRun : PairMetric::Robust);

  // Best-of-run. canonical {20, 40, 60, 105} against seeding {80, 104, 122, 70}: not paired
  // (canonical has no shared stage 1), U = 3 of 16, exact p = 2 · 7/70 = 0.2.
  const PairTest& cs = tests[0];
  EXPECT_EQ(cs.a, "canonical");
  EXPECT_EQ(cs.b, "seeding");
  EXPECT_EQ(cs.test, PairTestKind::MannWhitney);
  ASSERT_TRUE(cs.mann_whitney.has_value());
  EXPECT_FALSE(cs.wilcoxon.has_value());
  EXPECT_EQ(cs.n_b, 4);
  EXPECT_DOUBLE_EQ(cs.mann_whitney->u_x, 3.0);
  EXPECT_NEAR(cs.p_value, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(cs.a12, 3.0 / 16.0);
  const PairTest& cg = tests[1];
  EXPECT_EQ(cg.b, "gt");
  EXPECT_NEAR(cg.p_value, 4.0 / 35.0, 1e-15);
  // seeding against gt, paired over runs 0..2: d = −10, −6, −3, W+ = 0, exact p = 2/8; A12 over
  // the same runs 3/9; the Walsh averages' median −6.25, with no 95% interval from 3 pairs.
  const PairTest& sg = tests[2];
  EXPECT_EQ(sg.a, "seeding");
  EXPECT_EQ(sg.test, PairTestKind::WilcoxonSignedRank);
  ASSERT_TRUE(sg.wilcoxon.has_value());
  EXPECT_FALSE(sg.mann_whitney.has_value());
  EXPECT_EQ(sg.n_a, 3);
  EXPECT_EQ(sg.n_b, 3);
  EXPECT_EQ(sg.wilcoxon->pairs, 3);
  EXPECT_DOUBLE_EQ(sg.wilcoxon->w_plus, 0.0);
  EXPECT_DOUBLE_EQ(sg.wilcoxon->w_minus, 6.0);
  EXPECT_NEAR(sg.p_value, 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(sg.a12, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(sg.shift.estimate, -6.25);
  EXPECT_FALSE(sg.shift.interval.has_value());
  // Holm over the three: sorted 4/35 · 3 = 12/35, 0.2 · 2 = 0.4, 0.25 · 1 → the running max 0.4.
  EXPECT_NEAR(cg.p_holm, 12.0 / 35.0, 1e-15);
  EXPECT_NEAR(cs.p_holm, 0.4, 1e-15);
  EXPECT_NEAR(sg.p_holm, 0.4, 1e-15);

  // Robust: a family of its own. canonical {5, 7, 9, 30} against seeding's {45, 52, 1}: U = 4 of
  // 12, p = 2 · 11/35; against gt {40, 50, 60}: p = 2/35. seeding against gt over the runs with a
  // robust value in both (0 and 1): d = 5, 2, W+ = 3, p = 2 · 1/4.
  EXPECT_EQ(tests[3].n_b, 3);
  EXPECT_NEAR(tests[3].p_value, 22.0 / 35.0, 1e-15);
  EXPECT_NEAR(tests[4].p_value, 2.0 / 35.0, 1e-15);
  ASSERT_TRUE(tests[5].wilcoxon.has_value());
  EXPECT_EQ(tests[5].n_a, 2);
  EXPECT_DOUBLE_EQ(tests[5].wilcoxon->w_plus, 3.0);
  EXPECT_NEAR(tests[5].p_value, 0.5, 1e-15);
  // Holm: 2/35 · 3 = 6/35, 0.5 · 2 = 1, then 22/35 under the running maximum 1.
  EXPECT_NEAR(tests[4].p_holm, 6.0 / 35.0, 1e-15);
  EXPECT_DOUBLE_EQ(tests[5].p_holm, 1.0);
  EXPECT_DOUBLE_EQ(tests[3].p_holm, 1.0);

  // Without the design (or with an empty shared_stage1) every pair is Mann–Whitney.
  for (const PairTest& t : pairwise_tests(ex, robust))
    EXPECT_EQ(t.test, PairTestKind::MannWhitney);
  EXPECT_EQ(pairwise_tests(ex, robust)[2].n_b, 3) << "gt's three finished runs";
}

// Each arm in shared_stage1 is compared with the seeds it started from (the shared stage-1 runs'
// pools' first genomes, approach "stage1" among the robust values), run r against stage-1 run r: a
// family of its own after the two metrics. canonical, outside shared_stage1, gets no such test.
TEST_F(ExperimentStatisticsTest, PairedArmsAreComparedWithTheirSeedsOnTheRobustValue) {
  testing::write_linear_run(dir_, "seeding", 0, 80, 4, 3);
  testing::write_linear_run(dir_, "seeding", 1, 104, 4, 3);
  testing::write_linear_run(dir_, "seeding", 2, 122, 4, 3);
  for (int r = 0; r < 4; ++r)
    testing::write_shared_stage1_run(dir_, r, {60, 100},
                                     r == 3 ? RunStatus::Running : RunStatus::Finished);
  const DesignedRuns design{
      "exp/experiment.toml", {"canonical", "seeding", "gt"}, 3, {"seeding", "gt"}};
  const ExperimentFolder ex = against_design(read_experiment_folder(dir_), design);
  ASSERT_EQ(ex.stage1.size(), 4u);
  // gt 40, 50, 60; seeding 45, 52, 1; the seeds 41, 44, 30 (and 99 for unfinished run 3, left
  // out).
  std::vector<RunRobustValue> robust = testing::fixture_robust_values();
  for (const RunRobustValue& v : std::vector<RunRobustValue>{{"seeding", 0, 10, 45.0},
                                                             {"seeding", 1, 10, 52.0},
                                                             {"seeding", 2, 10, 1.0},
                                                             {kSharedStage1Folder, 0, 10, 41.0},
                                                             {kSharedStage1Folder, 1, 10, 44.0},
                                                             {kSharedStage1Folder, 2, 10, 30.0},
                                                             {kSharedStage1Folder, 3, 10, 99.0}})
    robust.push_back(v);
  const std::vector<PairTest> tests = pairwise_tests(ex, robust, design);
  ASSERT_EQ(tests.size(), 8u) << "3 on best-of-run, 3 on the robust value, 2 against the seeds";
  EXPECT_EQ(tests[5].metric, PairMetric::Robust);
  const PairTest& s = tests[6];
  const PairTest& g = tests[7];
  EXPECT_EQ(s.metric, PairMetric::RobustAgainstSeed);
  EXPECT_EQ(metric_name(s.metric), "robust_vs_seed");
  EXPECT_EQ(s.a, "seeding");
  EXPECT_EQ(s.b, "stage1");
  EXPECT_EQ(s.test, PairTestKind::WilcoxonSignedRank);
  EXPECT_EQ(s.n_a, 3) << "stage-1 run 3 is not finished";
  // seeding − seed: 4, 8, −29: W+ = 1 + 2 = 3 of 6, exact p = 2 · P(W+ ≤ 3) = 2 · 5/8, capped 1.
  ASSERT_TRUE(s.wilcoxon.has_value());
  EXPECT_DOUBLE_EQ(s.wilcoxon->w_plus, 3.0);
  EXPECT_DOUBLE_EQ(s.p_value, 1.0);
  // gt − seed: −1, 6, 30: W+ = 2 + 3 = 5, p = 2 · P(W+ ≥ 5) = 2 · 2/8; the Walsh averages −1,
  // 2.5, 14.5, 6, 18, 30 have the median 10.25.
  EXPECT_EQ(g.a, "gt");
  EXPECT_DOUBLE_EQ(g.wilcoxon->w_plus, 5.0);
  EXPECT_NEAR(g.p_value, 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(g.shift.estimate, 10.25);
  // Holm over these two only: 0.5 · 2 = 1, then 1.
  EXPECT_DOUBLE_EQ(g.p_holm, 1.0);
  EXPECT_DOUBLE_EQ(s.p_holm, 1.0);
  const std::string md = pairwise_markdown(tests);
  EXPECT_NE(md.find("On the robust value against the seed"), std::string::npos) << md;
  EXPECT_NE(md.find("| gt | stage1 | signed-rank"), std::string::npos) << md;

  // Without seeds among the robust values, or without the design, there is no such family.
  EXPECT_EQ(pairwise_tests(ex, testing::fixture_robust_values(), design).size(), 4u)
      << "3 on best-of-run, canonical against gt on the robust value";
  for (const PairTest& t : pairwise_tests(ex, robust))
    EXPECT_NE(t.metric, PairMetric::RobustAgainstSeed);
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
