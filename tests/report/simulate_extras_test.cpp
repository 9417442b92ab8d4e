// What the simulation adds to a report, on real genomes: best.xml reading, Figure 6 over the
// corridor map, robustness on unseen maps, and the Eq. 1 check in report.md.
#include "report/simulate_extras.hpp"
#include "support/experiment_fixture.hpp"
#include "support/files.hpp"
#include "support/run_folder_fixture.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "common/trial/evolution_trials.hpp"
#include "worker/in_process_evaluator.hpp"
#include "worker/trial.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

using testing::spit;

// A finished run with seed 0 whose best genome (`genome_file`) scored `best` at stage-2
// generation 0 on rough terrain, under the trial policies of a run before they could be chosen.
void write_run(const fs::path& dir, double best, const std::string& genome_file) {
  RunSummary s = testing::corridor_summary(best, 0);
  s.seed = 0;
  testing::write_run_folder(
      dir, s, {testing::stats_row(Stage::Sensing, 0, best, Terrain::Rough)},
      {"gp.population_size=10", "fitness.trial_seeds=\"stage\"", "fitness.map=\"fixed\""});
  if (!genome_file.empty())
    fs::copy_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/" + genome_file,
                  dir / "best.xml");
}

class SimulationReportTest : public snakebot::testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    write_run(dir_ / "gt" / "run-00", 110, "sidewinder.xml");
    write_run(dir_ / "gt" / "run-01", 90, "stage2-sensing.xml");
    write_run(dir_ / "canonical" / "run-00", 40, "example.xml");
    write_run(dir_ / "canonical" / "run-01", 30, "");  // no best.xml
  }
};

TEST_F(SimulationReportTest, BestGenomesAreReadAndMissingOnesListed) {
  const BestGenomes best = read_best_genomes(read_experiment_folder(dir_));
  ASSERT_EQ(best.genomes.size(), 3u);
  EXPECT_EQ(best.genomes[0].approach, "canonical");
  EXPECT_EQ(best.genomes[1].approach, "gt");
  EXPECT_EQ(best.genomes[1].run, 0);
  ASSERT_EQ(best.problems.size(), 1u);
  EXPECT_NE(best.problems[0].find("canonical/run-01/best.xml"), std::string::npos)
      << best.problems[0];
}

