// The trials that scored a run's best genome, rebuilt from its folder.
#include "report/run_trials.hpp"
#include "support/files.hpp"
#include "support/run_folder_fixture.hpp"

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

}  // namespace
}  // namespace snakebot::report
