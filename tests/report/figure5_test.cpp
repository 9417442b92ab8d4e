// Figure 5: the median and interquartile band of best so far, the median best of generation, faint
// single runs; corridor panels ending at 120, stage 1's range; the paper's panel order in a grid
// without an empty cell; against generations (integer ticks) or evaluations; the line at the
// threshold, where rough terrain switched on, a visible point for a stage of one generation, a
// legend of what is drawn, PNG and PDF (or SVG).
#include "report/figure5.hpp"
#include "support/experiment_fixture.hpp"
#include "support/files.hpp"
#include "support/run_folder_fixture.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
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

// A run of `approach` with `stage1` sensorless generations, then stage-2 bests `bests`; the
// corridor turns rough from stage-2 generation `rough_from` on (never if negative).
void write_run(const fs::path& exp, const std::string& approach, int index,
               const std::vector<double>& bests, int stage1, int rough_from,
               RunStatus status = RunStatus::Finished) {
  std::vector<StatsRow> rows;
  for (int g = 0; g < stage1; ++g)
    rows.push_back(testing::stats_row(Stage::Locomotion, static_cast<std::uint32_t>(g), 30.0 + g));
  for (std::size_t g = 0; g < bests.size(); ++g) {
    StatsRow r = testing::stats_row(
        Stage::Sensing, static_cast<std::uint32_t>(g), bests[g],
        rough_from >= 0 && static_cast<int>(g) >= rough_from ? Terrain::Rough : Terrain::Smooth);
    r.mean = bests[g] / 2;
    r.median = bests[g] / 3;
    r.std_dev = 5;
    rows.push_back(r);
  }
  RunSummary s =
      testing::corridor_summary(bests.back(), static_cast<std::uint32_t>(bests.size() - 1), status);
  // An arm such as gt-literal runs one of the three approaches.
  const std::string runs = approach == "canonical" || approach == "seeding" ? approach : "gt";
  s.approach = runs;
  testing::write_run_folder(run_folder_path(exp, approach, index), s, rows,
                            {"run.approach=\"" + runs + "\""});
}

// Every piece of `text` between an occurrence of `prefix` and the next `end`. (Plain string search:
// GCC 12's <regex> trips -Wmaybe-uninitialized under the sanitizer build.)
std::vector<std::string> after_each(const std::string& text, const std::string& prefix,
                                    const std::string& end) {
  std::vector<std::string> out;
  for (std::size_t at = text.find(prefix); at != std::string::npos;
       at = text.find(prefix, at + prefix.size())) {
    const std::size_t from = at + prefix.size();
    const std::size_t to = text.find(end, from);
    if (to == std::string::npos) break;
    out.push_back(text.substr(from, to - from));
  }
  return out;
}

// How often `literal` occurs in `text`.
std::size_t count(const std::string& text, const std::string& literal) {
  std::size_t n = 0;
  for (std::size_t at = text.find(literal); at != std::string::npos;
       at = text.find(literal, at + literal.size()))
    ++n;
  return n;
}

class Figure5Test : public snakebot::testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    // canonical climbs to 150 (rough from generation 3), gt stays below 60 but has a stage 1
    // reaching 80 on the plain.
    write_run(dir_, "canonical", 0, {20, 40, 60, 90, 150, 150, 150, 150, 150, 150, 150, 150}, 0, 3);
    write_run(dir_, "canonical", 1, {10, 20, 30, 40, 50, 55, 57, 59, 59, 59, 59, 59}, 0, -1);
    write_run(dir_, "gt", 0, {40, 50, 55}, 5, 1);
    write_run(dir_, "gt", 1, {30, 35, 45}, 5, -1, RunStatus::Running);
  }
};

