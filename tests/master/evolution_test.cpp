// The generation loop with a stand-in for the simulation (evolution_fixture.hpp): what the trial
// policies promise (which genomes are simulated on which seeds and maps), stats.csv's figures of
// every generation, the curriculum's terrain, and the log's finished line.
#include "master/evolution.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "common/base/errors.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/stats_csv.hpp"
#include "evolution_fixture.hpp"
#include "master/stage_policy.hpp"
#include "support/files.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using testing::Asked;
using testing::batch_generation;
using testing::config;
using testing::FakeEvaluator;
using ::testing::HasSubstr;
using testing::scratch;
using testing::slurp;

TEST(EvolutionPolicies, GenerationSeedsScoreEveryGenomeOfAGenerationOnItsFreshTrials) {
  // Half the offspring are tournament copies: populations hold copies of one genotype.
  const RunConfig c =
      config({"fitness.trial_seeds=\"generation\"", "fitness.map=\"generation\"",
              "fitness.trials=2", "gp.selection_ratio=0.5", "gp.reproduction_ratio=0.5"});
  const std::string dir = scratch("generation");
  FakeEvaluator runner;
  ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
  ASSERT_EQ(runner.batches.size(), 8u);
  std::size_t copies_seen = 0;
  for (std::size_t b = 0; b < runner.batches.size(); ++b) {
    const auto [stage, generation] = batch_generation(b, 4);
    const GenerationTrials expected =
        generation_trials(c.seed, c.trial_policy(), stage, generation, Terrain::Rough);
    const std::set<std::uint64_t> seeds(expected.trial_seeds.begin(), expected.trial_seeds.end());
    ASSERT_EQ(seeds.size(), 2u);
    // The same trials for every genome of the generation, each (genome, trial) simulated once.
    std::map<GenomeKey, std::set<std::uint64_t>> per_genome;
    for (const Asked& a : runner.batches[b]) {
      EXPECT_EQ(a.trial.scene, expected.scene) << "batch " << b;
      EXPECT_TRUE(seeds.contains(a.trial.trial_seed)) << "batch " << b;
      EXPECT_TRUE(per_genome[a.genome].insert(a.trial.trial_seed).second) << "simulated twice";
    }
    for (const auto& [key, s] : per_genome)
      EXPECT_EQ(s, seeds) << "every genome on every trial of its generation";
    copies_seen += c.gp.population_size - per_genome.size();
    if (b + 1 < runner.batches.size()) {
      // Fresh trials in the next generation (and a fresh map in the corridor).
      const auto [s2, g2] = batch_generation(b + 1, 4);
      const GenerationTrials next =
          generation_trials(c.seed, c.trial_policy(), s2, g2, Terrain::Rough);
      for (std::uint64_t s : next.trial_seeds) {
        EXPECT_FALSE(seeds.contains(s));
      }
      if (stage == Stage::Sensing) {
        EXPECT_NE(next.scene.map_seed, expected.scene.map_seed);
      }
    }
    // Elites included: the best genome of a generation is simulated again in the next one.
    if (b + 1 < runner.batches.size() && batch_generation(b + 1, 4).first == stage) {
      std::map<GenomeKey, double> sum;
      for (const Asked& a : runner.batches[b])
        sum[a.genome] += a.fitness;
      const auto best = std::max_element(
          sum.begin(), sum.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
      bool again = false;
      for (const Asked& a : runner.batches[b + 1])
        again = again || a.genome == best->first;
      EXPECT_TRUE(again) << "the elite of batch " << b << " is evaluated again";
    }
  }
  EXPECT_GT(copies_seen, 0u) << "the populations held copies that shared a simulation";
  // The last batch is the final population: every distinct genome of it, nothing else.
  const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
  std::set<GenomeKey> final_keys, asked;
  for (const Genome& g : cp.population)
    final_keys.insert(genome_key(genome_to_xml(g)));
  for (const Asked& a : runner.batches.back())
    asked.insert(a.genome);
  EXPECT_EQ(asked, final_keys);
  // Only the current generation's trials are kept: no later generation can use older ones.
  for (const CacheEntry& e : cp.cache)
    EXPECT_EQ(e.scene, runner.batches.back().front().trial.scene);
  fs::remove_all(dir);
}

TEST(EvolutionPolicies, StageSeedsAreFixedPerStageAndEveryResultIsReused) {
  const RunConfig c =
      config({"fitness.trial_seeds=\"stage\"", "fitness.trials=2", "fitness.map=\"run\""});
  const std::string dir = scratch("stage");
  FakeEvaluator runner;
  ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
  std::set<std::tuple<GenomeKey, std::uint64_t, std::uint64_t>> simulated;
  std::map<SceneKind, std::set<std::uint64_t>> seeds_of;
  std::set<std::uint64_t> corridor_maps;
  for (const auto& batch : runner.batches)
    for (const Asked& a : batch) {
      EXPECT_TRUE(simulated.emplace(a.genome, a.trial.scene.map_seed, a.trial.trial_seed).second)
          << "a known result is never simulated again";
      seeds_of[a.trial.scene.kind].insert(a.trial.trial_seed);
      if (a.trial.scene.kind == SceneKind::Corridor) corridor_maps.insert(a.trial.scene.map_seed);
    }
  const auto seeds = [&](Stage stage) {
    const auto v =
        generation_trials(c.seed, c.trial_policy(), stage, 7, Terrain::Rough).trial_seeds;
    return std::set<std::uint64_t>(v.begin(), v.end());
  };
  EXPECT_EQ(seeds_of[SceneKind::Plain], seeds(Stage::Locomotion));
  EXPECT_EQ(seeds_of[SceneKind::Corridor], seeds(Stage::Sensing));
  // One map for the whole run, not fitness.map_seed.
  ASSERT_EQ(corridor_maps.size(), 1u);
  EXPECT_NE(*corridor_maps.begin(), c.map_seed);
  // The summary records the best genome's trials: those generation_trials() gives.
  const std::string summary = slurp(dir + "/summary.json");
  const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
  const GenerationTrials best = generation_trials(c.seed, c.trial_policy(), Stage::Sensing,
                                                  cp.best_generation, cp.best_terrain);
  EXPECT_THAT(summary, HasSubstr("\"best_stage\": 2,\n  \"best_generation\": " +
                                 std::to_string(cp.best_generation) + ","));
  EXPECT_THAT(summary, HasSubstr("\"best_map_seed\": " + std::to_string(best.scene.map_seed)));
  EXPECT_THAT(summary, HasSubstr("\"best_trial_seeds\": [" + std::to_string(best.trial_seeds[0]) +
                                 ", " + std::to_string(best.trial_seeds[1]) + "]"));
  fs::remove_all(dir);
}

// Each stats.csv row has its generation's own figures: its evaluations and simulations (the
// steps of the cumulative columns, and what the evaluator was asked), the lowest fitness, the
// distinct genomes and the mean tree depth of the population (the last one's, from the final
// checkpoint).
TEST(EvolutionRecords, EveryRowHasItsGenerationsFigures) {
  // Tournament copies give populations with repeated genomes.
  const RunConfig c =
      config({"fitness.trials=2", "gp.selection_ratio=0.5", "gp.reproduction_ratio=0.5"});
  const std::string dir = scratch("figures");
  FakeEvaluator runner;
  ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
  const std::vector<StatsRow> rows = read_stats(dir);
  ASSERT_EQ(rows.size(), runner.batches.size());
  std::uint64_t evaluations = 0, simulations = 0;
  bool repeated = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_TRUE(rows[i].figures.has_value()) << i;
    const GenerationFigures& f = *rows[i].figures;
    EXPECT_EQ(f.evaluations, c.gp.population_size * 2) << i;
    EXPECT_EQ(f.simulations, runner.batches[i].size()) << i;
    evaluations += f.evaluations;
    simulations += f.simulations;
    EXPECT_EQ(rows[i].evaluations, evaluations) << i;
    EXPECT_EQ(rows[i].simulations, simulations) << i;
    EXPECT_LE(f.worst, rows[i].median) << i;
    EXPECT_GE(f.distinct_genomes, 1u);
    EXPECT_LE(f.distinct_genomes, c.gp.population_size);
    repeated = repeated || f.distinct_genomes < c.gp.population_size;
    EXPECT_GE(f.mean_tree_depth, 1.0) << i;
  }
  EXPECT_TRUE(repeated) << "some generation held copies";
  const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
  const GenerationFigures& last = *rows.back().figures;
  EXPECT_EQ(last.worst, *std::min_element(cp.fitness.begin(), cp.fitness.end()));
  std::set<GenomeKey> keys;
  double depth = 0;
  for (const Genome& g : cp.population) {
    keys.insert(genome_key(genome_to_xml(g)));
    depth += g.horizontal.depth() + g.vertical.depth();
  }
  EXPECT_EQ(last.distinct_genomes, keys.size());
  EXPECT_DOUBLE_EQ(last.mean_tree_depth, depth / (2.0 * static_cast<double>(cp.population.size())));
  fs::remove_all(dir);
}

