// The whole report over synthetic experiment folders: the Markdown and CSV files it writes, the
// robust value from a re-evaluation, Figure 5's data, and a partial experiment counted against its
// design or its run folders.
#include "report/report.hpp"
#include "support/experiment_fixture.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/base/errors.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

using testing::spit;

class ReportTest : public testing::ExperimentFolderTest {};

using testing::write_linear_run;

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
  // canonical {20, 40, 60, 105} against gt {90, 110, 125}: U = 1, exact p = 2 · 2/35, alone in
  // its family (Holm's p the same); A12 = 1/12; the 12 differences' median −57.5, and 4 against
  // 3 runs allow at most 1 − 2/35 = 94.3%.
  EXPECT_NE(md.find("| canonical | gt | Mann–Whitney, exact | 4 | 3 | U A = 1.0, U B = 11.0 | — | "
                    "0.1143 | 0.1143 | 0.08 | -57.5 (too few runs for 95%: the widest interval "
                    "(smallest to largest difference) has 94.3%) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Pairwise tests (two-sided), with effect sizes"), std::string::npos);

  const std::string csv = slurp(dir_ / "report" / "table2.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "approach,total_runs,finished_runs,average,median,std,min,max,runs_above_threshold,"
            "percent_above_threshold,population,effort,effort_generation,effort_runs_needed,"
            "robust_runs,robust_trials,robust_average,robust_median,robust_std,design_runs,"
            "runs_at_120,best_on_smooth_terrain");
  EXPECT_NE(csv.find("\ncanonical,4,4,56.25,50,"), std::string::npos) << csv;
  // The fixture's summaries do not say where their best was found: the last cell is empty.
  EXPECT_NE(csv.find(",20,1700,4,17,0,0,,,,,0,\n"), std::string::npos) << csv;
  const std::string mw = slurp(dir_ / "report" / "pairwise_tests.csv");
  EXPECT_NE(mw.find("\nbest_of_run,canonical,gt,mann_whitney,4,3,1,11,,,,0,0.11428571428571"),
            std::string::npos)
      << mw;
  EXPECT_FALSE(fs::exists(dir_ / "report" / "mann_whitney.csv"));
  for (const char* f : {"runs.csv", "effort.csv", "fig5.gp", "fig5_stage2_canonical.dat",
                        "fig5_stage1_gt.dat", "fig5_stage2_gt.dat"})
    EXPECT_TRUE(fs::exists(dir_ / "report" / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "report" / "fig5_stage1_canonical.dat"));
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
  EXPECT_NE(slurp(dir_ / "report" / "pairwise_tests.csv")
                .find("\nrobust,canonical,gt,mann_whitney,2,1,0,2,"),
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
  write_linear_run(dir_, "gt", 3, 150, 2, 3, RunStatus::Running);
  write_linear_run(dir_, "gt", 4, 5, 1, 2, RunStatus::Stopped);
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

// Counted against the design: every arm of it has a column (one without any run folder too), and
// the runs without a folder are named.
TEST_F(ReportTest, APartialExperimentIsCountedAgainstItsDesign) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ReportOptions o;
  o.rendering = Rendering::ScriptsOnly;
  o.design = DesignedRuns{"exp/experiment.toml", {"canonical", "seeding", "gt"}, 6, {}};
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
  EXPECT_NE(csv.find(",0,0,,,,6,0,0\n"), std::string::npos) << csv;

  // An arm found on disk that the design does not have stays, after the design's arms.
  o.design = DesignedRuns{"exp/experiment.toml", {"gt"}, 3, {}};
  const ReportResult all = write_report(ex, dir_ / "report", o);
  EXPECT_EQ(all.missing_runs, 0);
  const std::string md2 = slurp(all.markdown);
  EXPECT_NE(md2.find("| Statistic | gt | canonical |"), std::string::npos) << md2;
  EXPECT_NE(md2.find("All 7 runs finished (the design's 1 arm × 3 runs"), std::string::npos) << md2;
  EXPECT_NE(md2.find("| Finished runs (of the design's) | 3 (of 3) | 4 (of 4 run folders) |"),
            std::string::npos)
      << md2;
}

// Arms that share stage 1 are compared run by run; a report folder of an older version loses its
// mann_whitney.csv, which pairwise_tests.csv replaces.
TEST_F(ReportTest, ArmsSharingStageOneGetTheSignedRankTest) {
  // seeding runs 0..2 against gt's 90, 110, 125: d = −10, −6, −3 (run 3 has no gt run 3).
  write_linear_run(dir_, "seeding", 0, 80, 4, 3);
  write_linear_run(dir_, "seeding", 1, 104, 4, 3);
  write_linear_run(dir_, "seeding", 2, 122, 4, 3);
  write_linear_run(dir_, "seeding", 3, 70, 4, 3);
  spit(dir_ / "report" / "mann_whitney.csv", "stale\n");
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ReportOptions o;
  o.rendering = Rendering::ScriptsOnly;
  o.design =
      DesignedRuns{"exp/experiment.toml", {"canonical", "seeding", "gt"}, 4, {"seeding", "gt"}};
  const std::string md = slurp(write_report(ex, dir_ / "report", o).markdown);
  // W+ = 0 of 6: exact p = 2/8; Holm over the three best-of-run pairs (p 0.2, 0.1143, 0.25): 0.4.
  EXPECT_NE(md.find("| seeding | gt | signed-rank, exact | 3 | 3 | W+ = 0.0, W− = 6.0 | — | 0.25 | "
                    "0.4 | 0.33 | -6.2 (too few runs for 95%: the widest interval (smallest to "
                    "largest Walsh average) has 75%) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| canonical | seeding | Mann–Whitney, exact | 4 | 4 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("compared run by run with the Wilcoxon signed-rank test"), std::string::npos);
  const std::string csv = slurp(dir_ / "report" / "pairwise_tests.csv");
  EXPECT_NE(csv.find("\nbest_of_run,seeding,gt,wilcoxon_signed_rank,3,3,,,0,6,0,0,0.25,exact,0,"),
            std::string::npos)
      << csv;
  EXPECT_FALSE(fs::exists(dir_ / "report" / "mann_whitney.csv"));
}

TEST_F(ReportTest, ExperimentWithNoRunFoldersIsAnInputError) {
  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty / "gt");
  EXPECT_THROW(read_experiment_folder(empty), InputError);
  EXPECT_THROW(read_experiment_folder(dir_ / "missing"), InputError);
}

}  // namespace
}  // namespace snakebot::report