TEST_F(Figure5Test, CorridorPanelsEndAtTheCapWithTheThresholdLine) {
  write_figure5(read_experiment_folder(dir_), dir_, Rendering::ScriptsOnly, 100.0);
  const std::string gp = slurp(dir_ / "fig5.gp");
  const std::vector<std::string> titles = after_each(gp, "set title '", "'");
  ASSERT_EQ(titles, (std::vector<std::string>{"(a) canonical (corridor)", "(b) gt: stage 1 (plain)",
                                              "(c) gt: stage 2 (corridor)"}))
      << gp;
  const std::vector<std::string> ranges = after_each(gp, "set yrange [0:", "]");
  // Every corridor panel ends at 120, the exit, though canonical run 0 reached 150 (an open
  // exit); stage 1 (up to 34) at 120 too; the legend, drawn last, has its [0:1].
  ASSERT_EQ(ranges.size(), 4u) << gp;
  EXPECT_EQ(ranges, (std::vector<std::string>{"120", "120", "120", "1"}));
  EXPECT_EQ(kCorridorFitnessCap, 120.0);
  // Values above the top are drawn at it, and the panel says how many runs have them.
  EXPECT_EQ(count(gp, "atmost(y) = y > 120 ? 120 : y\n"), 3u) << gp;
  EXPECT_EQ(count(gp, "set label '1 run above 120 (open exit), drawn at 120'"), 1u) << gp;
  EXPECT_EQ(gp.find("'fig5_stage2_canonical.dat' using 1:$"), std::string::npos)
      << "every fitness column through atmost()";
  // The line at 100 in every panel, named once in the legend.
  EXPECT_EQ(count(gp, "\n     100 with lines dt 2"), 3u) << gp;
  EXPECT_EQ(count(gp, "fitness 100"), 1u);
}

// Stage 1 on the plain may exceed 120: its axis goes up to its highest upper quartile (x 1.05,
// rounded up), so that the bands show whole; single runs above it are drawn at the top.
TEST_F(Figure5Test, StageOneShowsItsBandsWhole) {
  fs::remove_all(dir_);
  for (int i = 0; i < 4; ++i) {
    std::vector<StatsRow> rows;
    for (int g = 0; g < 3; ++g)
      rows.push_back(testing::stats_row(Stage::Locomotion, static_cast<std::uint32_t>(g),
                                        i == 3 ? 400.0 : 150.0 + 10 * i + g));
    rows.push_back(testing::stats_row(Stage::Sensing, 0, 50));
    RunSummary s = testing::corridor_summary(50, 0);
    s.approach = "gt";
    testing::write_run_folder(run_folder_path(dir_, "gt", i), s, rows, {"run.approach=\"gt\""});
  }
  write_figure5(read_experiment_folder(dir_), dir_, Rendering::ScriptsOnly, 100.0);
  const std::string gp = slurp(dir_ / "fig5.gp");
  // Upper quartile at generation 2: of 152, 162, 172, 400: 229 -> 240.45 -> 250.
  EXPECT_EQ(after_each(gp, "set yrange [0:", "]"), (std::vector<std::string>{"250", "120", "1"}));
  EXPECT_NE(gp.find("set label '1 run above 250, drawn at 250'"), std::string::npos) << gp;
}