// The last log line names the generation that first reached the best fitness (stats.csv's first
// stage-2 row with that best), not the last one, and why the run ended.
TEST(EvolutionPolicies, TheFinishedLineSaysWhereTheBestCameFromAndWhyTheRunEnded) {
  int earlier = 0;
  for (const char* seed : {"1", "2", "3", "4", "5", "6"}) {
    const RunConfig c = config({"fitness.trial_seeds=\"generation\"", "run.stage2_generations=6",
                                std::string("run.seed=") + seed});
    const std::string dir = scratch(std::string("finished_") + seed);
    FakeEvaluator runner;
    ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
    const std::vector<StatsRow> rows = read_stats(dir);
    double best = -1;
    std::uint32_t first = 0;
    for (const StatsRow& r : rows)
      if (r.stage == Stage::Sensing && r.best > best) {
        best = r.best;
        first = r.generation;
      }
    char fitness[32];
    std::snprintf(fitness, sizeof fitness, "%.2f", best);
    EXPECT_THAT(slurp(dir + "/log.txt"),
                HasSubstr("finished at stage 2 generation 5 (its last: run.stage2_generations = "
                          "6): best fitness " +
                          std::string(fitness) + ", first reached at generation " +
                          std::to_string(first) + ";"))
        << seed;
    earlier += first < 5 ? 1 : 0;
    fs::remove_all(dir);
  }
  EXPECT_GT(earlier, 0) << "some run's best came before its last generation";
  // Ended by the target: the log says so.
  const RunConfig c = config({"run.target_fitness=100"});
  const std::string dir = scratch("finished_target");
  FakeEvaluator runner;
  ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
  const StatsRow last = read_stats(dir).back();
  ASSERT_LT(last.generation, 3u) << "the fake fitness reaches 100 early";
  EXPECT_THAT(slurp(dir + "/log.txt"),
              HasSubstr("finished at stage 2 generation " + std::to_string(last.generation) +
                        " (its best reached run.target_fitness = 100): best fitness "));
  fs::remove_all(dir);
}

