// The simulation-backed parts of the report on real genomes: best.xml reading, Figure 6 over the
// corridor map, robustness on unseen maps, and the Eq. 1 check in report.md.
#include "report/simulation.hpp"
#include "support/files.hpp"
#include "support/run_folder_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/effective_config.hpp"
#include "common/errors.hpp"
#include "common/evolution_trials.hpp"
#include "common/experiment_folder.hpp"
#include "common/genome_xml.hpp"
#include "common/run_folder.hpp"
#include "common/run_summary.hpp"
#include "common/stats_csv.hpp"
#include "worker/trial.hpp"
#include "worker/trial_service.hpp"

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
  // The same genome on the same unseen trial is the same number (deterministic trials).
  const auto trials = unseen_trials(11, 2);
  snakebot::TrialRunner runner(default_sim_def());
  EXPECT_EQ(
      runner.run(extras.robustness_genomes[1].genome, unseen_corridor_trial(trials[1])).fitness,
      extras.robustness_fitness[1][1]);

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
  EXPECT_NE(slurp(out / "robustness_trials.csv").find("\ngt,01,1,"), std::string::npos);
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

TEST(EvolutionTrial, IsTheTrialThatFoundTheBest) {
  RunFolder run;
  run.dir = fs::temp_directory_path() / "snakebot-no-such-run";
  run.summary = testing::corridor_summary(50, 4);
  run.summary->seed = 77;
  const StatsRow a = testing::stats_row(Stage::Locomotion, 0, 50);  // stage 1 does not count
  const StatsRow b = testing::stats_row(Stage::Sensing, 3, 40);
  const StatsRow c = testing::stats_row(Stage::Sensing, 4, 50, Terrain::Rough);
  run.rows = {a, b, c, c};
  const std::optional<EvolutionTrial> t = evolution_trial(run);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->generation, 4);
  EXPECT_EQ(t->trial.scene, (SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}));
  EXPECT_EQ(t->trial.trial_seed,
            generation_trials(77, TrialPolicy{}, Stage::Sensing, 4, Terrain::Rough).trial_seeds[0]);
  run.summary->best_fitness = 51;
  EXPECT_FALSE(evolution_trial(run).has_value());
}

// With the trials summary.json records, the re-run is generation_trials() of the run's own
// policies, and a summary that does not match its config is refused.
TEST(EvolutionTrial, ComesFromTheRunsPoliciesAndTheRecordedGeneration) {
  const fs::path dir =
      fs::temp_directory_path() / ("snakebot-evolution-trial-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_config_toml(
      dir, testing::run_config_text({"fitness.trials=2", "fitness.trial_seeds=\"generation\"",
                                     "fitness.map=\"run\"", "fitness.map_seed=4"}));
  const TrialPolicy policy{TrialSeedPolicy::Generation, MapPolicy::Run, 4, 2};
  const GenerationTrials g = generation_trials(77, policy, Stage::Sensing, 6, Terrain::Rough);
  RunFolder run;
  run.dir = dir;
  run.summary = testing::corridor_summary(50, 6);
  run.summary->seed = 77;
  run.summary->best_trials = BestTrials{Stage::Sensing, 6, g.scene, g.trial_seeds};
  const std::optional<EvolutionTrial> t = evolution_trial(run);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->generation, 6);
  EXPECT_EQ(t->trials_per_genome, 2);
  EXPECT_EQ(t->trial, (TrialSpec{g.scene, g.trial_seeds[0]}));
  ASSERT_EQ(t->trials.size(), 2u);
  EXPECT_EQ(t->trials[1], (TrialSpec{g.scene, g.trial_seeds[1]}));
  EXPECT_NE(t->trial.scene.map_seed, 4u) << "the run's own map, not fitness.map_seed";
  // A summary whose trials are not what the config gives.
  run.summary->best_trials->trial_seeds[1] += 1;
  try {
    evolution_trial(run);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("best_trial_seeds"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// A run folder whose best genome (the sidewinder) scored `fitness` in the corridor: 1-second
// trials, [fitness] trials = 2, aggregate = "min", run seed 5, stage-2 generation 3, smooth.
class RerunBestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("snakebot-rerun-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write_config_toml(
        dir_, testing::run_config_text({"fitness.trials=2", "fitness.aggregate=\"min\"",
                                        "fitness.map_seed=4", "fitness.trial_seeds=\"stage\"",
                                        "fitness.map=\"fixed\"", "physics.trial_duration_s=1.0"}));
    fs::copy_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml",
                  dir_ / "best.xml");
    SimDef def;
    def.physics.trial_duration_s = 1.0;
    TrialRunner runner(def);
    const Genome g = read_genome_file((dir_ / "best.xml").string());
    for (std::uint64_t k : {0u, 1u})
      fitness_.push_back(
          runner
              .run(g, TrialSpec{SceneSpec{SceneKind::Corridor, Terrain::Smooth, 4},
                                generation_trials(
                                    5, TrialPolicy{TrialSeedPolicy::Stage, MapPolicy::Fixed, 4, 2},
                                    Stage::Sensing, 3, Terrain::Smooth)
                                    .trial_seeds[k]})
              .fitness);
    write_summary(std::min(fitness_[0], fitness_[1]), Stage::Sensing);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write_summary(double best, Stage stage) {
    RunSummary s = testing::corridor_summary(best, 3);
    s.seed = 5;
    s.stage = stage;
    snakebot::write_summary(dir_, s);
    write_stats(dir_, {testing::stats_row(Stage::Sensing, 2, 1),
                       testing::stats_row(Stage::Sensing, 3, best)});
  }
  fs::path dir_;
  std::vector<double> fitness_;
};

