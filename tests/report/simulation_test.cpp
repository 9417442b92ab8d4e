// The simulation-backed parts of the report on real genomes: best.xml reading, Figure 6 over the
// corridor map, robustness on unseen maps, and the Eq. 1 check in report.md.
#include "report/simulation.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "worker/trial.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

using testing::spit;

void write_run(const fs::path& dir, double best, const std::string& genome_file) {
  spit(dir / "summary.json",
       "{\"status\": \"finished\", \"best_fitness\": " + std::to_string(best) + "}");
  spit(dir / "stats.csv", "stage,generation,best\n2,0," + std::to_string(best) + "\n");
  spit(dir / "config.toml", "population_size = 10\n");
  if (!genome_file.empty())
    fs::copy_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/" + genome_file,
                  dir / "best.xml");
}

class SimulationReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("snakebot-sim-report-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    write_run(dir_ / "gt" / "run-00", 110, "sidewinder.xml");
    write_run(dir_ / "gt" / "run-01", 90, "stage2-sensing.xml");
    write_run(dir_ / "canonical" / "run-00", 40, "example.xml");
    write_run(dir_ / "canonical" / "run-01", 30, "");  // no best.xml
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SimulationReportTest, BestGenomesAreReadAndMissingOnesListed) {
  const BestGenomes best = read_best_genomes(read_experiment(dir_));
  ASSERT_EQ(best.genomes.size(), 3u);
  EXPECT_EQ(best.genomes[0].approach, "canonical");
  EXPECT_EQ(best.genomes[1].approach, "gt");
  EXPECT_EQ(best.genomes[1].run, 0);
  ASSERT_EQ(best.problems.size(), 1u);
  EXPECT_NE(best.problems[0].find("canonical/run-01/best.xml"), std::string::npos)
      << best.problems[0];
}

TEST_F(SimulationReportTest, RobustnessFigure6AndEq1InTheReport) {
  const Experiment ex = read_experiment(dir_);
  SimulationOptions sim;
  sim.robustness_trials = 2;
  sim.report_seed = 11;
  const Rendering rendering = std::system("command -v gnuplot >/dev/null 2>&1") == 0
                                  ? Rendering::Render
                                  : Rendering::ScriptsOnly;
  const fs::path out = dir_ / "report";
  const ReportExtras extras = simulate_report_extras(ex, out, sim, rendering);

  // Robustness: 3 genomes x 2 unseen maps, finite fitness, per approach.
  ASSERT_TRUE(extras.robustness.has_value());
  ASSERT_EQ(extras.robustness->size(), 2u);
  EXPECT_EQ((*extras.robustness)[0].approach, "canonical");
  EXPECT_EQ((*extras.robustness)[0].genomes, 1);
  EXPECT_EQ((*extras.robustness)[1].trials, 4);
  ASSERT_EQ(extras.robustness_fitness.size(), 3u);
  for (const auto& f : extras.robustness_fitness)
    for (const double v : f)
      EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << v;
  // The same genome on the same unseen trial is the same number (deterministic trials).
  const auto trials = unseen_trials(11, 2);
  snakebot::TrialRunner runner(default_sim_def());
  EXPECT_EQ(
      runner.run(extras.robustness_genomes[1].genome, unseen_corridor_trial(trials[1])).fitness,
      extras.robustness_fitness[1][1]);

  // Figure 6: one per approach, the best finished run's genome on unseen map 0.
  ASSERT_EQ(extras.figure6.size(), 2u);
  const std::string data = slurp(out / "fig6_gt.dat");
  EXPECT_NE(data.find("\n0.0000 "), std::string::npos);
  EXPECT_NE(data.find("\n16.0000 "), std::string::npos) << "a full 16 s trial";
  const std::string map = slurp(out / "fig6_gt_map.dat");
  EXPECT_GT(std::count(map.begin(), map.end(), '\n'), 90 * 6)
      << "walls, tall boxes and 90 small boxes";
  EXPECT_NE(slurp(out / "fig6_gt.gp").find("gt run-00: fitness "), std::string::npos);
  if (rendering == Rendering::Render) {
    ASSERT_TRUE(extras.figure6[1].rendered) << extras.figure6[1].message;
    EXPECT_EQ(slurp(out / "fig6_gt.png").substr(1, 3), "PNG");
  }

  // The report: Eq. 1 in the sidewinder (gt run-00), robustness table, figure 6, the problem.
  ReportOptions o;
  o.rendering = rendering;
  write_report(ex, out, o, extras);
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(
      md.find("This genome has a part of the Eq. 1 form: horizontal: 0.5 · sin(ID + time + 0)"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("horizontal: "), std::string::npos) << "infix from the genome without best.txt";
  EXPECT_NE(md.find("| gt | 2 | 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("canonical/run-01/best.xml"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "robustness.csv"));
  EXPECT_NE(slurp(out / "robustness_trials.csv").find("\ngt,01,1,"), std::string::npos);
  if (rendering == Rendering::Render) {
    EXPECT_NE(md.find("![fig6_gt](fig6_gt.png)"), std::string::npos);
  }
}

}  // namespace
}  // namespace snakebot::report