TEST_F(SimulationReportTest, RobustnessFigure6AndEq1InTheReport) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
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
  // The same genome on the same unseen trial is the same number (deterministic trials); by
  // default half of the maps, here the second, have their tall boxes rearranged (sides swapped).
  const auto trials = unseen_trials(11, 2, 1);
  EXPECT_EQ(extras.robustness_trials, trials);
  snakebot::TrialRunner runner(default_sim_def());
  EXPECT_EQ(
      runner.run(extras.robustness_genomes[1].genome, unseen_corridor_trial(trials[0])).fitness,
      extras.robustness_fitness[1][0]);
  snakebot::TrialRunner swapped(arranged_sim_def(default_sim_def(), BoxArrangement::SidesSwapped));
  EXPECT_EQ(
      swapped.run(extras.robustness_genomes[1].genome, unseen_corridor_trial(trials[1])).fitness,
      extras.robustness_fitness[1][1]);
  EXPECT_NE(extras.robustness_note.find("1 of the 2 maps have their tall boxes rearranged"),
            std::string::npos)
      << extras.robustness_note;
  EXPECT_NE(extras.robustness_note.find("By map: map 0 as evolved; map 1 sides swapped."),
            std::string::npos)
      << extras.robustness_note;

  // Figure 6: one per approach, the best finished run's genome on its evolution map (the
  // fixture's stats.csv: stage 2, generation 0, rough).
  ASSERT_EQ(extras.figure6.size(), 2u);
  EXPECT_NE(extras.figure6[1].caption.find("**gt**: gt run-00: fitness "), std::string::npos)
      << extras.figure6[1].caption;
  EXPECT_NE(
      extras.figure6[1].caption.find(
          "map seed 1, trial seed " +
          std::to_string(generation_trials(0, TrialPolicy{}, Stage::Sensing, 0, Terrain::Rough)
                             .trial_seeds[0])),
      std::string::npos)
      << extras.figure6[1].caption;
  EXPECT_NE(extras.figure6[1].caption.find(
                "(its evolution map, rough terrain as at stage-2 generation 0; in evolution "
                "110.0 over 1 trial(s))."),
            std::string::npos)
      << extras.figure6[1].caption;
  const std::string data = slurp(out / "fig6_gt.dat");
  EXPECT_NE(data.find("\n0.0000 "), std::string::npos);
  EXPECT_NE(data.find("\n16.0000 "), std::string::npos) << "a full 16 s trial";
  const std::string map = slurp(out / "fig6_gt_map.dat");
  EXPECT_GT(std::count(map.begin(), map.end(), '\n'), 90 * 6)
      << "walls, tall boxes and 90 small boxes";
  EXPECT_NE(slurp(out / "fig6_gt.gp").find("gt run-00: fitness "), std::string::npos);
  if (rendering == Rendering::Render) {
    ASSERT_TRUE(extras.figure6[1].figure.rendered) << extras.figure6[1].figure.message;
    EXPECT_EQ(slurp(out / "fig6_gt.png").substr(1, 3), "PNG");
  }

  // The report: Eq. 1 in the sidewinder (gt run-00), robustness table, figure 6, the problem.
  ReportOptions o;
  o.rendering = rendering;
  write_report(ex, out, o, extras);
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(
      md.find("This genome has a part of the Eq. 1 form: horizontal: 0.3238 · sin(ID + time + "
              "1.571), a term of the output; vertical: 0.5 · sin(ID + time + 0)"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("horizontal: "), std::string::npos) << "infix from the genome without best.txt";
  EXPECT_NE(md.find("| gt | 2 | 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("canonical/run-01/best.xml"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "robustness.csv"));
  const std::string per_trial = slurp(out / "robustness_trials.csv");
  EXPECT_EQ(per_trial.substr(0, per_trial.find('\n')), "approach,run,trial,arrangement,fitness");
  EXPECT_NE(per_trial.find("\ngt,01,0,as evolved,"), std::string::npos) << per_trial;
  EXPECT_NE(per_trial.find("\ngt,01,1,sides swapped,"), std::string::npos) << per_trial;
  EXPECT_NE(md.find("re-evaluated on 2 unseen corridor maps"), std::string::npos) << md;
  EXPECT_NE(md.find("| Mean as evolved | Mean rearranged |"), std::string::npos) << md;
  if (rendering == Rendering::Render) {
    EXPECT_NE(md.find("![Figure 6](fig6.png)"), std::string::npos) << md;
    EXPECT_NE(md.find("Alone: [fig6_gt.png](fig6_gt.png), [fig6_gt."), std::string::npos) << md;
    ASSERT_TRUE(extras.figure6_stacked.has_value());
    EXPECT_TRUE(extras.figure6_stacked->rendered) << extras.figure6_stacked->message;
  }

  // A replay page per approach: its best run's page as `snakebot replay --run` makes it.
  ASSERT_EQ(extras.replays.size(), 2u);
  EXPECT_EQ(extras.replays[1].file, "replay_gt.html");
  EXPECT_EQ(extras.replays[1].run, 0);
  EXPECT_EQ(slurp(out / "replay_gt.html"),
            replay_page_html(replay_best_genome(dir_ / "gt" / "run-00", 0).page));
  EXPECT_NE(md.find("## Replays: the best bots in 3D"), std::string::npos) << md;
  EXPECT_NE(md.find("- [replay_gt.html](replay_gt.html): gt run-00, its best genome in the trial "
                    "that scored it: stage-2 generation 0, in the corridor (rough terrain, map "
                    "seed 1)"),
            std::string::npos)
      << md;
  // The fixture's recorded fitness is made up: the re-run says so.
  EXPECT_NE(md.find("the re-run differs from the recorded 110.0"), std::string::npos) << md;
  EXPECT_NE(md.find("In 3D: [replay_gt.html](replay_gt.html)."), std::string::npos) << md;
}

// --rearranged 0 keeps every map as evolved; more rearranged maps than maps is bad input.
TEST_F(SimulationReportTest, RearrangedMapsAreCountedAndChecked) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  SimulationOptions sim;
  sim.robustness_trials = 2;
  sim.rearranged_trials = 0;
  sim.figure6 = false;
  sim.replays = ReplayPages::Skip;
  const ReportExtras none =
      simulate_report_extras(ex, dir_ / "report", sim, Rendering::ScriptsOnly);
  EXPECT_EQ(none.robustness_trials, unseen_trials(1, 2));
  EXPECT_NE(none.robustness_note.find("0 of the 2 maps have their tall boxes rearranged"),
            std::string::npos)
      << none.robustness_note;
  ASSERT_TRUE(none.robustness.has_value());
  EXPECT_EQ((*none.robustness)[0].trials_rearranged, 0);
  sim.rearranged_trials = 3;
  EXPECT_THROW(simulate_report_extras(ex, dir_ / "report", sim, Rendering::ScriptsOnly),
               InputError);
  sim.rearranged_trials = -1;
  EXPECT_THROW(simulate_report_extras(ex, dir_ / "report", sim, Rendering::ScriptsOnly),
               InputError);
  // Without robustness trials there is nothing to rearrange.
  sim.robustness_trials = 0;
  sim.rearranged_trials = 1;
  EXPECT_THROW(simulate_report_extras(ex, dir_ / "report", sim, Rendering::ScriptsOnly),
               InputError);
}

TEST_F(SimulationReportTest, ReplayPagesCanBeLeftOut) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  SimulationOptions sim;
  sim.robustness_trials = 0;
  sim.replays = ReplayPages::Skip;
  const fs::path out = dir_ / "report";
  const ReportExtras extras = simulate_report_extras(ex, out, sim, Rendering::ScriptsOnly);
  EXPECT_TRUE(extras.replays.empty());
  EXPECT_FALSE(fs::exists(out / "replay_gt.html"));
  EXPECT_EQ(extras.figure6.size(), 2u) << "Figure 6 still drawn";
  ReportOptions o;
  o.rendering = Rendering::ScriptsOnly;
  EXPECT_NE(slurp(write_report(ex, out, o, extras).markdown)
                .find("Not in this report (`--no-replay` was given"),
            std::string::npos);
}