// The cluster's evaluator, as the report sees it: trials in this process, counted.
struct CountingEvaluator final : public BatchEvaluator {
  explicit CountingEvaluator(SimDef d) : def(std::move(d)), here(def, best_genome_rules()) {}
  TrialBatch evaluate(const std::vector<TrialJob>& j) override {
    ++batches;
    jobs += j.size();
    return here.evaluate(j);
  }
  int parallelism() const override { return 1; }
  int ranks() const override { return 1; }
  SimDef def;
  InProcessEvaluator here;
  std::size_t batches = 0;
  std::size_t jobs = 0;
};

TEST_F(RerunBestTest, RerunsEveryTrialThatScoredTheBestAndAggregatesAsTheRun) {
  ASSERT_NE(fitness_[0], fitness_[1]) << "the two trial seeds must differ to test the aggregate";
  const BestRerun r = rerun_best_genome(dir_);
  EXPECT_EQ(r.evolved.generation, 3);
  EXPECT_EQ(r.evolved.aggregate, FitnessAggregate::Minimum);
  ASSERT_EQ(r.evolved.trials.size(), 2u);
  EXPECT_EQ(r.evolved.trials[1].trial_seed,
            generation_trials(5, TrialPolicy{TrialSeedPolicy::Stage, MapPolicy::Fixed, 4, 2},
                              Stage::Sensing, 3, Terrain::Smooth)
                .trial_seeds[1]);
  EXPECT_EQ(r.evolved.trials[0].scene, (SceneSpec{SceneKind::Corridor, Terrain::Smooth, 4}));
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_EQ(r.results[0].fitness, fitness_[0]);
  EXPECT_EQ(r.results[1].fitness, fitness_[1]);
  EXPECT_EQ(r.rerun, std::min(fitness_[0], fitness_[1]));
  EXPECT_EQ(r.recorded, r.rerun);
  EXPECT_EQ(r.results[0].control_steps, 25) << "the run's own 1-second trials";

  // The trials go through the evaluator it is given (the report's way to spread them): with the
  // run's SimDef served, they all go to the served evaluator, as one batch.
  CountingEvaluator served(run_sim_def(read_run_folder(dir_, "", 0)));
  ReportEvaluator evaluator(served, served.def);
  const BestRerun counted = rerun_best_genome(dir_, evaluator);
  EXPECT_EQ(served.batches, 1u);
  EXPECT_EQ(served.jobs, 2u);
  EXPECT_EQ(counted.rerun, r.rerun);
  // Jobs with other settings run here, not on the served evaluator.
  CountingEvaluator unused(default_sim_def());
  ReportEvaluator elsewhere(unused, unused.def);
  EXPECT_EQ(rerun_best_genome(dir_, elsewhere).rerun, r.rerun);
  EXPECT_EQ(unused.jobs, 0u);
  // A recorded fitness the trials do not give back is reported as such, not hidden.
  write_summary(r.rerun + 1.0, Stage::Sensing);
  const BestRerun other = rerun_best_genome(dir_);
  EXPECT_EQ(other.recorded, r.rerun + 1.0);
  EXPECT_EQ(other.rerun, r.rerun);
}

