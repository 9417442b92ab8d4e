// master/run_records.cpp: what a run records about itself (the log, stats rows, best.xml, the hall
// of fame, summary.json's content), on small states built here.
#include "master/run_records.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "common/genome/genome_rules.hpp"
#include "common/run/best_files.hpp"
#include "common/run/hall_of_fame.hpp"
#include "common/trial/evolution_trials.hpp"
#include "master/shape_statistics.hpp"
#include "support/files.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Both trees the constant `v`: one level each.
Genome constant(double v) {
  Genome g;
  g.horizontal.nodes = {Node{Symbol::Constant, v}};
  g.vertical.nodes = {Node{Symbol::Constant, v}};
  return g;
}

// sin(time) horizontally (two levels), the constant `v` vertically.
Genome waving(double v) {
  Genome g = constant(v);
  g.horizontal.nodes = {Node{Symbol::Sin, 0}, Node{Symbol::Time, 0}};
  return g;
}

class RecordsTest : public testing::ScratchDirTest {
 protected:
  std::string dir() const { return dir_.string(); }
};

TEST(Records, DurationTextIsMinutesAndSecondsOrHoursAndMinutes) {
  EXPECT_EQ(duration_text(0), "0m00s");
  EXPECT_EQ(duration_text(187), "3m07s");
  EXPECT_EQ(duration_text(59.4), "0m59s");
  EXPECT_EQ(duration_text(59.5), "1m00s");  // rounded to the second
  EXPECT_EQ(duration_text(3599.4), "59m59s");
  EXPECT_EQ(duration_text(3600), "1h00m");
  EXPECT_EQ(duration_text(3725), "1h02m");
  EXPECT_EQ(duration_text(100 * 3600 + 59 * 60 + 59), "100h59m");
  EXPECT_EQ(duration_text(-1), "?");
  EXPECT_EQ(duration_text(std::nan("")), "?");
  EXPECT_EQ(duration_text(std::numeric_limits<double>::infinity()), "?");
}

// Identical genomes count once among the distinct ones, as evaluation reuses their results.
TEST(Records, GenerationFiguresCountDistinctGenomesAndTheWorstFitness) {
  const std::vector<Genome> population = {constant(0.5), waving(0.5), constant(0.5), constant(-0.0),
                                          constant(0.0)};
  SampleSummary g;
  g.min = -3.5;
  g.max = 7;
  const GenerationFigures f = generation_figures(population, g, 40, 12);
  EXPECT_EQ(f.evaluations, 40u);
  EXPECT_EQ(f.simulations, 12u);
  EXPECT_EQ(f.worst, -3.5);
  // 0.0 and -0.0 are different genomes (their trees' constants differ in a bit).
  EXPECT_EQ(f.distinct_genomes, 4u);
  EXPECT_EQ(f.mean_tree_depth, population_shape(population).mean_tree_depth);
  EXPECT_DOUBLE_EQ(f.mean_tree_depth, 11.0 / 10.0);
  EXPECT_EQ(generation_figures({}, g, 0, 0).distinct_genomes, 0u);
}

TEST(Records, StatsRowTakesTheStateTheSummaryAndTheFigures) {
  CheckpointState s;
  s.stage = Stage::Sensing;
  s.generation = 7;
  s.evaluations = 900;
  s.simulations = 450;
  s.terrain = Terrain::Rough;
  s.wall_seconds = 12.34567;
  SampleSummary g;
  g.max = 9;
  g.mean = 4;
  g.median = 3.5;
  g.std_dev = 1.25;
  const Incidents incidents{1, 2, 3, 4};
  const GenerationFigures figures{10, 5, -1, 8, 3.5};
  const StatsRow row = stats_row(s, g, 17.5, incidents, figures);
  EXPECT_EQ(row.stage, Stage::Sensing);
  EXPECT_EQ(row.generation, 7u);
  EXPECT_EQ(row.evaluations, 900u);
  EXPECT_EQ(row.simulations, 450u);
  EXPECT_EQ(row.best, 9);
  EXPECT_EQ(row.mean, 4);
  EXPECT_EQ(row.median, 3.5);
  EXPECT_EQ(row.std_dev, 1.25);
  EXPECT_EQ(row.mean_tree_size, 17.5);
  EXPECT_EQ(row.terrain, Terrain::Rough);
  EXPECT_EQ(row.wall_seconds, round_to_milliseconds(12.34567));
  EXPECT_EQ(row.incidents, incidents);
  EXPECT_EQ(row.figures, figures);
}

