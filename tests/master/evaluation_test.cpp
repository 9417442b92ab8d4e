// Scoring a generation through a BatchEvaluator stand-in: every trial simulated once, a result
// known from an earlier generation or a copy reused and counted, the aggregate over the trials
// (mean, median, minimum), errors and non-finite values scoring 0, and the cache kept in step
// with the checkpoint's list; the longest predicted trials dispatched first, their results put
// back in job order.
#include "master/evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "master/seeding.hpp"
#include "master/trial_order.hpp"

namespace snakebot {
namespace {

// Answers trial seed s of genome g with the fitness table_[g's index][s], counts what it was
// asked. Statuses and fitness can be forced per trial seed.
class TableEvaluator final : public BatchEvaluator {
 public:
  explicit TableEvaluator(const std::vector<Genome>& genomes) : genomes_(genomes) {}
  TrialBatch evaluate(const std::vector<TrialJob>& jobs) override {
    ++batches;
    TrialBatch out;
    for (const TrialJob& j : jobs) {
      ++simulated;
      dispatched.push_back(*j.genome);
      texts.push_back(j.genome_xml != nullptr ? *j.genome_xml : "");
      text_at.push_back(j.genome_xml);
      const auto index = static_cast<double>(
          std::find(genomes_.begin(), genomes_.end(), *j.genome) - genomes_.begin());
      TrialResult r;
      r.fitness = 10.0 * index + static_cast<double>(j.trial.trial_seed);
      if (const auto it = forced.find(j.trial.trial_seed); it != forced.end()) r = it->second;
      out.results.push_back(r);
    }
    return out;
  }
  int parallelism() const override { return 1; }
  int ranks() const override { return 1; }

  std::size_t batches = 0;
  std::size_t simulated = 0;
  std::vector<Genome> dispatched;           // every job's genome, in the order the jobs came
  std::vector<std::string> texts;           // every job's genome text ("" if none), in that order
  std::vector<const std::string*> text_at;  // where each job's text was (alive in the call only)
  std::map<std::uint64_t, TrialResult> forced;