// `snakebot replay --run`'s page: the chosen trial of the re-run, recorded once more.
TEST_F(RerunBestTest, ReplayPageIsTheChosenTrialRecorded) {
  const RunReplay r = replay_best_genome(dir_, 1);
  EXPECT_EQ(r.trial, 1u);
  EXPECT_EQ(r.page.spec, r.rerun.evolved.trials[1]);
  EXPECT_EQ(r.page.result.fitness, fitness_[1]);
  EXPECT_TRUE(r.same_trial);
  EXPECT_TRUE(r.identical);
  ASSERT_FALSE(r.page.rows.empty());
  EXPECT_EQ(r.page.rows.size(), 26u) << "1-second trials: 25 control steps and the start";
  EXPECT_EQ(r.page.title, (dir_ / "best.xml").string());
  EXPECT_EQ(r.which, "trial 1 (0..1) of the 2 trials");
  EXPECT_NE(r.page.subtitle.find("trial 1 (0..1) of the 2 trials of stage-2 generation 3 that "
                                 "scored it"),
            std::string::npos)
      << r.page.subtitle;
  try {
    replay_best_genome(dir_, 2);
    ADD_FAILURE() << "--trial 2 of 0..1 accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--trial 2: the run scored its best genome in 2 trials; give 0..1");
  }
  // A recorded fitness the re-run does not give back: not identical.
  write_summary(r.rerun.rerun + 1.0, Stage::Sensing);
  EXPECT_FALSE(replay_best_genome(dir_, 0).identical);
}

TEST_F(RerunBestTest, FoldersWithoutABestGenomeAreInputErrors) {
  const auto message = [](const fs::path& d) {
    try {
      rerun_best_genome(d);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no InputError)");
  };
  EXPECT_NE(message(dir_ / "missing").find("missing: not a folder"), std::string::npos);
  fs::create_directories(dir_ / "empty");
  EXPECT_NE(message(dir_ / "empty").find("empty: not a run folder"), std::string::npos)
      << message(dir_ / "empty");
  write_summary(fitness_[0], Stage::Locomotion);
  EXPECT_NE(message(dir_).find("the run is in stage 1"), std::string::npos) << message(dir_);
  fs::remove(dir_ / "summary.json");
  EXPECT_NE(message(dir_).find("no best genome yet (no summary.json"), std::string::npos)
      << message(dir_);
  write_summary(fitness_[0], Stage::Sensing);
  fs::remove(dir_ / "best.xml");
  EXPECT_NE(message(dir_).find("no best genome yet (no best.xml)"), std::string::npos)
      << message(dir_);
  fs::copy_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml",
                dir_ / "best.xml");
  write_stats(dir_, {testing::stats_row(Stage::Sensing, 0, 1)});
  EXPECT_NE(message(dir_).find("stats.csv: no stage-2 row has the run's best fitness"),
            std::string::npos)
      << message(dir_);
  spit(dir_ / "summary.json", "{\"status\": ");
  EXPECT_NE(message(dir_).find("summary.json"), std::string::npos) << message(dir_);
}

}  // namespace
}  // namespace snakebot::report