// The first best is recorded; a better one replaces it; an equal or worse one does not.
TEST_F(RecordsTest, RecordBestKeepsTheStagesBestAndWritesBestXml) {
  CheckpointState s;
  s.population = {constant(0.1), constant(0.2), constant(0.3)};
  s.fitness = {5, 8, 8};  // a tie: the lower index
  s.generation = 2;
  s.terrain = Terrain::Smooth;
  ASSERT_TRUE(record_best(dir(), s));
  EXPECT_EQ(s.best, constant(0.2));
  EXPECT_EQ(s.best_fitness, 8);
  EXPECT_EQ(s.best_generation, 2u);
  EXPECT_EQ(s.best_terrain, Terrain::Smooth);
  EXPECT_EQ(read_best_genome(dir_, GenomeRules{}), constant(0.2));
  EXPECT_THAT(read_best_text(dir_).value_or(""), HasSubstr("fitness 8\n"));

  // The next generation only ties: nothing changes, best.xml stays.
  s.population = {constant(0.4)};
  s.fitness = {8};
  s.generation = 3;
  s.terrain = Terrain::Rough;
  EXPECT_FALSE(record_best(dir(), s));
  EXPECT_EQ(s.best, constant(0.2));
  EXPECT_EQ(s.best_generation, 2u);
  EXPECT_EQ(read_best_genome(dir_, GenomeRules{}), constant(0.2));

  // Better, on the terrain that scored it.
  s.fitness = {8.5};
  EXPECT_TRUE(record_best(dir(), s));
  EXPECT_EQ(s.best, constant(0.4));
  EXPECT_EQ(s.best_fitness, 8.5);
  EXPECT_EQ(s.best_generation, 3u);
  EXPECT_EQ(s.best_terrain, Terrain::Rough);
  EXPECT_EQ(read_best_genome(dir_, GenomeRules{}), constant(0.4));
}

// A first best is recorded whatever its fitness, also a negative one.
TEST_F(RecordsTest, AFirstBestIsRecordedWhateverItsFitness) {
  CheckpointState s;
  s.population = {constant(0.1)};
  s.fitness = {-2};
  EXPECT_TRUE(record_best(dir(), s));
  EXPECT_EQ(s.best_fitness, -2);
  EXPECT_TRUE(fs::exists(dir_ / "best.xml"));
}

TEST(Records, ANewHallOfFameHasTheConfigsSizeAndAggregateAndNoEntries) {
  RunConfig c;
  c.hall_of_fame = 3;
  c.aggregate = FitnessAggregate::Minimum;
  const HallOfFame hall = new_hall_of_fame(c);
  EXPECT_EQ(hall.size, 3u);
  EXPECT_EQ(hall.aggregate, FitnessAggregate::Minimum);
  EXPECT_TRUE(hall.entries.empty());
  EXPECT_FALSE(hall.begins);
}