// The band and the medians: the quartiles of best so far, the median best of generation, over
// finished runs; a run that ended early keeps its last values; every run's own line is its best
// so far, from its first generation to its last.
TEST_F(Figure5Test, MedianAndInterquartileBandOfBestSoFar) {
  fs::remove_all(dir_);
  write_run(dir_, "canonical", 0, {50, 30, 60, 40}, 0, -1);
  write_run(dir_, "canonical", 1, {10, 20, 30, 40}, 0, -1);
  write_run(dir_, "canonical", 2, {20, 90}, 0, -1);  // ended early
  write_run(dir_, "canonical", 3, {70, 80, 10}, 0, -1, RunStatus::Running);
  write_figure5(read_experiment_folder(dir_), dir_, Rendering::ScriptsOnly, 100.0);
  EXPECT_EQ(slurp(dir_ / "fig5_stage2_canonical.dat"),
            "# generation best_so_far_q1 best_so_far_median best_so_far_q3 "
            "best_of_generation_median runs then best_so_far of each run: finished:3 "
            "unfinished:1\n"
            "0 15 20 35 20 3 50 10 20 70\n"
            "1 35 50 70 30 3 50 20 90 80\n"
            "2 45 60 75 60 3 60 30 NaN 80\n"
            "3 50 60 75 40 3 60 40 NaN NaN\n");
  const std::string gp = slurp(dir_ / "fig5.gp");
  const std::string file = "'fig5_stage2_canonical.dat' using 1:";
  EXPECT_NE(gp.find(file + "(atmost($2)):(atmost($4)) with filledcurves fc rgb '#303030' fs "
                           "transparent solid"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find(file + "(atmost($3)) with lines lw 2.5 lc rgb '#303030'"), std::string::npos);
  EXPECT_NE(gp.find(file + "(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#303030'"),
            std::string::npos);
  // The single runs, faint, under the band and the medians; the unfinished one dashed.
  for (const int column : {7, 8, 9})
    EXPECT_LT(gp.find(file + "(atmost($" + std::to_string(column) + ")) with lines lw 0.5"),
              gp.find("with filledcurves"))
        << column;
  EXPECT_NE(gp.find(file + "(atmost($10)) with lines lw 0.5 lc rgb '#b0303030' dt 2"),
            std::string::npos);
  for (const char* entry :
       {"'median of best so far'", "'interquartile band'", "'median best of generation'",
        "'single runs: best so far'", "'unfinished runs'", "'canonical: 3 finished runs'"})
    EXPECT_EQ(count(gp, entry), 1u) << entry;
}

// A panel of many runs (stage 1 of three arms of 25 runs is 75) draws them fainter, so that the
// band and the medians still stand out; stage 1 gathers every two-stage arm's runs.
TEST_F(Figure5Test, ManyRunsAreDrawnFainter) {
  fs::remove_all(dir_);
  for (int i = 0; i < 10; ++i)
    for (const char* arm : {"seeding", "gt", "gt-literal"})
      write_run(dir_, arm, i, {30, 40}, 2, -1);
  write_figure5(read_experiment_folder(dir_), dir_, Rendering::ScriptsOnly, 100.0);
  const std::string gp = slurp(dir_ / "fig5.gp");
  // Stage 1: 30 runs, nearly transparent; each corridor panel: 10, less so.
  EXPECT_EQ(count(gp, "'fig5_stage1_gt.dat' using 1:"), 13u) << "10 runs, the band, 2 medians";
  EXPECT_EQ(count(gp, "with lines lw 0.5 lc rgb '#d0c02020'"), 10u) << gp;
  EXPECT_EQ(count(gp, "with lines lw 0.5 lc rgb '#b0c02020'"), 10u) << gp;
  EXPECT_EQ(count(gp, "lw 0.5 lc rgb '#d0"), 30u);
}

// Arms that share a stage 1 (experiment.shared_stage1) draw its runs once, from DIR/stage1, in a
// colour of their own; an arm with a stage 1 of its own keeps its series beside them.
TEST_F(Figure5Test, ASharedStage1IsDrawnOnce) {
  fs::remove_all(dir_);
  for (int i = 0; i < 3; ++i)
    testing::write_shared_stage1_run(dir_, i, {30.0 + i, 31.0 + i, 32.0 + i, 33.0 + i},
                                     i == 2 ? RunStatus::Stopped : RunStatus::Finished);
  for (const char* arm : {"seeding", "gt"})
    for (int i = 0; i < 2; ++i)
      write_run(dir_, arm, i, {40, 50}, 0, -1);
  write_run(dir_, "gt-literal", 0, {40, 50}, 3, -1);
  ExperimentFolder ex = read_experiment_folder(dir_);
  attach_shared_stage1(ex, {"seeding", "gt"});
  write_figure5(ex, dir_, Rendering::ScriptsOnly, 100.0, Figure5X::Generations, {"seeding", "gt"});
  const std::string gp = slurp(dir_ / "fig5.gp");
  EXPECT_EQ(after_each(gp, "set title '", "'"),
            (std::vector<std::string>{
                "(a) stage 1 (plain, sensorless)", "(b) seeding: stage 2 (corridor)",
                "(c) gt: stage 2 (corridor)", "(d) gt-literal: stage 2 (corridor)"}))
      << gp;
  EXPECT_TRUE(fs::exists(dir_ / "fig5_stage1_shared.dat"));
  EXPECT_TRUE(fs::exists(dir_ / "fig5_stage1_gt-literal.dat"));
  EXPECT_FALSE(fs::exists(dir_ / "fig5_stage1_seeding.dat"));
  EXPECT_FALSE(fs::exists(dir_ / "fig5_stage1_gt.dat"));
  // The three stage-1 runs, the stopped one dashed and outside the quartiles.
  EXPECT_EQ(count(gp, "'fig5_stage1_shared.dat' using 1:"), 6u) << "3 runs, the band, 2 medians";
  const std::string data = slurp(dir_ / "fig5_stage1_shared.dat");
  EXPECT_NE(data.substr(0, data.find('\n')).find("finished:2 unfinished:1"), std::string::npos)
      << data;
  EXPECT_NE(gp.find("with lines lw 2.5 lc rgb '#6a3d9a'"), std::string::npos) << gp;
  EXPECT_EQ(count(gp, "'stage 1: 2 finished runs'"), 1u) << gp;
  EXPECT_EQ(count(gp, "'seeding: 2 finished runs'"), 1u);

  // Shared alone, the panel names the arms that share it.
  fs::remove_all(dir_ / "gt-literal");
  ex = read_experiment_folder(dir_);
  attach_shared_stage1(ex, {"seeding", "gt"});
  write_figure5(ex, dir_, Rendering::ScriptsOnly, 100.0, Figure5X::Generations, {"seeding", "gt"});
  EXPECT_EQ(after_each(slurp(dir_ / "fig5.gp"), "set title '", "'")[0],
            "(a) stage 1 (plain) of seeding and gt");
}

TEST_F(Figure5Test, GenerationTicksAreIntegers) {
  write_figure5(read_experiment_folder(dir_), dir_, Rendering::ScriptsOnly, 100.0);
  const std::string gp = slurp(dir_ / "fig5.gp");
  // canonical: 12 generations, 0..11 in steps of 2; gt stage 1: 0..4 by 1; gt stage 2: 0..2 by 1.
  EXPECT_EQ(after_each(gp, "set xrange [", "]"),
            (std::vector<std::string>{"0:11", "0:4", "0:2", "0:1"}))
      << "the last, the legend's own";
  EXPECT_EQ(after_each(gp, "set xtics 0,", "\n"), (std::vector<std::string>{"2", "1", "1"}));
  EXPECT_EQ(count(gp, "set format x '%.0f'"), 3u);
}

// Against evaluations: the data's first column is stats.csv's cumulative `evaluations`, the
// corridor panels share one range (a stage 2 after a stage 1 starts where it ended), the label
// says so.
TEST_F(Figure5Test, AgainstEvaluations) {
  fs::remove_all(dir_);
  for (int i = 0; i < 2; ++i) {
    std::vector<StatsRow> rows;
    std::uint64_t evaluations = 0;
    for (int g = 0; g < 3; ++g) {
      rows.push_back(testing::stats_row(Stage::Locomotion, static_cast<std::uint32_t>(g), 30 + g));
      rows.back().evaluations = evaluations += 50;
    }
    for (int g = 0; g < 2; ++g) {
      rows.push_back(testing::stats_row(Stage::Sensing, static_cast<std::uint32_t>(g), 40 + g));
      rows.back().evaluations = evaluations += 50 + 10 * i;
    }
    RunSummary s = testing::corridor_summary(41, 1);
    s.approach = "gt";
    testing::write_run_folder(run_folder_path(dir_, "gt", i), s, rows, {"run.approach=\"gt\""});
  }
  std::vector<StatsRow> rows;
  for (int g = 0; g < 4; ++g) {
    rows.push_back(testing::stats_row(Stage::Sensing, static_cast<std::uint32_t>(g), 20 + g));
    rows.back().evaluations = 50u * static_cast<std::uint64_t>(g + 1);
  }
  RunSummary canonical = testing::corridor_summary(23, 3);
  canonical.approach = "canonical";
  testing::write_run_folder(run_folder_path(dir_, "canonical", 0), canonical, rows,
                            {"run.approach=\"canonical\""});
  const ExperimentFolder ex = read_experiment_folder(dir_);

  write_figure5(ex, dir_, Rendering::ScriptsOnly, 100.0, Figure5X::Evaluations);
  const std::string gp = slurp(dir_ / "fig5.gp");
  // gt's stage 2 after its stage 1's 150 evaluations: 200 and 250 (run 1: 210, 270); the runs
  // on the union of their points, each held from its first to its last.
  EXPECT_EQ(slurp(dir_ / "fig5_stage2_gt.dat"),
            "# evaluations best_so_far_q1 best_so_far_median best_so_far_q3 "
            "best_of_generation_median runs then best_so_far of each run: finished:2 "
            "unfinished:0\n"
            "200 40 40 40 40 1 40 NaN\n"
            "210 40 40 40 40 2 40 40\n"
            "250 40.25 40.5 40.75 40.5 2 41 40\n"
            "270 41 41 41 41 2 NaN 41\n");
  EXPECT_EQ(slurp(dir_ / "fig5_stage1_gt.dat").substr(0, 14), "# evaluations ");
  EXPECT_EQ(after_each(gp, "set xlabel '", "'"),
            (std::vector<std::string>{"generation", "evaluations", "evaluations",
                                      "evaluations, both stages"}))
      << gp;
  // The corridor panels (a) and (c) on 0..270, stage 1 on its own 0..150.
  EXPECT_EQ(after_each(gp, "set xrange [", "]"),
            (std::vector<std::string>{"0:270", "0:150", "0:270", "0:1"}));

  // Against generations (the default) the same runs give generation numbers.
  write_figure5(ex, dir_, Rendering::ScriptsOnly, 100.0, Figure5X::Generations);
  EXPECT_EQ(slurp(dir_ / "fig5_stage2_gt.dat").substr(0, 13), "# generation ");
  EXPECT_EQ(after_each(slurp(dir_ / "fig5.gp"), "set xrange [", "]"),
            (std::vector<std::string>{"0:3", "0:2", "0:1", "0:1"}));
}

// Where a title's letter is, the panel's place: the paper's order (canonical, stage 1, seeding,
// gt, other arms) in two columns, row by row, and an odd number of panels leaves the last cell
// to the legend, never empty, for 1 to 5 arms.
TEST_F(Figure5Test, PanelsInThePapersOrderWithoutAnEmptyCell) {
  struct Case {
    std::vector<std::string> arms;
    std::vector<std::string> titles;
  };
  const std::vector<Case> cases = {
      {{"canonical"}, {"(a) canonical (corridor)"}},
      {{"gt"}, {"(a) gt: stage 1 (plain)", "(b) gt: stage 2 (corridor)"}},
      {{"canonical", "gt"},
       {"(a) canonical (corridor)", "(b) gt: stage 1 (plain)", "(c) gt: stage 2 (corridor)"}},
      {{"seeding", "gt"},
       {"(a) stage 1 (plain, sensorless)", "(b) seeding: stage 2 (corridor)",
        "(c) gt: stage 2 (corridor)"}},
      {{"canonical", "seeding", "gt"},
       {"(a) canonical (corridor)", "(b) stage 1 (plain, sensorless)",
        "(c) seeding: stage 2 (corridor)", "(d) gt: stage 2 (corridor)"}},
      {{"canonical", "seeding", "gt", "gt-literal"},
       {"(a) canonical (corridor)", "(b) stage 1 (plain, sensorless)",
        "(c) seeding: stage 2 (corridor)", "(d) gt: stage 2 (corridor)",
        "(e) gt-literal: stage 2 (corridor)"}},
      {{"canonical", "seeding", "gt", "gt-literal", "seeding-b"},
       {"(a) canonical (corridor)", "(b) stage 1 (plain, sensorless)",
        "(c) seeding: stage 2 (corridor)", "(d) gt: stage 2 (corridor)",
        "(e) gt-literal: stage 2 (corridor)", "(f) seeding-b: stage 2 (corridor)"}},
  };
  for (const Case& c : cases) {
    fs::remove_all(dir_);
    for (const std::string& arm : c.arms)
      write_run(dir_, arm, 0, {30, 40}, arm == "canonical" ? 0 : 2, -1);
    write_figure5(read_experiment_folder(dir_), dir_, Rendering::ScriptsOnly, 100.0);
    const std::string gp = slurp(dir_ / "fig5.gp");
    ASSERT_EQ(after_each(gp, "set title '", "'"), c.titles) << gp;
    // The margins of every panel, then of the legend.
    const auto numbers = [&](const char* side) {
      std::vector<double> out;
      for (const std::string& v :
           after_each(gp, std::string("set ") + side + "margin at screen ", "\n"))
        out.push_back(std::stod(v));
      return out;
    };
    const std::vector<double> l = numbers("l"), t = numbers("t"), b = numbers("b");
    const std::size_t n = c.titles.size();
    ASSERT_EQ(l.size(), n + 1) << gp;
    const std::size_t columns = n == 1 ? 1 : 2;
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(l[i], l[i % columns]) << "panel " << i << " in column " << i % columns;
      EXPECT_EQ(t[i], t[i - i % columns]) << "panel " << i << " in row " << i / columns;
      if (i >= columns) {
        EXPECT_LT(t[i], b[i - columns]) << "each row under the one before";
      }
    }
    if (columns == 2) {
      EXPECT_GT(l[1], l[0]);
    }
    const double legend_l = l[n], legend_t = t[n], legend_b = b[n];
    if (n > 1 && n % 2 == 1) {
      // In the last row's empty cell: the right column, across the last panel's height.
      EXPECT_GT(legend_l, l[n - 1] + 0.3) << gp;
      EXPECT_GE(legend_t, t[n - 1]);
      EXPECT_LE(legend_b, b[n - 1]);
    } else {
      EXPECT_LT(legend_t, b[n - 1]) << "under every panel";
    }
  }
}

