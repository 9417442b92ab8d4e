// The stage and curriculum policy on its own: where a run starts, when rough terrain switches on
// (from the generation after the best reaches the threshold, stage 2 only, for good), when each
// stage ends, and what stage 1 hands over.
#include "master/stage_policy.hpp"

#include <gtest/gtest.h>

#include "common/base/errors.hpp"

#include "common/base/config_reader.hpp"
#include "master/seeding.hpp"

namespace snakebot {
namespace {

RunConfig config(const std::vector<std::string>& overrides) {
  toml::table t = parse_toml_text(R"(
[run]
approach = "gt"
stage1_generations = 10
stage2_generations = 20
canonical_generations = 30
target_fitness = 100
[fitness]
rough_threshold = 60
[gp]
population_size = 8
pool_size = 3
)",
                                  "test config");
  for (const std::string& o : overrides)
    apply_override(t, o);
  return read_run_config(t, "test config");
}

// Eight distinct random genomes.
std::vector<Genome> population() {
  GpDef def;
  def.population_size = 8;
  return initial_population(Approach::Canonical, {}, def, Sensing::Off, 5, Stage::Locomotion);
}

TEST(StagePolicy, TwoStageRunsStartSensorlessCanonicalAndPoolFileRunsInTheCorridor) {
  EXPECT_EQ(first_stage(config({})), Stage::Locomotion);
  EXPECT_EQ(first_stage(config({"run.approach=\"seeding\""})), Stage::Locomotion);
  EXPECT_EQ(first_stage(config({"run.approach=\"canonical\""})), Stage::Sensing);
  EXPECT_EQ(first_stage(config({"run.seed_pool=\"pool.xml\""})), Stage::Sensing);
  EXPECT_EQ(stage_approach(config({}), Stage::Locomotion), Approach::Canonical);
  EXPECT_EQ(stage_approach(config({}), Stage::Sensing), Approach::Gt);
}

TEST(StagePolicy, CapsAndRemainingGenerations) {
  const RunConfig gt = config({});
  EXPECT_EQ(stage_cap(gt, Stage::Locomotion), 10u);
  EXPECT_EQ(stage_cap(gt, Stage::Sensing), 20u);
  EXPECT_EQ(stage_cap(config({"run.approach=\"canonical\""}), Stage::Sensing), 30u);
  // After generation 3 of stage 1: 6 more of stage 1, then all 20 of stage 2.
  EXPECT_EQ(remaining_generations(gt, Stage::Locomotion, 3), 26u);
  EXPECT_EQ(remaining_generations(gt, Stage::Sensing, 19), 0u);
  EXPECT_EQ(remaining_generations(gt, Stage::Sensing, 25), 0u);
  // The whole run's cap: both stages; canonical's one; a pool-seeded run has no stage 1.
  EXPECT_EQ(run_generation_cap(gt), 30u);
  EXPECT_EQ(run_generation_cap(config({"run.approach=\"canonical\""})), 30u);
  EXPECT_EQ(run_generation_cap(config({"run.seed_pool=\"pool.xml\""})), 20u);
}

TEST(StagePolicy, RoughTerrainSwitchesOnOnceTheBestReachesTheThresholdAndStays) {
  const RunConfig c = config({"fitness.curriculum=\"threshold\""});
  EXPECT_EQ(stage_start_terrain(c, Stage::Sensing), Terrain::Smooth);
  EXPECT_EQ(next_terrain(c, Stage::Sensing, Terrain::Smooth, 59.999), Terrain::Smooth);
  EXPECT_EQ(next_terrain(c, Stage::Sensing, Terrain::Smooth, 60.0), Terrain::Rough);
  EXPECT_EQ(next_terrain(c, Stage::Sensing, Terrain::Rough, 0.0), Terrain::Rough) << "stays";
  // Never on the plain.
  EXPECT_EQ(next_terrain(c, Stage::Locomotion, Terrain::Smooth, 500.0), Terrain::Smooth);
  const RunConfig smooth = config({"fitness.curriculum=\"smooth\""});
  EXPECT_EQ(stage_start_terrain(smooth, Stage::Sensing), Terrain::Smooth);
  EXPECT_EQ(next_terrain(smooth, Stage::Sensing, Terrain::Smooth, 500.0), Terrain::Smooth);
  const RunConfig rough = config({"fitness.curriculum=\"rough\""});
  EXPECT_EQ(stage_start_terrain(rough, Stage::Sensing), Terrain::Rough);
  EXPECT_EQ(stage_start_terrain(rough, Stage::Locomotion), Terrain::Smooth);
}

TEST(StagePolicy, StageOneStopRules) {
  const std::vector<Genome> pop = population();
  // One genome at the target, the next two below it.
  const std::vector<double> one_there = {10, 100, 99, 98, 0, 0, 0, 0};
  // The three best at the target or above.
  const std::vector<double> three_there = {10, 100, 120, 0, 100, 0, 0, 0};
  const auto over = [&](const char* stop, const std::vector<double>& f, std::uint32_t g) {
    return stage_over(config({std::string("run.stage1_stop=\"") + stop + "\""}), Stage::Locomotion,
                      g, pop, f);
  };
  EXPECT_TRUE(over("first", one_there, 0));
  EXPECT_FALSE(over("pool", one_there, 0));
  EXPECT_TRUE(over("pool", three_there, 0));
  EXPECT_FALSE(over("generations", three_there, 0));
  EXPECT_FALSE(over("first", std::vector<double>(8, 99.9), 0));
  // Every rule ends the stage at its cap (generation 9 of 10).
  EXPECT_FALSE(over("generations", one_there, 8));
  EXPECT_TRUE(over("generations", one_there, 9));
  EXPECT_TRUE(over("pool", std::vector<double>(8, 0.0), 9));
}

TEST(StagePolicy, PoolRuleNeedsThatManyDistinctGenomes) {
  // Copies of one genome at the target are one distinct genome, not a pool of three.
  const std::vector<Genome> copies(8, population()[0]);
  const std::vector<double> f(8, 150.0);
  EXPECT_FALSE(stage_over(config({"run.stage1_stop=\"pool\""}), Stage::Locomotion, 0, copies, f));
  const HandedPool pool = stage1_pool(config({}), copies, f, 0);
  EXPECT_EQ(pool.genomes.size(), 1u);
}

TEST(StagePolicy, StageTwoEndsAtTheTargetOrTheCap) {
  const std::vector<Genome> pop = population();
  const RunConfig c = config({"run.stage1_stop=\"generations\""});
  EXPECT_FALSE(stage_over(c, Stage::Sensing, 0, pop, std::vector<double>(8, 99.0)));
  EXPECT_TRUE(stage_over(c, Stage::Sensing, 0, pop, {0, 0, 100, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(stage_over(c, Stage::Sensing, 19, pop, std::vector<double>(8, 0.0)));
}

TEST(StagePolicy, StageOneHandsOverItsBestDistinctGenomesBestFirst) {
  const std::vector<Genome> pop = population();
  const HandedPool pool = stage1_pool(config({}), pop, {10, 50, 30, 80, 0, 0, 0, 70}, 0);
  ASSERT_EQ(pool.genomes.size(), 3u);
  EXPECT_EQ(pool.fitness, (std::vector<double>{80, 70, 50}));
  EXPECT_EQ(pool.genomes[0], pop[3]);
  EXPECT_EQ(pool.genomes[1], pop[7]);
  EXPECT_EQ(pool.genomes[2], pop[1]);
}

// The pool from the hall of fame: ranked by the re-run fitness, not the recorded one, keeping
// where each came from; the re-run's trials are fresh plain seeds of their own stream.
TEST(StagePolicy, TheHallOfFamePoolIsRankedByTheReRun) {
  const std::vector<Genome> pop = population();
  const RunConfig c = config({"run.pool_trials=4"});
  EXPECT_EQ(c.pool_from, PoolSource::HallOfFame);
  std::vector<HallOfFameEntry> hall;
  for (std::uint32_t i = 0; i < 5; ++i) {
    HallOfFameEntry e;
    e.genome = pop[i];
    e.fitness = 100.0 - i;  // best recorded first, as the hall keeps them
    e.stage = Stage::Locomotion;
    e.generation = 10 + i;
    hall.push_back(e);
  }
  const GenerationTrials rerun = pool_rerun_trials(c, 9);
  ASSERT_EQ(rerun.trial_seeds.size(), 4u);
  EXPECT_EQ(rerun.scene.kind, SceneKind::Plain);
  EXPECT_NE(rerun.trial_seeds, pool_rerun_trials(c, 8).trial_seeds);
  EXPECT_EQ(rerun.trial_seeds, pool_rerun_trials(c, 9).trial_seeds);
  const HandedPool pool = rank_pool(c, hall, {20, 90, 50, 90, 10}, rerun);
  ASSERT_EQ(pool.genomes.size(), 3u);  // gp.pool_size
  EXPECT_EQ(pool.fitness, (std::vector<double>{90, 90, 50}));
  EXPECT_EQ(pool.recorded_fitness, (std::vector<double>{99, 97, 98}));
  EXPECT_EQ(pool.generations, (std::vector<std::uint32_t>{11, 13, 12}));
  EXPECT_EQ(pool.genomes[0], pop[1]);  // a tie keeps the hall's order
  EXPECT_EQ(pool.genomes[1], pop[3]);
  // The hall must hold a pool's worth.
  EXPECT_THROW(config({"run.hall_of_fame=2"}), InputError);
  EXPECT_NO_THROW(config({"run.hall_of_fame=2", "run.pool_from=\"last_generation\""}));
}

}  // namespace
}  // namespace snakebot