// The hall gets the generation with the trials of its stage, generation and terrain, and the
// file is written only when the hall changed.
TEST_F(RecordsTest, RecordHallOfFameWritesTheFileOnlyWhenTheHallChanged) {
  RunConfig c;
  c.hall_of_fame = 2;
  CheckpointState s;
  s.hall_of_fame = new_hall_of_fame(c);
  s.stage = Stage::Locomotion;
  s.generation = 4;
  s.terrain = Terrain::Rough;
  s.population = {constant(0.1), constant(0.2), constant(0.3)};
  s.fitness = {1, 3, 2};
  ASSERT_TRUE(record_hall_of_fame(dir(), c, s));
  const HallOfFame written = read_hall_of_fame_file(dir_ / kHallOfFameFile);
  EXPECT_EQ(written, *s.hall_of_fame);
  ASSERT_EQ(written.entries.size(), 2u);
  EXPECT_EQ(written.entries[0].genome, constant(0.2));
  EXPECT_EQ(written.entries[1].genome, constant(0.3));
  const GenerationTrials trials =
      generation_trials(c.seed, c.trial_policy(), Stage::Locomotion, 4, Terrain::Rough);
  EXPECT_EQ(written.entries[0].scene, trials.scene);
  EXPECT_EQ(written.entries[0].trial_seeds, trials.trial_seeds);
  EXPECT_EQ(written.entries[0].generation, 4u);
  EXPECT_EQ(written.entries[0].index, 1u);

  // A later generation that beats none of them: the hall and its file stay as they were.
  fs::remove(dir_ / kHallOfFameFile);
  s.generation = 5;
  s.population = {constant(0.4)};
  s.fitness = {0.5};
  EXPECT_FALSE(record_hall_of_fame(dir(), c, s));
  EXPECT_FALSE(fs::exists(dir_ / kHallOfFameFile));
  EXPECT_EQ(*s.hall_of_fame, written);
}

// Every worker rank has a place (index 0 = rank 1); ranks not heard from stay empty, ranks out
// of range are ignored, times are rounded to milliseconds.
TEST(Records, SessionUsageGivesEachWorkerRankItsPlace) {
  RunSummary r;
  SessionUsage u;
  u.ranks = 4;
  u.master_cpu_seconds = 1.23456;
  u.master_peak_rss_mib = 80.5;
  u.workers = {RankUsage{3, ProcessUsage{2.0004, 30}}, RankUsage{1, ProcessUsage{7.5, 10}},
               RankUsage{0, ProcessUsage{99, 99}}, RankUsage{4, ProcessUsage{99, 99}}};
  set_session_usage(r, u);
  EXPECT_EQ(r.ranks, 4);
  EXPECT_EQ(r.master_cpu_seconds, round_to_milliseconds(1.23456));
  EXPECT_EQ(r.master_peak_rss_mib, 80.5);
  using Opt = std::optional<double>;
  EXPECT_EQ(r.worker_peak_rss_mib, (std::vector<Opt>{10.0, std::nullopt, 30.0}));
  EXPECT_EQ(r.worker_cpu_seconds, (std::vector<Opt>{7.5, std::nullopt, 2.0}));

  // One rank: the trials ran in the master's process, no worker lists.
  set_session_usage(r, SessionUsage{});
  EXPECT_EQ(r.ranks, 1);
  EXPECT_TRUE(r.worker_peak_rss_mib.empty());
  EXPECT_TRUE(r.worker_cpu_seconds.empty());
}

// A worker process serves run after run (an experiment): a run's CPU counts from the workers'
// reports when its session began; a rank that had not reported then counts whole; memory is the
// process's peak.
TEST(Records, UsageSinceCountsWorkerCpuFromTheSessionStart) {
  const std::vector<RankUsage> start = {RankUsage{1, ProcessUsage{100.0, 18}},
                                        RankUsage{2, ProcessUsage{98.5, 19}}};
  const std::vector<RankUsage> now = {RankUsage{2, ProcessUsage{120.0, 21}},
                                      RankUsage{1, ProcessUsage{130.25, 18}},
                                      RankUsage{3, ProcessUsage{4.0, 17}}};
  const std::vector<RankUsage> since = usage_since(now, start);
  EXPECT_EQ(since, (std::vector<RankUsage>{RankUsage{2, ProcessUsage{21.5, 21}},
                                           RankUsage{1, ProcessUsage{30.25, 18}},
                                           RankUsage{3, ProcessUsage{4.0, 17}}}));
  EXPECT_EQ(usage_since(now, {}), now);
  // A report older than the start (never in practice) counts as none, not as negative time.
  EXPECT_EQ(usage_since(start, now)[0].usage.cpu_seconds, 0.0);
}

