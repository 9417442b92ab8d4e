// A run's best genome re-run in the trials that scored it, through the evaluator it is given, and
// the replay page of one of them.
#include "report/best_rerun.hpp"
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
#include "report/served_evaluator.hpp"
#include "worker/in_process_evaluator.hpp"
#include "worker/trial.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

using testing::spit;

// A run folder whose best genome (the sidewinder) scored `fitness` in the corridor: 1-second
// trials, [fitness] trials = 2, aggregate = "min", run seed 5, stage-2 generation 3, smooth.
class RerunBestTest : public snakebot::testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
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
  void write_summary(double best, Stage stage) {
    RunSummary s = testing::corridor_summary(best, 3);
    s.seed = 5;
    s.stage = stage;
    snakebot::write_summary(dir_, s);
    write_stats(dir_, {testing::stats_row(Stage::Sensing, 2, 1),
                       testing::stats_row(Stage::Sensing, 3, best)});
  }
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
  ServedEvaluator evaluator(served, served.def);
  const BestRerun counted = rerun_best_genome(dir_, evaluator);
  EXPECT_EQ(served.batches, 1u);
  EXPECT_EQ(served.jobs, 2u);
  EXPECT_EQ(counted.rerun, r.rerun);
  // Jobs with other settings run here, not on the served evaluator.
  CountingEvaluator unused(default_sim_def());
  ServedEvaluator elsewhere(unused, unused.def);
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