TEST_F(Figure5Test, MarksWhereRoughTerrainSwitchedOn) {
  write_figure5(read_experiment_folder(dir_), dir_, Rendering::ScriptsOnly, 100.0);
  // canonical run 0 at generation 3 (best so far 90); run 1 never.
  EXPECT_EQ(slurp(dir_ / "fig5_stage2_canonical_rough.dat"),
            "# generation best_so_far run_column: rough terrain switched on\n3 90 7\n");
  EXPECT_EQ(slurp(dir_ / "fig5_stage2_gt_rough.dat"),
            "# generation best_so_far run_column: rough terrain switched on\n1 50 7\n");
  const std::string gp = slurp(dir_ / "fig5.gp");
  EXPECT_NE(gp.find("'fig5_stage2_canonical_rough.dat' using 1:(atmost($2)) with points"),
            std::string::npos);
  EXPECT_EQ(count(gp, "'rough terrain switched on'"), 1u);
  // An unfinished run is dashed, and so named in the legend.
  EXPECT_NE(gp.find("'fig5_stage2_gt.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb "
                    "'#b0c02020' dt 2"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("'unfinished runs'"), std::string::npos);
}

TEST_F(Figure5Test, AStageOfOneGenerationIsDrawnAsPoints) {
  fs::remove_all(dir_);
  write_run(dir_, "canonical", 0, {70}, 0, -1);
  write_run(dir_, "canonical", 1, {30}, 0, -1);
  const FigureResult f =
      write_figure5(read_experiment_folder(dir_), dir_,
                    std::system("command -v gnuplot >/dev/null 2>&1") == 0 ? Rendering::Render
                                                                           : Rendering::ScriptsOnly,
                    100.0);
  const std::string gp = slurp(dir_ / "fig5.gp");
  // A line through one point draws nothing: the runs and the medians are points, the band an
  // error bar, in the middle.
  EXPECT_EQ(gp.find("with lines lw"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("with filledcurves"), std::string::npos) << gp;
  EXPECT_EQ(count(gp, " with points "), 4u) << gp;
  EXPECT_EQ(count(gp, " with yerrorbars "), 1u) << gp;
  EXPECT_NE(gp.find("set xrange [-0.5:0.5]\nset xtics 0,1\n"), std::string::npos);
  EXPECT_EQ(gp.find("'unfinished runs'"), std::string::npos) << "the legend names what is drawn";
  EXPECT_EQ(gp.find("'rough terrain switched on'"), std::string::npos);
  if (f.message != "rendering not requested") {
    ASSERT_TRUE(f.rendered) << f.message;
    EXPECT_EQ(slurp(f.png).substr(1, 3), "PNG");
    EXPECT_TRUE(fs::file_size(f.vector) > 0);
  }
}

// Arms other than the paper's three each have a colour of their own.
TEST_F(Figure5Test, EveryArmHasItsOwnColour) {
  write_run(dir_, "gt-literal", 0, {30, 40}, 2, -1);
  write_run(dir_, "seeding-b", 0, {30, 40}, 2, -1);
  write_figure5(read_experiment_folder(dir_), dir_, Rendering::ScriptsOnly, 100.0);
  const std::string gp = slurp(dir_ / "fig5.gp");
  std::set<std::string> colours;
  for (const char* arm : {"canonical", "gt", "gt-literal", "seeding-b"}) {
    const std::vector<std::string> c =
        after_each(gp,
                   std::string("'fig5_stage2_") + arm +
                       ".dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '",
                   "'");
    ASSERT_EQ(c.size(), 1u) << arm << "\n" << gp;
    colours.insert(c[0]);
  }
  EXPECT_EQ(colours.size(), 4u);
}

}  // namespace
}  // namespace snakebot::report