TEST(Records, RunSummaryOfAStageOneState) {
  RunConfig c;
  c.seed = 9;
  CheckpointState s;
  s.stage = Stage::Locomotion;
  s.generation = 3;
  s.evaluations = 100;
  s.simulations = 60;
  s.wall_seconds = 5.0004;
  s.best_fitness = 500;  // stage 1's best is not the run's result
  s.pool = {constant(0.1), constant(0.2)};
  const RunSummary r = run_summary(c, s, RunStatus::Running, SessionUsage{}, std::nullopt);
  EXPECT_EQ(r.status, RunStatus::Running);
  EXPECT_EQ(r.approach, "gt");
  EXPECT_EQ(r.seed, 9u);
  EXPECT_EQ(r.best_fitness, 0);
  EXPECT_FALSE(r.reached_target);
  EXPECT_EQ(r.stage, Stage::Locomotion);
  EXPECT_EQ(r.generation, 3u);
  EXPECT_EQ(r.evaluations, 100u);
  EXPECT_EQ(r.simulations, 60u);
  EXPECT_EQ(r.wall_seconds, round_to_milliseconds(5.0004));
  EXPECT_EQ(r.pool_size, c.gp.pool_size);
  EXPECT_EQ(r.pool_genomes, 2u);
  EXPECT_FALSE(r.best_trials);
  EXPECT_FALSE(r.unstable_trials);
}

// In the corridor stage the best is the run's result, with the trials that scored it (those of
// its own generation and terrain, not the current ones), and the target is reached at >=.
TEST(Records, RunSummaryOfACorridorStateNamesTheBestsTrials) {
  RunConfig c;
  c.approach = Approach::Canonical;
  c.target_fitness = 120;
  CheckpointState s;
  s.stage = Stage::Sensing;
  s.generation = 9;
  s.terrain = Terrain::Rough;
  s.best = constant(0.3);
  s.best_fitness = 120;
  s.best_generation = 4;
  s.best_terrain = Terrain::Smooth;
  const Incidents totals{1, 2, 3, 4};
  const RunSummary r = run_summary(c, s, RunStatus::Finished, SessionUsage{}, totals);
  EXPECT_EQ(r.status, RunStatus::Finished);
  EXPECT_EQ(r.approach, "canonical");
  EXPECT_EQ(r.best_fitness, 120);
  EXPECT_TRUE(r.reached_target);
  EXPECT_EQ(r.pool_size, 0u);
  EXPECT_EQ(r.unstable_trials, 1u);
  EXPECT_EQ(r.mutation_give_ups, 4u);
  const GenerationTrials t =
      generation_trials(c.seed, c.trial_policy(), Stage::Sensing, 4, Terrain::Smooth);
  ASSERT_TRUE(r.best_trials);
  EXPECT_EQ(*r.best_trials, (BestTrials{Stage::Sensing, 4, t.scene, t.trial_seeds}));
  s.best_fitness = 119.99;
  EXPECT_FALSE(run_summary(c, s, RunStatus::Finished, SessionUsage{}, totals).reached_target);
}

// Every line goes to DIR/log.txt (appended to what is there) with a time stamp, flushed at once.
TEST_F(RecordsTest, TheRunLogAppendsToLogTxt) {
  testing::spit(dir_ / "log.txt", "an earlier session\n");
  {
    const auto log = open_run_log(dir());
    log->info("generation {} done", 3);
    // Flushed at once: the file holds the line before the logger ends.
    EXPECT_THAT(testing::slurp(dir_ / "log.txt"), HasSubstr("] generation 3 done\n"));
  }
  const std::string text = testing::slurp(dir_ / "log.txt");
  EXPECT_EQ(text.rfind("an earlier session\n[", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

}  // namespace
}  // namespace snakebot
