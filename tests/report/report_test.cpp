// The report over synthetic experiment folders written here: Table 2 values, the Markdown and CSV
// files, Figure 5, and a partial experiment.
#include "report/report.hpp"
#include "support/files.hpp"
#include "support/run_folder_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/experiment_folder.hpp"
#include "common/run_folder.hpp"
#include "common/run_summary.hpp"
#include "common/stats_csv.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

using testing::spit;

// A run whose stage-2 best fitness climbs linearly from `start` to `final_best` over `gens`
// generations, after `stage1` sensorless generations.
void write_run(const fs::path& exp, const std::string& approach, int index, double final_best,
               int gens, int stage1, RunStatus status = RunStatus::Finished, double start = 10.0) {
  std::vector<StatsRow> rows;
  std::uint64_t evals = 0;
  for (int g = 0; g < stage1; ++g) {
    evals += 20;
    rows.push_back(StatsRow{Stage::Locomotion, static_cast<std::uint32_t>(g), evals, 20,
                            50.0 + 5.0 * g, 30, 30, 5, 12, Terrain::Smooth, 1, Incidents{}});
  }
  for (int g = 0; g < gens; ++g) {
    evals += 20;
    const double best = gens == 1 ? final_best : start + (final_best - start) * g / (gens - 1);
    rows.push_back(StatsRow{Stage::Sensing, static_cast<std::uint32_t>(g), evals, 20, best, 20, 20,
                            4, 15, best >= 60 ? Terrain::Rough : Terrain::Smooth, 2, Incidents{}});
  }
  RunSummary s =
      testing::corridor_summary(final_best, static_cast<std::uint32_t>(gens - 1), status);
  s.approach = approach;
  s.seed = static_cast<std::uint64_t>(100 + index);
  s.evaluations = s.simulations = evals;
  s.wall_seconds = 3.5;
  s.reached_target = final_best >= 120;
  testing::write_run_folder(run_folder_path(exp, approach, index), s, rows,
                            {"run.approach=\"" + approach + "\"", "gp.population_size=20"});
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("snakebot-report-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    // canonical: 20, 40, 60, 105 (the last succeeds at generation 4 of 5).
    write_run(dir_, "canonical", 0, 20, 5, 0);
    write_run(dir_, "canonical", 1, 40, 5, 0);
    write_run(dir_, "canonical", 2, 60, 5, 0);
    write_run(dir_, "canonical", 3, 105, 5, 0);
    // gt: 3 stage-1 generations each; 90, 110, 125 (ends early at generation 2 of 3).
    write_run(dir_, "gt", 0, 90, 4, 3);
    write_run(dir_, "gt", 1, 110, 4, 3);
    write_run(dir_, "gt", 2, 125, 3, 3);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReportTest, Table2Values) {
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

TEST_F(ReportTest, MarkdownAndCsvHoldTheValues) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ReportOptions o;
  o.rendering = Rendering::ScriptsOnly;
  const ReportResult r = write_report(ex, dir_ / "report", o);
  EXPECT_EQ(r.finished_runs, 7);
  EXPECT_EQ(r.unfinished_runs, 0);
  const std::string md = slurp(r.markdown);
  EXPECT_NE(md.find("| Statistic | canonical | gt |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Average fitness | 56.2 | 108.3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Median fitness | 50.0 | 110.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Runs with fitness > 100 | 1 (25.0%) | 2 (66.7%) |"), std::string::npos)
      << md;
  EXPECT_NE(
      md.find("| Computational effort E (z = 99%) | 1700 (i = 4, R = 17) | 700 (i = 6, R = 5) |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| *Paper: average* | 43 | 91.2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("All 7 runs finished."), std::string::npos);
  // canonical {20, 40, 60, 105} against gt {90, 110, 125}: U = 1, exact p = 2 · 2/35.
  EXPECT_NE(md.find("| canonical | gt | 4 | 3 | 1.0 | 11.0 | — | 0.1143 | exact |"),
            std::string::npos)
      << md;

  const std::string csv = slurp(dir_ / "report" / "table2.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "approach,total_runs,finished_runs,average,median,std,min,max,runs_above_threshold,"
            "percent_above_threshold,population,effort,effort_generation,effort_runs_needed,"
            "robust_runs,robust_trials,robust_average,robust_median,robust_std,design_runs");
  EXPECT_NE(csv.find("\ncanonical,4,4,56.25,50,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",20,1700,4,17,0,0,,,,\n"), std::string::npos) << csv;
  const std::string mw = slurp(dir_ / "report" / "mann_whitney.csv");
  EXPECT_NE(mw.find("canonical,gt,4,3,1,11,0,0.11428571428571"), std::string::npos) << mw;
  for (const char* f : {"runs.csv", "effort.csv", "fig5.gp", "fig5_stage2_canonical.dat",
                        "fig5_stage1_gt.dat", "fig5_stage2_gt.dat"})
    EXPECT_TRUE(fs::exists(dir_ / "report" / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "report" / "fig5_stage1_canonical.dat"));
}

// Robust values for the fixture's finished runs (canonical 0..3, gt 0..2), and one for a run that
// is not finished (gt 9: no such run), which must stay out.
std::vector<RunRobustValue> fixture_robust() {
  return {{"canonical", 0, 10, 5.0},  {"canonical", 1, 10, 7.0}, {"canonical", 2, 10, 9.0},
          {"canonical", 3, 10, 30.0}, {"gt", 0, 10, 40.0},       {"gt", 1, 10, 50.0},
          {"gt", 2, 10, 60.0},        {"gt", 9, 10, 1000.0}};
}

TEST_F(ReportTest, Table2HasTheRobustValueAndMannWhitneyOnBothMetrics) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  const std::vector<RunRobustValue> robust = fixture_robust();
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

  const std::string md = table2_markdown(rows, {});
  EXPECT_NE(
      md.find("| Robust value: runs re-run (K unseen trials each) | 4 (K = 10) | 3 (K = 10) |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| Robust value: average ± std. dev. | 12.8 ± 11.6 | 50.0 ± 10.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Robust value: median | 8.0 | 50.0 |"), std::string::npos) << md;
  EXPECT_EQ(table2_markdown(table2(ex, {}), {}).find("Robust value"), std::string::npos);
  const std::string pmd = pairwise_markdown(tests);
  const std::size_t best = pmd.find("On best-of-run fitness (");
  const std::size_t rob = pmd.find("On the robust value (");
  ASSERT_NE(best, std::string::npos) << pmd;
  ASSERT_NE(rob, std::string::npos) << pmd;
  EXPECT_LT(best, rob);
  EXPECT_NE(pmd.find("| canonical | gt | 4 | 3 | 0.0 | 12.0 | — | 0.05714 | exact |", rob),
            std::string::npos)
      << pmd;

  const std::string csv = table2_csv(rows);
  EXPECT_NE(csv.find(",robust_runs,robust_trials,robust_average,robust_median,robust_std,"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",4,10,12.75,8,11.6"), std::string::npos) << csv;
  EXPECT_NE(table2_csv(table2(ex, {})).find(",0,0,,,,\n"), std::string::npos);
  const std::string mw = pairwise_csv(tests);
  EXPECT_NE(mw.find("\nbest_of_run,canonical,gt,4,3,1,11,"), std::string::npos) << mw;
  EXPECT_NE(mw.find("\nrobust,canonical,gt,4,3,0,12,0,0.057142857142857"), std::string::npos) << mw;
}

TEST_F(ReportTest, TheReportTakesTheRobustValueFromTheReEvaluation) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ReportExtras extras;
  extras.robustness_note = "NOTE.";
  extras.robustness_genomes = {{"canonical", 0, {}}, {"canonical", 1, {}}, {"gt", 2, {}}};
  extras.robustness_fitness = {{1, 3}, {5, 7}, {20, 40}};
  ReportOptions o;
  o.rendering = Rendering::ScriptsOnly;
  const std::string md = slurp(write_report(ex, dir_ / "report", o, extras).markdown);
  EXPECT_NE(md.find("| Robust value: runs re-run (K unseen trials each) | 2 (K = 2) | 1 (K = 2) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Robust value: average ± std. dev. | 4.0 ± 2.8 | 30.0 ± 0.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("median over the runs. NOTE."), std::string::npos) << md;
  EXPECT_NE(md.find("On the robust value ("), std::string::npos) << md;
  EXPECT_NE(slurp(dir_ / "report" / "mann_whitney.csv").find("\nrobust,canonical,gt,2,1,0,2,"),
            std::string::npos);
  // Without a re-evaluation the report says how to get one.
  const std::string plain = slurp(write_report(ex, dir_ / "report", o).markdown);
  EXPECT_NE(plain.find("No robust value in this report (`snakebot report --robustness K`"),
            std::string::npos)
      << plain;
  EXPECT_EQ(plain.find("On the robust value ("), std::string::npos);
}

TEST_F(ReportTest, Figure5DataHoldsEveryRunAndTheQuartiles) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  write_figure5(ex, dir_ / "report", Rendering::ScriptsOnly);
  std::istringstream data(slurp(dir_ / "report" / "fig5_stage2_gt.dat"));
  std::string header, line;
  std::getline(data, header);
  EXPECT_EQ(header,
            "# generation best_so_far_q1 best_so_far_median best_so_far_q3 "
            "best_of_generation_median runs then best_so_far of each run: finished:3 unfinished:0");
  std::vector<std::string> lines;
  while (std::getline(data, line))
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  // Generation 3: runs 0 and 1 at their last value, run 2 (ended at generation 2) carried
  // forward in the quartiles of 90, 110, 125 but not drawn.
  EXPECT_EQ(lines[3], "3 100 110 117.5 110 3 90 110 NaN");
  EXPECT_EQ(lines[0], "0 10 10 10 10 3 10 10 10");
}

TEST_F(ReportTest, Figure5RendersAPngWithGnuplot) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot not installed";
  const FigureResult f =
      write_figure5(read_experiment_folder(dir_), dir_ / "report", Rendering::Render);
  ASSERT_TRUE(f.rendered) << f.message;
  const std::string png = slurp(f.png);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST_F(ReportTest, PartialExperimentIsSaidSoAndLeavesUnfinishedRunsOut) {
  write_run(dir_, "gt", 3, 150, 2, 3, RunStatus::Running);
  write_run(dir_, "gt", 4, 5, 1, 2, RunStatus::Stopped);
  fs::create_directories(dir_ / "gt" / "run-05");  // started, nothing written yet
  fs::create_directories(dir_ / "gt" / "run-x1");  // not a run folder: ignored
  fs::create_directories(dir_ / "gt" / "run-");
  spit(dir_ / "canonical" / "run-04" / "summary.json", "{\"status\": \"finished\", \"best_");
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ReportOptions o;
  o.rendering = Rendering::ScriptsOnly;
  const ReportResult r = write_report(ex, dir_ / "report", o);
  EXPECT_EQ(r.finished_runs, 7);
  EXPECT_EQ(r.unfinished_runs, 4);
  const std::string md = slurp(r.markdown);
  EXPECT_NE(md.find("**Partial experiment: 7 of 11 runs finished** (the run folders found; no "
                    "experiment.toml gives the design)."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| canonical | 5 | 4 | 0 | 0 | 1 | 0 |\n| gt | 6 | 3 | 1 | 1 | 1 | 0 |"),
            std::string::npos)
      << md;
  // The statistics are those of the finished runs alone.
  EXPECT_NE(md.find("| Average fitness | 56.2 | 108.3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Finished runs (of run folders) | 4 (of 5) | 3 (of 6) |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| gt | run-03 | running | 150.0 | 2 | 1 | running (or ended without a "
                    "signal: `snakebot experiment` resumes it) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| gt | run-04 | stopped | 5.0 | 2 | 0 | stopped by a signal: `snakebot "
                    "experiment` resumes it |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| gt | run-05 | no summary | — | — | — | started, no generation recorded "
                    "yet |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| canonical | run-04 | unreadable | — |"), std::string::npos) << md;
  EXPECT_NE(md.find("summary.json:1: "), std::string::npos) << md;
  // Unfinished runs are drawn (dashed) but stay out of the quartiles (3 runs counted).
  std::istringstream data(slurp(dir_ / "report" / "fig5_stage2_gt.dat"));
  std::string header;
  std::getline(data, header);
  EXPECT_EQ(header,
            "# generation best_so_far_q1 best_so_far_median best_so_far_q3 "
            "best_of_generation_median runs then best_so_far of each run: finished:3 unfinished:2");
  std::string first;
  std::getline(data, first);
  EXPECT_EQ(first, "0 10 10 10 10 3 10 10 10 10 5");
  const std::string runs = slurp(dir_ / "report" / "runs.csv");
  EXPECT_NE(runs.find("\ngt,03,running,0,150,"), std::string::npos) << runs;
}

TEST_F(ReportTest, BestGenomesShowInfixAndTheEq1Check) {
  spit(dir_ / "gt" / "run-02" / "best.txt",
       "horizontal: 0.45 * sin(segment_id + time + 1.5)\nvertical: adf");
  const ExperimentFolder ex = read_experiment_folder(dir_);
  // Without genomes: the infix text and "not checked".
  std::string md = best_genomes_markdown(ex, {}, {});
  EXPECT_NE(md.find("### gt\n\nBest finished run: run-02, fitness 125.0"), std::string::npos) << md;
  EXPECT_NE(md.find("```\nhorizontal: 0.45 * sin(segment_id + time + 1.5)\nvertical: adf\n```"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### canonical\n\nBest finished run: run-03, fitness 105.0"), std::string::npos)
      << md;
  EXPECT_NE(md.find("(no best.txt)"), std::string::npos) << md;
  EXPECT_NE(md.find("Eq. 1 form: not checked (no genome read)."), std::string::npos) << md;

  // With genomes: gt run-02 has C1 · sin(ID + time + C2) as its horizontal output, run-01 one
  // nested in a cos, canonical run-00 none.
  const auto n = [](Symbol s, double v = 0.0) { return Node{s, v}; };
  std::vector<BestOfRun> genomes(3);
  genomes[0] = {"gt", 2, {}};
  genomes[0].genome.horizontal.nodes = {n(Symbol::Mul),  n(Symbol::Constant, 0.45), n(Symbol::Sin),
                                        n(Symbol::Add),  n(Symbol::SegmentId),      n(Symbol::Add),
                                        n(Symbol::Time), n(Symbol::Constant, 1.5)};
  genomes[0].genome.vertical.nodes = {n(Symbol::Adf)};
  genomes[1] = {"gt", 1, {}};
  genomes[1].genome.horizontal.nodes = {n(Symbol::Cos), n(Symbol::Sin), n(Symbol::Add),
                                        n(Symbol::SegmentId), n(Symbol::Time)};
  genomes[1].genome.vertical.nodes = {n(Symbol::Adf)};
  genomes[2] = {"canonical", 0, {}};
  genomes[2].genome.horizontal.nodes = {n(Symbol::Lrf)};
  genomes[2].genome.vertical.nodes = {n(Symbol::Lrf)};
  md = best_genomes_markdown(ex, genomes, {});
  EXPECT_NE(
      md.find("This genome has a part of the Eq. 1 form: horizontal: 0.45 · sin(ID + time + 1.5), "
              "a term of the output."),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("Genomes with an Eq. 1 part: 2 of 2 finished runs (1 as a term of the "
                    "output); 2 of 2 successful (fitness > 100) runs."),
            std::string::npos)
      << md;
  // canonical's best run (03) was not supplied; its run-00 was.
  EXPECT_NE(md.find("Genomes with an Eq. 1 part: 0 of 1 finished runs (0 as a term of the "
                    "output); 0 of 0 successful"),
            std::string::npos)
      << md;
}

// Counted against the design: every arm of it has a column (one without any run folder too), and
// the runs without a folder are named.
TEST_F(ReportTest, APartialExperimentIsCountedAgainstItsDesign) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ReportOptions o;
  o.rendering = Rendering::ScriptsOnly;
  o.design = DesignedRuns{"exp/experiment.toml", {"canonical", "seeding", "gt"}, 6};
  const ReportResult r = write_report(ex, dir_ / "report", o);
  EXPECT_EQ(r.finished_runs, 7);
  EXPECT_EQ(r.unfinished_runs, 11);
  EXPECT_EQ(r.missing_runs, 11);
  EXPECT_EQ(r.design_runs, 18);
  const std::string md = slurp(r.markdown);
  EXPECT_NE(md.find("**Partial experiment: 7 of 18 runs finished** (the design's 3 arms × 6 runs, "
                    "`exp/experiment.toml`)."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| canonical | 6 | 4 | 0 | 0 | 0 | 2 |\n| seeding | 6 | 0 | 0 | 0 | 0 | 6 |\n"
                    "| gt | 6 | 3 | 0 | 0 | 0 | 3 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- canonical: 2 runs: run-04, run-05\n- seeding: all 6 runs (no run folder at "
                    "all)\n- gt: 3 runs: run-03 … run-05\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Statistic | canonical | seeding | gt |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Finished runs (of the design's) | 4 (of 6) | 0 (of 6) | 3 (of 6) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Average fitness | 56.2 | — | 108.3 |"), std::string::npos) << md;
  const std::string runs = slurp(dir_ / "report" / "runs.csv");
  EXPECT_NE(runs.find("\nseeding,00,missing,0,,,,,,,,no run folder: not started yet\n"),
            std::string::npos)
      << runs;
  EXPECT_NE(runs.find("\ngt,05,missing,"), std::string::npos) << runs;
  const std::string csv = slurp(dir_ / "report" / "table2.csv");
  EXPECT_NE(csv.find("\nseeding,0,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0,0,,,,6\n"), std::string::npos) << csv;

  // An arm found on disk that the design does not have stays, after the design's arms.
  o.design = DesignedRuns{"exp/experiment.toml", {"gt"}, 3};
  const ReportResult all = write_report(ex, dir_ / "report", o);
  EXPECT_EQ(all.missing_runs, 0);
  const std::string md2 = slurp(all.markdown);
  EXPECT_NE(md2.find("| Statistic | gt | canonical |"), std::string::npos) << md2;
  EXPECT_NE(md2.find("All 7 runs finished (the design's 1 arm × 3 runs"), std::string::npos) << md2;
  EXPECT_NE(md2.find("| Finished runs (of the design's) | 3 (of 3) | 4 (of 4 run folders) |"),
            std::string::npos)
      << md2;
}

TEST_F(ReportTest, ExperimentWithNoRunFoldersIsAnInputError) {
  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty / "gt");
  EXPECT_THROW(read_experiment_folder(empty), InputError);
  EXPECT_THROW(read_experiment_folder(dir_ / "missing"), InputError);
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

TEST_F(ReportTest, PopulationOptionOverridesAndMissingPopulationIsSaid) {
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
