// The generation loop with a stand-in for the simulation: an evaluator that records every trial the
// master asks for and answers with a fitness drawn from (genome, scene, trial seed). It checks
// what the trial policies promise (which genomes are simulated on which seeds and maps), the
// stage-1 stop policies, the distinct pool, and bit-identical resume under every policy.
#include "master/evolution.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/best_files.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "master/seeding.hpp"
#include "master/stage_policy.hpp"
#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/run_folder_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::input_error_of;
using testing::slurp;
using testing::stats_without_wall;

// One trial the master asked for.
struct Asked {
  GenomeKey genome;
  TrialSpec trial;
  double fitness = 0;
};

// Answers every trial with a fitness in [0, 150) drawn from (genome, map, trial seed), and
// records the batches (one batch = one generation's simulations). Returns Stopped, without
// answering, at batch number `stop_at` (1-based; 0 = never).
class FakeEvaluator final : public BatchEvaluator {
 public:
  explicit FakeEvaluator(std::size_t stop_at = 0) : stop_at_(stop_at) {}
  TrialBatch evaluate(const std::vector<TrialJob>& jobs) override {
    if (stop_at_ != 0 && ++calls_ == stop_at_) return TrialBatch{BatchOutcome::Stopped, {}};
    TrialBatch out;
    std::vector<Asked> batch;
    for (const TrialJob& j : jobs) {
      const std::string xml = genome_to_xml(*j.genome);
      Asked a{genome_key(xml), j.trial, 0};
      const std::uint64_t h = fnv1a64(xml + "/" + std::to_string(j.trial.scene.map_seed) + "/" +
                                      std::to_string(j.trial.trial_seed));
      a.fitness = static_cast<double>(h % 15000) / 100.0;
      TrialResult res;
      res.fitness = a.fitness;
      out.results.push_back(res);
      batch.push_back(a);
    }
    batches.push_back(batch);
    return out;
  }
  int parallelism() const override { return 1; }
  int ranks() const override { return 1; }

  std::vector<std::vector<Asked>> batches;

 private:
  std::size_t stop_at_;
  std::size_t calls_ = 0;
};

// The pool is the last generation's best here, so that one batch is one generation; the hall of
// fame's re-run pool has a test of its own (EvolutionPool).
const char* kBase = R"(
[run]
approach = "gt"
seed = 3
pool_from = "last_generation"
stage1_generations = 4
stage2_generations = 4
target_fitness = 1000
[fitness]
curriculum = "rough"
[gp]
population_size = 10
elitism = 2
pool_size = 3
)";

RunConfig config(const std::vector<std::string>& overrides) {
  toml::table t = parse_toml_text(kBase, "test config");
  for (const std::string& o : overrides)
    apply_override(t, o);
  return read_run_config(t, "test config");
}

std::string scratch(const std::string& name) {
  return (testing::fresh_scratch_dir("evolution_" + name) / "run").string();
}

// The (stage, generation) of each batch of a run that never stops early: stage-1 generations,
// then stage-2 ones (every generation simulates something under the "generation" policies).
std::pair<Stage, std::uint32_t> batch_generation(std::size_t b, std::uint32_t stage1) {
  return b < stage1 ? std::pair(Stage::Locomotion, static_cast<std::uint32_t>(b))
                    : std::pair(Stage::Sensing, static_cast<std::uint32_t>(b - stage1));
}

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