// The curriculum in the loop: stage 2 runs on smooth terrain until a generation's best reaches
// fitness.rough_threshold, and on rough terrain from the next generation on; stage 1 never.
TEST(EvolutionPolicies, RoughTerrainComesTheGenerationAfterTheBestReachesTheThreshold) {
  int switched_midway = 0;
  for (const char* seed : {"1", "2", "3", "4"}) {
    const RunConfig c =
        config({"fitness.curriculum=\"threshold\"", "fitness.rough_threshold=140",
                "fitness.trial_seeds=\"generation\"", "run.stage1_stop=\"generations\"",
                "run.stage2_generations=8", std::string("run.seed=") + seed});
    const std::string dir = scratch(std::string("curriculum_") + seed);
    FakeEvaluator runner;
    ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
    ASSERT_EQ(runner.batches.size(), 12u);
    bool reached = false;
    std::uint32_t first_rough = 0;
    for (std::size_t b = 0; b < runner.batches.size(); ++b) {
      const auto [stage, generation] = batch_generation(b, 4);
      const Terrain want = stage == Stage::Sensing && reached ? Terrain::Rough : Terrain::Smooth;
      double best = 0;
      for (const Asked& a : runner.batches[b]) {
        EXPECT_EQ(a.trial.scene.terrain, want) << seed << ": batch " << b;
        best = std::max(best, a.fitness);
      }
      if (stage == Stage::Sensing && !reached && best >= 140) {
        reached = true;
        first_rough = generation + 1;
      }
    }
    if (reached && first_rough > 1 && first_rough < 8) {
      ++switched_midway;
      EXPECT_THAT(slurp(dir + "/log.txt"), HasSubstr("rough terrain from generation " +
                                                     std::to_string(first_rough) + " on"));
      // stats.csv's rough column: 0 up to the generation that reached it, 1 after.
      const std::vector<StatsRow> rows = read_stats(dir);
      EXPECT_EQ(rows.size(), 12u) << seed;
      for (const StatsRow& row : rows) {
        const bool rough = row.stage == Stage::Sensing && row.generation >= first_rough;
        EXPECT_EQ(row.terrain, rough ? Terrain::Rough : Terrain::Smooth)
            << seed << ": stage " << stage_number(row.stage) << " generation " << row.generation;
      }
    }
    fs::remove_all(dir);
  }
  EXPECT_GT(switched_midway, 0) << "not vacuous: some run switches in the middle of stage 2";
}

TEST(EvolutionPolicies, BadPolicyNamesAreRefusedNamingTheKey) {
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"fitness.trial_seeds", "run"},
                                                        {"fitness.map", "stage"},
                                                        {"run.stage1_stop", "pool_full"}}) {
    try {
      config({key + "=\"" + value + "\""});
      ADD_FAILURE() << key;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(key));
      EXPECT_THAT(e.what(), HasSubstr("must be one of"));
    }
  }
}

}  // namespace
}  // namespace snakebot