 private:
  std::vector<Genome> genomes_;
};

std::vector<Genome> genomes(std::size_t n) {
  GpDef def;
  def.population_size = n;
  return initial_population(Approach::Canonical, {}, def, Sensing::Off, 9, Stage::Locomotion);
}

GenerationTrials trials(std::vector<std::uint64_t> seeds, std::uint64_t map_seed = 1) {
  return GenerationTrials{SceneSpec{SceneKind::Corridor, Terrain::Smooth, map_seed},
                          std::move(seeds)};
}

TEST(PopulationEvaluator, DispatchesTheLongestPredictedFirstAndPutsResultsBackInJobOrder) {
  const std::vector<Genome> g = genomes(12);
  TableEvaluator table(g);
  std::vector<CacheEntry> cache;
  PopulationEvaluator eval(table, cache, FitnessAggregate::Mean);
  const auto score = eval.evaluate(g, trials({3, 5}));
  ASSERT_TRUE(score.has_value());
  // Dispatched by predicted cost, largest first (the trees differ in size, so the order is not
  // the population's).
  ASSERT_EQ(table.dispatched.size(), 24u);
  for (std::size_t k = 1; k < table.dispatched.size(); ++k)
    EXPECT_GE(predicted_trial_cost_ms(table.dispatched[k - 1]),
              predicted_trial_cost_ms(table.dispatched[k]))
        << k;
  std::vector<Genome> job_order;
  for (const Genome& x : g)
    job_order.insert(job_order.end(), {x, x});
  EXPECT_NE(table.dispatched, job_order);
  // Each genome gets its own results: mean of 10 i + 3 and 10 i + 5.
  for (std::size_t i = 0; i < g.size(); ++i)
    EXPECT_EQ(score->fitness[i], 10.0 * static_cast<double>(i) + 4.0) << i;
  // The cache (the checkpoint's list) stays in population and seed order.
  ASSERT_EQ(cache.size(), 24u);
  for (std::size_t k = 0; k < cache.size(); ++k) {
    EXPECT_EQ(cache[k].genome, genome_key(genome_to_xml(g[k / 2]))) << k;
    EXPECT_EQ(cache[k].trial_seed, k % 2 == 0 ? 3u : 5u) << k;
    EXPECT_EQ(cache[k].fitness, 10.0 * static_cast<double>(k / 2) + (k % 2 == 0 ? 3 : 5)) << k;
  }
}

TEST(PopulationEvaluator, WritesEachGenomeOnceAndHandsTheTextToAllItsJobs) {
  const std::vector<Genome> g = genomes(4);
  TableEvaluator table(g);
  std::vector<CacheEntry> cache;
  PopulationEvaluator eval(table, cache, FitnessAggregate::Mean);
  ASSERT_TRUE(eval.evaluate(g, trials({3, 5, 8})).has_value());
  ASSERT_EQ(table.texts.size(), 12u);
  std::map<std::string, const std::string*> text_of;
  for (std::size_t k = 0; k < table.texts.size(); ++k) {
    // The genome's own text, as the dispatcher would write it.
    EXPECT_EQ(table.texts[k], genome_to_xml(table.dispatched[k])) << k;
    // One text per genome, shared by its three trials.
    EXPECT_EQ(text_of.emplace(table.texts[k], table.text_at[k]).first->second, table.text_at[k])
        << k;
  }
  EXPECT_EQ(text_of.size(), 4u);
}

TEST(PopulationEvaluator, AGenomeSeenAgainOnTheSameTrialsIsNotSimulatedAgainAndIsCounted) {
  const std::vector<Genome> g = genomes(3);
  TableEvaluator table(g);
  std::vector<CacheEntry> cache;
  PopulationEvaluator eval(table, cache, FitnessAggregate::Mean);
  // Genome 0 twice in the population: simulated once.
  const std::vector<Genome> pop = {g[0], g[1], g[0]};
  const auto first = eval.evaluate(pop, trials({1, 2}));
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->evaluations, 6u);
  EXPECT_EQ(first->simulated, 4u);
  EXPECT_EQ(first->reused, 2u);
  EXPECT_EQ(table.simulated, 4u);
  EXPECT_EQ(first->fitness, (std::vector<double>{1.5, 11.5, 1.5}));
  EXPECT_EQ(cache.size(), 4u) << "the checkpoint's list holds every simulated trial";
  // The next generation with the same trials: only the new genome is simulated.
  const auto second = eval.evaluate({g[1], g[2], g[0]}, trials({1, 2}));
  EXPECT_EQ(second->simulated, 2u);
  EXPECT_EQ(second->reused, 4u);
  EXPECT_EQ(table.simulated, 6u);
  EXPECT_EQ(second->fitness, (std::vector<double>{11.5, 21.5, 1.5}));
  // Everything known: no trial at all.
  const auto third = eval.evaluate({g[2], g[2]}, trials({2, 1}));
  EXPECT_EQ(third->simulated, 0u);
  EXPECT_EQ(third->reused, 4u);
  EXPECT_EQ(table.simulated, 6u);
}

TEST(PopulationEvaluator, KnownResultsComeBackFromTheCheckpointsList) {
  const std::vector<Genome> g = genomes(2);
  TableEvaluator table(g);
  std::vector<CacheEntry> cache;
  {
    PopulationEvaluator eval(table, cache, FitnessAggregate::Mean);
    eval.evaluate(g, trials({4}));
  }
  std::vector<CacheEntry> resumed = cache;  // as read back from checkpoint.xml
  TableEvaluator after(g);
  PopulationEvaluator eval(after, resumed, FitnessAggregate::Mean);
  const auto score = eval.evaluate(g, trials({4}));
  EXPECT_EQ(after.simulated, 0u);
  EXPECT_EQ(score->fitness, (std::vector<double>{4, 14}));
}

TEST(PopulationEvaluator, OtherTrialsAreForgottenAndSimulatedAfresh) {
  const std::vector<Genome> g = genomes(2);
  TableEvaluator table(g);
  std::vector<CacheEntry> cache;
  PopulationEvaluator eval(table, cache, FitnessAggregate::Mean);
  eval.evaluate(g, trials({1}));
  // Another map: nothing reusable, and the old results leave the cache.
  const auto other_map = eval.evaluate(g, trials({1}, 2));
  EXPECT_EQ(other_map->simulated, 2u);
  ASSERT_EQ(cache.size(), 2u);
  for (const CacheEntry& e : cache)
    EXPECT_EQ(e.scene.map_seed, 2u);
  // Back to the first map (which a run never does): simulated again, not taken from a stale
  // entry.
  EXPECT_EQ(eval.evaluate(g, trials({1}))->simulated, 2u);
}

TEST(PopulationEvaluator, MedianAndMinimumAggregateTheTrialsOfEachGenome) {
  const std::vector<Genome> g = genomes(2);
  const auto score = [&](FitnessAggregate how) {
    TableEvaluator table(g);
    std::vector<CacheEntry> cache;
    PopulationEvaluator eval(table, cache, how);
    return eval.evaluate(g, trials({7, 1, 4}))->fitness;
  };
  // Genome 0: 7, 1, 4; genome 1: 17, 11, 14.
  EXPECT_EQ(score(FitnessAggregate::Median), (std::vector<double>{4, 14}));
  EXPECT_EQ(score(FitnessAggregate::Minimum), (std::vector<double>{1, 11}));
  EXPECT_EQ(score(FitnessAggregate::Mean), (std::vector<double>{4, 14}));
  const auto two = [&](FitnessAggregate how) {
    TableEvaluator table(g);
    std::vector<CacheEntry> cache;
    PopulationEvaluator eval(table, cache, how);
    return eval.evaluate({g[0]}, trials({7, 2}))->fitness.front();
  };
  EXPECT_EQ(two(FitnessAggregate::Median), 4.5) << "the mean of the middle two";
  EXPECT_EQ(two(FitnessAggregate::Minimum), 2.0);
}

TEST(PopulationEvaluator, ErrorsAndNonFiniteFitnessScoreZeroAndStatusesAreCounted) {
  const std::vector<Genome> g = genomes(1);
  TableEvaluator table(g);
  TrialResult error;
  error.status = TrialStatus::Error;
  error.fitness = 50;
  error.message = "cannot run";
  TrialResult nan;
  nan.fitness = std::numeric_limits<double>::quiet_NaN();
  TrialResult unstable;
  unstable.status = TrialStatus::Unstable;
  TrialResult escaped;
  escaped.status = TrialStatus::Escaped;
  table.forced = {{1, error}, {2, nan}, {3, unstable}, {4, escaped}};
  std::vector<CacheEntry> cache;
  PopulationEvaluator eval(table, cache, FitnessAggregate::Mean);
  const auto score = eval.evaluate(g, trials({1, 2, 3, 4, 20}));
  EXPECT_EQ(score->fitness, (std::vector<double>{4.0}));  // (0 + 0 + 0 + 0 + 20) / 5
  EXPECT_EQ(score->errors, 1);
  EXPECT_EQ(score->error_messages, (std::vector<std::string>{"cannot run"}));
  EXPECT_EQ(score->unstable, 1);
  EXPECT_EQ(score->escaped, 1);
  ASSERT_EQ(cache.size(), 5u);
  EXPECT_EQ(cache[0].status, TrialStatus::Error);
  EXPECT_EQ(cache[0].fitness, 0.0);
  EXPECT_EQ(cache[1].fitness, 0.0);
}

TEST(PopulationEvaluator, AStoppedBatchScoresNothing) {
  struct Stopping final : BatchEvaluator {
    TrialBatch evaluate(const std::vector<TrialJob>&) override {
      return TrialBatch{BatchOutcome::Stopped, {}};
    }
    int parallelism() const override { return 1; }
    int ranks() const override { return 1; }
  } stopping;
  std::vector<CacheEntry> cache;
  PopulationEvaluator eval(stopping, cache, FitnessAggregate::Mean);
  EXPECT_FALSE(eval.evaluate(genomes(2), trials({1})).has_value());
  EXPECT_TRUE(cache.empty());
}

}  // namespace
}  // namespace snakebot
