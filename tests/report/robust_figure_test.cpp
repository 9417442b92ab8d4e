// The robust values' figure: its groups (the arms in order, then the stage-1 seeds) with their
// quartiles and best-of-run, the points' fixed spread, the data sets gnuplot's `index` reads, both
// panels and the legend, PNG and PDF (or SVG).
#include "report/robust_figure.hpp"
#include "support/experiment_fixture.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "common/run/experiment_folder.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

class RobustFigureTest : public testing::ExperimentFolderTest {};

std::vector<RunRobustValue> values_with_seeds() {
  std::vector<RunRobustValue> v = testing::fixture_robust_values();
  v.push_back({kSharedStage1Folder, 0, 10, 3.0});
  v.push_back({kSharedStage1Folder, 1, 10, 4.0});
  return v;
}

std::size_t count(const std::string& text, const std::string& literal) {
  std::size_t n = 0;
  for (auto at = text.find(literal); at != std::string::npos; at = text.find(literal, at + 1))
    ++n;
  return n;
}

TEST_F(RobustFigureTest, GroupsAreTheArmsInOrderThenTheSeedsWithQuartilesAndBestOfRun) {
  const std::vector<RobustGroup> groups =
      robust_groups(read_experiment_folder(dir_), values_with_seeds());
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].name, "canonical");
  EXPECT_EQ(groups[0].colour, "#303030");
  EXPECT_EQ(groups[0].robust, (std::vector<double>{5, 7, 9, 30}));
  EXPECT_EQ(groups[0].best_of_run, (std::vector<double>{20, 40, 60, 105}));
  EXPECT_EQ(groups[0].runs, (std::vector<int>{0, 1, 2, 3}));
  // R's type 7 on 5, 7, 9, 30: h = 0.75 and 2.25.
  EXPECT_DOUBLE_EQ(groups[0].q1, 6.5);
  EXPECT_DOUBLE_EQ(groups[0].median, 8.0);
  EXPECT_DOUBLE_EQ(groups[0].q3, 14.25);
  // gt run 9 has no run folder: its value stands beside no best-of-run and is left out.
  EXPECT_EQ(groups[1].name, "gt");
  EXPECT_EQ(groups[1].robust, (std::vector<double>{40, 50, 60}));
  EXPECT_EQ(groups[1].best_of_run, (std::vector<double>{90, 110, 125}));
  EXPECT_EQ(groups[2].name, kSharedStage1Folder);
  EXPECT_EQ(groups[2].label, "stage-1 seeds");
  EXPECT_EQ(groups[2].colour, "#6a3d9a");
  EXPECT_EQ(groups[2].robust, (std::vector<double>{3, 4}));
  ASSERT_EQ(groups[2].best_of_run.size(), 2u);
  EXPECT_TRUE(std::isnan(groups[2].best_of_run[0])) << "a seed has no corridor best-of-run";
  // Without seeds' values there is no seeds' group.
  EXPECT_EQ(robust_groups(read_experiment_folder(dir_), testing::fixture_robust_values()).size(),
            2u);
}

TEST(RobustJitter, FixedByTheRunAloneWithinAQuarterAndApart) {
  std::set<double> seen;
  for (int run = 0; run < 100; ++run) {
    const double j = robust_jitter(run);
    EXPECT_GE(j, -0.25);
    EXPECT_LT(j, 0.25);
    EXPECT_EQ(j, robust_jitter(run));
    seen.insert(j);
  }
  EXPECT_EQ(seen.size(), 100u) << "no two runs share a place";
}

TEST_F(RobustFigureTest, DataSetsPanelsAndLegend) {
  const fs::path out = dir_ / "report";
  const std::vector<RobustGroup> groups =
      robust_groups(read_experiment_folder(dir_), values_with_seeds());
  const FigureResult f = write_robust_figure(groups, 10, out,
                                             std::system("command -v gnuplot >/dev/null 2>&1") == 0
                                                 ? Rendering::Render
                                                 : Rendering::ScriptsOnly);
  const std::string dat = slurp(out / "robust_values.dat");
  // Three data sets, two blank lines apart (what `index` counts).
  EXPECT_EQ(count(dat, "\n\n\n"), 3u) << dat;
  EXPECT_NE(dat.find("# canonical\n0 " + fmt("%.4f", robust_jitter(0)) + " 5.0000 20.0000 0\n"),
            std::string::npos)
      << dat;
  EXPECT_NE(dat.find("\n1 " + fmt("%.4f", 1 + robust_jitter(2)) + " 60.0000 125.0000 2\n"),
            std::string::npos)
      << dat;
  EXPECT_NE(dat.find("# stage-1 seeds\n2 " + fmt("%.4f", 2 + robust_jitter(0)) + " 3.0000 NaN 0\n"),
            std::string::npos)
      << dat;
  const std::string gp = slurp(out / "robust_values.gp");
  EXPECT_NE(gp.find("(a) robust value of each run (K = 10)"), std::string::npos);
  EXPECT_NE(gp.find("set xtics ('canonical' 0, 'gt' 1, 'stage-1 seeds' 2)"), std::string::npos)
      << gp;
  // Each group's box from its lower to its upper quartile and its median bar.
  EXPECT_NE(gp.find("rect from -0.32,6.5000 to 0.32,14.2500 behind fc rgb '#303030'"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("from -0.32,8.0000 to 0.32,8.0000 nohead"), std::string::npos) << gp;
  for (const char* clause : {"index 0 using 2:3 with points pt 7 ps 0.45 lc rgb '#303030'",
                             "index 1 using 2:3 with points pt 7 ps 0.45 lc rgb '#c02020'",
                             "index 2 using 2:3 with points pt 7 ps 0.45 lc rgb '#6a3d9a'",
                             "index 0 using 4:3 with points", "index 1 using 4:3 with points"})
    EXPECT_NE(gp.find(clause), std::string::npos) << clause;
  EXPECT_EQ(gp.find("index 2 using 4:3"), std::string::npos) << "the seeds have no best-of-run";
  // Panel (b) reaches past the cap (gt run 2's 125), its fitness axis to 140.
  EXPECT_NE(gp.find("set xrange [0:145.6]"), std::string::npos) << gp;
  for (const char* text : {"canonical: 4 runs", "gt: 3 runs", "stage-1 seeds: 2 runs",
                           "robust = best-of-run", "box: quartiles, bar: median"})
    EXPECT_NE(gp.find(text), std::string::npos) << text;
  if (f.message != "rendering not requested") {
    ASSERT_TRUE(f.rendered) << f.message;
    EXPECT_EQ(slurp(f.png).substr(1, 3), "PNG");
    EXPECT_TRUE(fs::file_size(f.vector) > 0);
  }
}

}  // namespace
}  // namespace snakebot::report
