// Stage 1's end and what it hands to stage 2, with a stand-in for the simulation
// (evolution_fixture.hpp): the stage-1 stop policies, the distinct pool (from the last generation,
// a pool file or the re-run hall of fame), and each stage's best in the hall of fame.
#include "master/evolution.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/best_files.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "evolution_fixture.hpp"
#include "master/stage_policy.hpp"
#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/run_folder_fixture.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using testing::Asked;
using testing::config;
using testing::FakeEvaluator;
using ::testing::HasSubstr;
using testing::input_error_of;
using testing::scratch;
using testing::slurp;
using testing::stats_without_wall;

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

// run.stages = "stage1" ends the run with stage 1 and its pool; a run seeded from that pool with
// the same seed then runs the stage 2 the whole run would have run: splitting a run at its pool
// changes nothing but the counters.
TEST(EvolutionStages, AStage1RunEndsWithItsPoolAndItsSplitRunsAsTheWhole) {
  const std::vector<std::string> sets = {"run.pool_from=\"hall_of_fame\"", "run.pool_trials=2"};
  const std::string whole = scratch("stages_whole");
  FakeEvaluator whole_runner;
  ASSERT_EQ(start_run(config(sets), whole, whole_runner), EvolveOutcome::Finished);

  std::vector<std::string> stage1_sets = sets;
  stage1_sets.push_back("run.stages=\"stage1\"");
  const RunConfig stage1_config = config(stage1_sets);
  const std::string stage1 = scratch("stages_stage1");
  FakeEvaluator stage1_runner;
  ASSERT_EQ(start_run(stage1_config, stage1, stage1_runner), EvolveOutcome::Finished);
  ASSERT_EQ(stage1_runner.batches.size(), 5u);  // 4 generations + the pool's re-run
  EXPECT_EQ(slurp(stage1 + "/pool.xml"), slurp(whole + "/pool.xml"));
  const RunFolder s1 = read_run_folder(stage1);
  ASSERT_TRUE(s1.finished()) << s1.problem;
  EXPECT_EQ(s1.summary->stage, Stage::Locomotion);
  EXPECT_EQ(s1.summary->generation, 3u);
  EXPECT_EQ(s1.rows.size(), 4u);
  for (const StatsRow& row : s1.rows)
    EXPECT_EQ(row.stage, Stage::Locomotion);
  const std::string log = slurp(stage1 + "/log.txt");
  EXPECT_THAT(log, HasSubstr("run.stages = \"stage1\": the run ends with stage 1"));
  EXPECT_THAT(log, HasSubstr("finished at stage 1 generation 3 (its last: run.stage1_generations"));
  // Resumed, a finished stage-1 run stays finished.
  FakeEvaluator again;
  ASSERT_EQ(continue_run(stage1_config, stage1, again, CheckpointFallback::Never),
            EvolveOutcome::Finished);
  EXPECT_TRUE(again.batches.empty());

  std::vector<std::string> seeded_sets = sets;
  seeded_sets.push_back("run.seed_pool=\"" + stage1 + "/pool.xml\"");
  const std::string seeded = scratch("stages_seeded");
  FakeEvaluator seeded_runner;
  ASSERT_EQ(start_run(config(seeded_sets), seeded, seeded_runner), EvolveOutcome::Finished);
  const RunFolder w = read_run_folder(whole);
  const RunFolder s2 = read_run_folder(seeded);
  ASSERT_EQ(w.rows.size(), s1.rows.size() + s2.rows.size());
  for (std::size_t k = 0; k < w.rows.size(); ++k) {
    const StatsRow& a = w.rows[k];
    const StatsRow& b = k < s1.rows.size() ? s1.rows[k] : s2.rows[k - s1.rows.size()];
    EXPECT_EQ(a.stage, b.stage) << k;
    EXPECT_EQ(a.generation, b.generation) << k;
    EXPECT_EQ(a.best, b.best) << k;
    EXPECT_EQ(a.mean, b.mean) << k;
    EXPECT_EQ(a.median, b.median) << k;
    EXPECT_EQ(a.terrain, b.terrain) << k;
  }
  EXPECT_EQ(w.summary->evaluations, s1.summary->evaluations + s2.summary->evaluations);
  EXPECT_EQ(slurp(whole + "/best.xml"), slurp(seeded + "/best.xml"));
  for (const std::string& d : {whole, stage1, seeded})
    fs::remove_all(fs::path(d).parent_path());
}

}  // namespace
}  // namespace snakebot