// The generation at which stage 1 ends under `stop`, from what the runner saw: with
// "generation" seeds every batch holds each distinct genome of its generation with its fitness.
std::uint32_t expected_stop(const FakeEvaluator& r, Stage1Stop stop, double target,
                            std::size_t pool, std::uint32_t cap) {
  for (std::uint32_t g = 0; g < cap; ++g) {
    std::vector<double> f;
    for (const Asked& a : r.batches[g])
      f.push_back(a.fitness);
    std::sort(f.rbegin(), f.rend());
    if (stop == Stage1Stop::First && f[0] >= target) return g;
    if (stop == Stage1Stop::Pool && f.size() >= pool && f[pool - 1] >= target) return g;
  }
  return cap - 1;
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

TEST(EvolutionPolicies, EachStageOneStopEndsWhereItSays) {
  const std::uint32_t cap = 10;
  const double target = 125;
  int all_differ = 0;
  for (const char* seed : {"1", "2", "3", "4", "5", "6"}) {
    std::map<Stage1Stop, std::string> stats;
    std::map<Stage1Stop, std::uint32_t> ended;
    for (Stage1Stop stop : {Stage1Stop::First, Stage1Stop::Pool, Stage1Stop::Generations}) {
      const std::string name(stage1_stop_name(stop));
      const RunConfig c =
          config({"fitness.trial_seeds=\"generation\"", "run.stage1_generations=10",
                  "run.stage2_generations=1", "run.target_fitness=125",
                  std::string("run.seed=") + seed, "run.stage1_stop=\"" + name + "\""});
      const std::string dir = scratch("stop_" + name);
      FakeEvaluator runner;
      ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
      stats[stop] = stats_without_wall(dir);
      ended[stop] = static_cast<std::uint32_t>(runner.batches.size() - 2);  // + stage-2 gen 0
      EXPECT_EQ(ended[stop], expected_stop(runner, stop, target, 3, cap)) << name << " " << seed;
      // The log says why: the cap, or the rule that held.
      std::string why = "its last: run.stage1_generations = 10";
      if (ended[stop] + 1 < cap)
        why = (stop == Stage1Stop::Pool ? "its 3 best distinct genomes" : "its best") +
              std::string(" reached run.target_fitness = 125 (run.stage1_stop = \"") + name + "\")";
      EXPECT_THAT(slurp(dir + "/log.txt"),
                  HasSubstr("stage 1 ended at generation " + std::to_string(ended[stop]) + " (" +
                            why + "); pool of "));
      if (stop == Stage1Stop::Pool && ended[stop] + 1 < cap) {
        const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
        ASSERT_EQ(cp.pool.size(), 3u);
        for (double f : cp.pool_fitness)
          EXPECT_GE(f, target);
      }
      fs::remove_all(dir);
    }
    EXPECT_EQ(ended[Stage1Stop::Generations], cap - 1);
    EXPECT_LE(ended[Stage1Stop::First], ended[Stage1Stop::Pool]);
    all_differ += ended[Stage1Stop::First] < ended[Stage1Stop::Pool] &&
                  ended[Stage1Stop::Pool] < ended[Stage1Stop::Generations];
    // The same run until it stops: each one's stage-1 rows begin the next one's.
    const auto stage1_rows = [](const std::string& s) { return s.substr(0, s.find("\n2,")); };
    EXPECT_EQ(stage1_rows(stats[Stage1Stop::Pool]).rfind(stage1_rows(stats[Stage1Stop::First]), 0),
              0u);
    EXPECT_EQ(
        stage1_rows(stats[Stage1Stop::Generations]).rfind(stage1_rows(stats[Stage1Stop::Pool]), 0),
        0u);
  }
  EXPECT_GT(all_differ, 0) << "not vacuous: for some seed the three stops differ";
}

TEST(EvolutionPolicies, APopulationOfCopiesHandsOnFewerDistinctGenomesAndSaysSo) {
  // Only tournament copies of the fittest (no elites, no crossover, no mutation): generation 1
  // is a few genotypes, however many slots.
  const RunConfig c =
      config({"run.stage1_generations=2", "run.stage2_generations=1",
              "run.stage1_stop=\"generations\"", "gp.elitism=0", "gp.selection_ratio=1",
              "gp.reproduction_ratio=0", "gp.mutation_rate=0", "gp.tournament_size=64"});
  const std::string dir = scratch("copies");
  FakeEvaluator runner;
  ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
  std::set<GenomeKey> distinct;
  for (const Asked& a : runner.batches[1])
    distinct.insert(a.genome);
  // Stage-1 generation 1 was simulated only for genotypes not seen in generation 0: read the
  // pool instead.
  const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
  ASSERT_LT(cp.pool.size(), 3u);
  std::set<GenomeKey> pool_keys;
  for (const Genome& g : cp.pool)
    pool_keys.insert(genome_key(genome_to_xml(g)));
  EXPECT_EQ(pool_keys.size(), cp.pool.size()) << "the pool holds no copies";
  const std::string n = std::to_string(cp.pool.size());
  EXPECT_THAT(slurp(dir + "/log.txt"), HasSubstr("pool of " + n + " distinct genome(s) (only " + n +
                                                 " distinct, fewer than gp.pool_size = 3)"));
  const std::string summary = slurp(dir + "/summary.json");
  EXPECT_THAT(summary, HasSubstr("\"pool_size\": 3,\n  \"pool_genomes\": " + n + ","));
  fs::remove_all(dir);
}

TEST(EvolutionPolicies, APoolFileWithCopiesSeedsItsDistinctGenomes) {
  const std::string dir = scratch("poolfile");
  fs::create_directories(dir);
  const Genome g =
      read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml");
  write_genomes_file(dir + "/copies.xml", {g, g, g});
  const RunConfig c = config({"run.seed_pool=\"" + dir + "/copies.xml\""});
  FakeEvaluator runner;
  ASSERT_EQ(start_run(c, dir + "/run", runner), EvolveOutcome::Finished);
  EXPECT_THAT(slurp(dir + "/run/log.txt"),
              HasSubstr("pool of 1 distinct genome(s) (only 1 distinct, fewer than gp.pool_size "
                        "= 3)"));
  EXPECT_THAT(slurp(dir + "/run/summary.json"), HasSubstr("\"pool_genomes\": 1,"));
  fs::remove_all(dir);
}

// Stopped at several points (both stages, across the hand-over) and continued: the run of one
// that never stopped, under every trial-seed and map policy and every stage-1 stop.
TEST(EvolutionPolicies, ResumeIsBitIdenticalUnderEveryPolicy) {
  const char* stops[] = {"first", "pool", "generations"};
  int combination = 0;
  for (const char* seeds : {"stage", "generation"})
    for (const char* map : {"fixed", "run", "generation"}) {
      // Each stage-1 stop with two of the six (seeds, map) pairs (checkpoints are fsynced: the
      // full product would cost seconds for nothing the pairs do not show).
      const char* stop = stops[combination++ % 3];
      const RunConfig c =
          config({std::string("fitness.trial_seeds=\"") + seeds + "\"",
                  std::string("fitness.map=\"") + map + "\"",
                  std::string("run.stage1_stop=\"") + stop + "\"", "run.target_fitness=140",
                  "fitness.curriculum=\"threshold\"", "fitness.rough_threshold=120"});
      const std::string label = std::string(seeds) + "_" + map + "_" + stop;
      const std::string ref = scratch("ref_" + label);
      FakeEvaluator whole;
      ASSERT_EQ(start_run(c, ref, whole), EvolveOutcome::Finished);
      // Stopped in the second generation, in the middle and in the last one.
      const std::size_t n = whole.batches.size();
      ASSERT_GE(n, 3u) << label;
      for (std::size_t stop_at : std::set<std::size_t>{2, n / 2 + 1, n}) {
        const std::string dir = scratch("resumed_" + label);
        FakeEvaluator first(stop_at);
        ASSERT_EQ(start_run(c, dir, first), EvolveOutcome::Stopped);
        FakeEvaluator rest;
        ASSERT_EQ(continue_run(c, dir, rest, CheckpointFallback::Never), EvolveOutcome::Finished);
        EXPECT_EQ(stats_without_wall(dir), stats_without_wall(ref)) << label << " " << stop_at;
        EXPECT_EQ(slurp(dir + "/best.xml"), slurp(ref + "/best.xml")) << label;
        EXPECT_EQ(slurp(dir + "/pool.xml"), slurp(ref + "/pool.xml")) << label;
        EXPECT_EQ(slurp(dir + "/hall_of_fame.xml"), slurp(ref + "/hall_of_fame.xml")) << label;
        EXPECT_EQ(format_summary(testing::summary_without_processes(dir)),
                  format_summary(testing::summary_without_processes(ref)))
            << label;
        fs::remove_all(dir);
      }
      fs::remove_all(ref);
    }
}

// Where a stopped run stands, as the log's stop line, summary.json and checkpoint.xml say it: all
// three name the last checkpoint's stage and generation (the log used to name the generation
// being evaluated, one further, or stage 2 while the checkpoint held stage 1's last).
struct StopPlace {
  std::string log;      // "stage S generation G", or "none" before the first checkpoint
  std::string summary;  // the same from summary.json
  std::string checkpoint;
};

StopPlace stop_place(const std::string& dir) {
  StopPlace p;
  const std::string log = slurp(dir + "/log.txt");
  const auto at = log.rfind("] stopped ");
  EXPECT_NE(at, std::string::npos) << dir << ": no stop line in the log";
  if (at == std::string::npos) return p;
  const std::string line = log.substr(at, log.find('\n', at) - at);
  const auto c = line.find("checkpoint of ");
  p.log = c == std::string::npos ? "none" : line.substr(c + 14, line.find(" is valid") - c - 14);
  const std::optional<RunSummary> s = read_summary(dir);
  if (s && s->status == RunStatus::Stopped)
    p.summary = "stage " + std::to_string(stage_number(s->stage)) + " generation " +
                std::to_string(s->generation);
  p.checkpoint = "none";
  if (fs::exists(dir + "/checkpoint.xml")) {
    const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
    p.checkpoint = "stage " + std::to_string(stage_number(cp.stage)) + " generation " +
                   std::to_string(cp.generation);
    EXPECT_EQ(s->evaluations, cp.evaluations) << dir;
    EXPECT_EQ(s->wall_seconds, round_to_milliseconds(cp.wall_seconds)) << dir;
  }
  return p;
}

TEST(EvolutionStop, LogSummaryAndCheckpointNameTheSameGeneration) {
  const RunConfig c =
      config({"fitness.trial_seeds=\"generation\"", "run.stage1_stop=\"generations\""});
  FakeEvaluator whole;
  ASSERT_EQ(start_run(c, scratch("stop_whole"), whole), EvolveOutcome::Finished);
  // Every batch of the run, the first (nothing on disk yet) and the first of stage 2 included.
  for (std::size_t stop_at = 1; stop_at <= whole.batches.size(); ++stop_at) {
    const std::string dir = scratch("stop_at");
    FakeEvaluator stopping(stop_at);
    ASSERT_EQ(start_run(c, dir, stopping), EvolveOutcome::Stopped);
    const StopPlace p = stop_place(dir);
    EXPECT_EQ(p.log, p.checkpoint) << "batch " << stop_at;
    if (stop_at > 1) {
      EXPECT_EQ(p.summary, p.checkpoint) << "batch " << stop_at;
    }
    // Stopped again before this session completes a generation: the checkpoint resumed from.
    if (stop_at == 5) {
      FakeEvaluator at_once(1);
      ASSERT_EQ(continue_run(c, dir, at_once, CheckpointFallback::Never), EvolveOutcome::Stopped);
      const StopPlace again = stop_place(dir);
      EXPECT_EQ(again.log, p.checkpoint);
      EXPECT_EQ(again.summary, p.checkpoint);
    }
  }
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

// The hall of fame keeps each stage's best, the genome best.xml held at the end of that stage:
// stage 2 no longer loses stage 1's. Its file is the checkpoint's hall, and its entries name the
// trials summary.json names for the best.
TEST(EvolutionHallOfFame, EachStagesBestIsItsEntryZero) {
  const RunConfig c = config({"fitness.trial_seeds=\"generation\"", "fitness.trials=2"});
  const std::string dir = scratch("hall_whole");
  FakeEvaluator whole;
  ASSERT_EQ(start_run(c, dir, whole), EvolveOutcome::Finished);
  const HallOfFame hall = read_hall_of_fame_file(dir + "/" + kHallOfFameFile);
  const CheckpointState end = read_checkpoint(dir + "/checkpoint.xml");
  EXPECT_EQ(end.hall_of_fame, hall);
  EXPECT_EQ(hall.size, 10u);
  EXPECT_FALSE(hall.begins.has_value());
  const std::vector<HallOfFameEntry> stage2 = hall.of_stage(Stage::Sensing);
  const std::vector<HallOfFameEntry> stage1 = hall.of_stage(Stage::Locomotion);
  ASSERT_EQ(stage2.size(), 10u);
  ASSERT_EQ(stage1.size(), 10u);
  EXPECT_EQ(hall.entries.front().stage, Stage::Sensing);
  EXPECT_EQ(stage2[0].genome, read_best_genome(dir, GenomeRules{}));
  EXPECT_EQ(stage2[0].fitness, end.best_fitness);
  EXPECT_EQ(stage2[0].generation, end.best_generation);
  const std::optional<RunSummary> summary = read_summary(dir);
  ASSERT_TRUE(summary && summary->best_trials);
  EXPECT_EQ(summary->best_trials->scene, stage2[0].scene);
  EXPECT_EQ(summary->best_trials->trial_seeds, stage2[0].trial_seeds);
  // Stage 1's best: best.xml when the run is stopped at the first batch of stage 2 (4 + 1).
  const std::string stopped = scratch("hall_stage1");
  FakeEvaluator first(5);
  ASSERT_EQ(start_run(c, stopped, first), EvolveOutcome::Stopped);
  const CheckpointState at1 = read_checkpoint(stopped + "/checkpoint.xml");
  ASSERT_EQ(at1.stage, Stage::Locomotion);
  EXPECT_EQ(stage1[0].genome, read_best_genome(stopped, GenomeRules{Sensing::Off, TreeLimits{}}));
  EXPECT_EQ(stage1[0].fitness, at1.best_fitness);
  EXPECT_EQ(stage1[0].generation, at1.best_generation);
  EXPECT_EQ(stage1[0].scene.kind, SceneKind::Plain);
  EXPECT_EQ(at1.hall_of_fame->of_stage(Stage::Locomotion), stage1) << "stage 1's part is final";
  // Resuming with another size is refused: the hall would lack what it no longer kept.
  FakeEvaluator resized;
  EXPECT_THAT(input_error_of([&] {
                continue_run(config({"fitness.trial_seeds=\"generation\"", "fitness.trials=2",
                                     "run.hall_of_fame=3"}),
                             stopped, resized, CheckpointFallback::Never);
              }),
              HasSubstr("refusing to resume with a config that changes the evolution:\n  "
                        "run.hall_of_fame: 10 -> 3"));
  // Distinct genomes, best first, each on the trials of its generation.
  for (const auto& part : {stage1, stage2}) {
    std::set<GenomeKey> keys;
    for (std::size_t i = 0; i < part.size(); ++i) {
      EXPECT_TRUE(keys.insert(genome_key(genome_to_xml(part[i].genome))).second) << i;
      if (i > 0) {
        EXPECT_GE(part[i - 1].fitness, part[i].fitness) << i;
      }
      const GenerationTrials t = generation_trials(c.seed, c.trial_policy(), part[i].stage,
                                                   part[i].generation, part[i].scene.terrain);
      EXPECT_EQ(t.scene, part[i].scene);
      EXPECT_EQ(t.trial_seeds, part[i].trial_seeds);
    }
  }
  // run.hall_of_fame = 1: each stage's best alone.
  const std::string one = scratch("hall_one");
  FakeEvaluator again;
  ASSERT_EQ(start_run(config({"fitness.trial_seeds=\"generation\"", "fitness.trials=2",
                              "run.hall_of_fame=1"}),
                      one, again),
            EvolveOutcome::Finished);
  const HallOfFame best_only = read_hall_of_fame_file(one + "/" + kHallOfFameFile);
  ASSERT_EQ(best_only.entries.size(), 2u);
  EXPECT_EQ(best_only.entries[0], stage2[0]);
  EXPECT_EQ(best_only.entries[1], stage1[0]);
  for (const std::string& d : {dir, stopped, one})
    fs::remove_all(d);
}

// A checkpoint of a snakebot before the hall of fame (no <hall_of_fame>), resumed at every
// generation: the run goes on bit-identically, and its hall begins at the checkpoint's
// generation, says so, and holds every entry of the uninterrupted run's hall scored there or
// later (the rest are not known to it).
TEST(EvolutionHallOfFame, ACheckpointWithoutOneResumesWithAHallThatBeginsThere) {
  const RunConfig c = config({"fitness.curriculum=\"threshold\"", "fitness.rough_threshold=120",
                              "fitness.trial_seeds=\"generation\"", "run.hall_of_fame=4"});
  const std::string ref = scratch("hall_old_ref");
  FakeEvaluator whole;
  ASSERT_EQ(start_run(c, ref, whole), EvolveOutcome::Finished);
  const HallOfFame full = read_hall_of_fame_file(ref + "/" + kHallOfFameFile);
  // Not vacuous: rough terrain comes in the middle of stage 2, so some checkpoint's terrain is
  // the next generation's, not the one that scored its population.
  std::set<Terrain> stage2_terrains;
  for (const StatsRow& row : read_stats(ref))
    if (row.stage == Stage::Sensing) stage2_terrains.insert(row.terrain);
  EXPECT_EQ(stage2_terrains.size(), 2u);
  for (std::size_t stop_at = 2; stop_at <= whole.batches.size(); ++stop_at) {
    const std::string label = "stopped at batch " + std::to_string(stop_at);
    const std::string dir = scratch("hall_old");
    FakeEvaluator first(stop_at);
    ASSERT_EQ(start_run(c, dir, first), EvolveOutcome::Stopped);
    CheckpointState old = read_checkpoint(dir + "/checkpoint.xml");
    const GenerationPlace at{old.stage, old.generation};
    old.hall_of_fame.reset();
    write_file_atomically(dir + "/checkpoint.xml", checkpoint_to_text(old));
    fs::remove(dir + "/" + kHallOfFameFile);
    FakeEvaluator rest;
    ASSERT_EQ(continue_run(c, dir, rest, CheckpointFallback::Never), EvolveOutcome::Finished);
    EXPECT_EQ(stats_without_wall(dir), stats_without_wall(ref)) << label;
    EXPECT_EQ(slurp(dir + "/best.xml"), slurp(ref + "/best.xml")) << label;
    EXPECT_EQ(slurp(dir + "/pool.xml"), slurp(ref + "/pool.xml")) << label;
    EXPECT_THAT(slurp(dir + "/log.txt"), HasSubstr("the checkpoint has no hall of fame"));
    const HallOfFame hall = read_hall_of_fame_file(dir + "/" + kHallOfFameFile);
    EXPECT_EQ(hall.begins, at) << label;
    const auto place = [](Stage s, std::uint32_t g) { return std::pair(stage_number(s), g); };
    for (const HallOfFameEntry& e : hall.entries)
      EXPECT_GE(place(e.stage, e.generation), place(at.stage, at.generation)) << label;
    for (const HallOfFameEntry& e : full.entries) {
      if (place(e.stage, e.generation) < place(at.stage, at.generation)) continue;
      EXPECT_NE(std::find(hall.entries.begin(), hall.entries.end(), e), hall.entries.end())
          << label << ": stage " << stage_number(e.stage) << " generation " << e.generation;
    }
    // Begun at generation 0 of a stage, the hall has all of that stage.
    if (at.generation == 0) {
      EXPECT_EQ(hall.of_stage(at.stage), full.of_stage(at.stage)) << label;
    }
    // The final checkpoint holds that hall, and passes the checks of a resume.
    EXPECT_EQ(read_checkpoint(dir + "/checkpoint.xml").hall_of_fame, hall) << label;
    FakeEvaluator none;
    EXPECT_EQ(continue_run(c, dir, none, CheckpointFallback::Never), EvolveOutcome::Finished);
    fs::remove_all(dir);
  }
  fs::remove_all(ref);
}

// run.pool_from = "hall_of_fame": after stage 1's last generation one batch more re-runs the
// stage's hall of fame on run.pool_trials fresh plain trials; the pool is the best of that re-run,
// pool.xml says where each genome came from, and a stop during the re-run resumes to the same run.
TEST(EvolutionPool, TheHallOfFameIsReRunAndTheBestOfTheReRunFormThePool) {
  const RunConfig c = config({"run.pool_from=\"hall_of_fame\"", "run.pool_trials=3"});
  const std::string dir = scratch("pool_rerun");
  FakeEvaluator runner;
  ASSERT_EQ(start_run(c, dir, runner), EvolveOutcome::Finished);
  ASSERT_EQ(runner.batches.size(), 9u);  // 4 + the re-run + 4
  const std::vector<Asked>& rerun = runner.batches[4];
  const HallOfFame hall = read_hall_of_fame_file(dir + "/" + kHallOfFameFile);
  const std::vector<HallOfFameEntry> stage1 = hall.of_stage(Stage::Locomotion);
  const GenerationTrials trials = pool_rerun_trials(c, 3);
  // Every hall genome on every re-run trial, once (dispatched longest first, so in any order).
  ASSERT_EQ(rerun.size(), stage1.size() * 3);
  std::map<std::pair<GenomeKey, std::uint64_t>, double> asked;
  for (const Asked& a : rerun) {
    EXPECT_EQ(a.trial.scene.kind, SceneKind::Plain);
    asked[{a.genome, a.trial.trial_seed}] = a.fitness;
  }
  // The pool: the three best re-run means, best first.
  std::vector<std::pair<double, std::size_t>> means;
  for (std::size_t g = 0; g < stage1.size(); ++g) {
    double sum = 0;
    for (const std::uint64_t seed : trials.trial_seeds) {
      const auto it = asked.find({genome_key(genome_to_xml(stage1[g].genome)), seed});
      ASSERT_NE(it, asked.end()) << "hall genome " << g << " not re-run on trial seed " << seed;
      sum += it->second;
    }
    means.push_back({-sum / 3.0, g});
  }
  std::stable_sort(means.begin(), means.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::vector<GenomeRecord> pool = read_genome_records_file(dir + "/pool.xml");
  ASSERT_EQ(pool.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const HallOfFameEntry& e = stage1[means[k].second];
    EXPECT_EQ(pool[k].genome, e.genome);
    EXPECT_NEAR(*pool[k].fitness, -means[k].first, 1e-9);
    EXPECT_EQ(pool[k].recorded_fitness, e.fitness);
    EXPECT_THAT(pool[k].label, HasSubstr("stage 1 generation " + std::to_string(e.generation)));
    EXPECT_THAT(pool[k].label, HasSubstr("trial seeds " + std::to_string(trials.trial_seeds[0])));
  }
  EXPECT_THAT(slurp(dir + "/log.txt"), HasSubstr("from the hall of fame, mean of 3 fresh plain"));
  // Stopped during the re-run: the resume re-runs it, to the same end.
  const std::string stopped = scratch("pool_rerun_stopped");
  FakeEvaluator stopping(5);
  ASSERT_EQ(start_run(c, stopped, stopping), EvolveOutcome::Stopped);
  FakeEvaluator rest;
  ASSERT_EQ(continue_run(c, stopped, rest, CheckpointFallback::Never), EvolveOutcome::Finished);
  EXPECT_EQ(stats_without_wall(dir), stats_without_wall(stopped));
  EXPECT_EQ(slurp(dir + "/pool.xml"), slurp(stopped + "/pool.xml"));
  EXPECT_EQ(slurp(dir + "/best.xml"), slurp(stopped + "/best.xml"));
  for (const std::string& d : {dir, stopped})
    fs::remove_all(d);
}

}  // namespace
}  // namespace snakebot