// The shared stage-1 runs' seeds (their pools' first genomes) are re-run on the
// same unseen trials as the arms' bests (row stage1), and each paired arm is tested against them;
// they stay out of the Eq. 1 check, Figure 6 and the replay pages.
TEST_F(SimulationReportTest, SharedStageOneSeedsAreReRunBesideTheArms) {
  testing::write_shared_stage1_run(dir_, 0, {50, 80});
  testing::write_shared_stage1_run(dir_, 1, {50, 80});  // no pool.xml: a problem, left out
  // Run 0's pool: the sidewinder first, then the example genome.
  const std::string genomes = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/";
  write_genomes_file(
      (dir_ / kSharedStage1Folder / "run-00" / kPoolFile).string(),
      {read_genome_file(genomes + "sidewinder.xml"), read_genome_file(genomes + "example.xml")});
  const ExperimentFolder ex = read_experiment_folder(dir_);
  SimulationOptions sim;
  sim.robustness_trials = 2;
  sim.report_seed = 11;
  sim.figure6 = false;
  sim.replays = ReplayPages::Skip;
  const fs::path out = dir_ / "report";
  const ReportExtras extras = simulate_report_extras(ex, out, sim, Rendering::ScriptsOnly);

  ASSERT_TRUE(extras.robustness.has_value());
  ASSERT_EQ(extras.robustness->size(), 3u);
  EXPECT_EQ((*extras.robustness)[2].approach, "stage1");
  EXPECT_EQ((*extras.robustness)[2].genomes, 1);
  ASSERT_EQ(extras.robustness_genomes.size(), 4u);
  const BestOfRun& seed = extras.robustness_genomes.back();
  EXPECT_EQ(seed.approach, "stage1");
  EXPECT_EQ(seed.run, 0);
  EXPECT_EQ(seed.genome, read_genome_file(genomes + "sidewinder.xml")) << "the pool's first";
  // The seed on the same unseen trial as the arms, with its run's settings (the defaults here).
  const auto trials = unseen_trials(11, 2, 1);
  snakebot::TrialRunner runner(default_sim_def());
  EXPECT_EQ(runner.run(seed.genome, unseen_corridor_trial(trials[0])).fitness,
            extras.robustness_fitness.back()[0]);
  EXPECT_EQ(extras.best_genomes.size(), 3u) << "the seeds are not in the Eq. 1 check";
  EXPECT_NE(extras.robustness_note.find(
                "Every finished run's best genome (3), and the seed of every finished shared "
                "stage-1 run (1, row stage1: the first genome of its pool.xml"),
            std::string::npos)
      << extras.robustness_note;
  const auto problem = std::find_if(
      extras.simulation_problems.begin(), extras.simulation_problems.end(),
      [](const std::string& p) { return p.find("stage1/run-01/pool.xml") != std::string::npos; });
  EXPECT_NE(problem, extras.simulation_problems.end());

  ReportOptions o;
  o.rendering = Rendering::ScriptsOnly;
  o.design = DesignedRuns{"exp.toml", {"canonical", "gt"}, 2, {"gt"}};
  write_report(ex, out, o, extras);
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("| stage1 | 1 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("On the robust value against the seed"), std::string::npos) << md;
  EXPECT_NE(md.find("| gt | stage1 | signed-rank"), std::string::npos) << md;
  EXPECT_NE(slurp(out / "pairwise_tests.csv").find("\nrobust_vs_seed,gt,stage1,"),
            std::string::npos);
  EXPECT_NE(slurp(out / "robustness_trials.csv").find("\nstage1,00,0,as evolved,"),
            std::string::npos);
}

TEST_F(SimulationReportTest, Figure6CanUseUnseenMapZero) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  SimulationOptions sim;
  sim.robustness_trials = 0;
  sim.figure6_map = Figure6Map::Unseen;
  const ReportExtras extras =
      simulate_report_extras(ex, dir_ / "report", sim, Rendering::ScriptsOnly);
  ASSERT_EQ(extras.figure6.size(), 2u);
  const UnseenTrial map0 = unseen_trials(1, 1)[0];
  EXPECT_NE(
      extras.figure6[0].caption.find("map seed " + std::to_string(map0.map_seed) + ", trial seed " +
                                     std::to_string(map0.trial_seed) + " (unseen map 0)."),
      std::string::npos)
      << extras.figure6[0].caption;
}

}  // namespace
}  // namespace snakebot::report
