#include "report/robustness.hpp"

#include "common/base/errors.hpp"

#include <gtest/gtest.h>

#include <set>

#include "common/base/random.hpp"

namespace snakebot::report {
namespace {

TEST(Robustness, UnseenTrialsAreDerivedAndDistinct) {
  const auto trials = unseen_trials(5, 4);
  ASSERT_EQ(trials.size(), 4u);
  std::set<std::uint64_t> maps, seeds;
  for (const auto& t : trials) {
    maps.insert(t.map_seed);
    seeds.insert(t.trial_seed);
  }
  EXPECT_EQ(maps.size(), 4u);
  EXPECT_EQ(seeds.size(), 4u);
  EXPECT_EQ(trials[2].map_seed, derive_seed(5, 3, 0, 2, StreamPurpose::MapSeed));
  EXPECT_EQ(trials[2].trial_seed, derive_seed(5, 3, 0, 2, StreamPurpose::TrialSeeds));
  EXPECT_EQ(unseen_trials(5, 4)[3].map_seed, trials[3].map_seed);
  EXPECT_NE(unseen_trials(6, 4)[0].map_seed, trials[0].map_seed);
}

TEST(Robustness, ReevaluatesEveryGenomeOnEveryTrialAndSummarisesPerApproach) {
  std::vector<BestOfRun> genomes(3);
  genomes[0].approach = "gt";
  genomes[1].approach = "canonical";
  genomes[2].approach = "gt";
  genomes[2].genome.lrf.alleles = {1, 2, 3};
  const auto trials = unseen_trials(9, 3);
  // A stand-in simulation: fitness from the genome's first allele and the trial index.
  const std::vector<RobustnessJob> jobs = robustness_jobs(genomes.size(), trials);
  ASSERT_EQ(jobs.size(), 9u) << "one batch of every pair, so that it can be spread over workers";
  EXPECT_EQ(jobs[4].genome, 1u);
  EXPECT_EQ(jobs[4].trial.index, 1);
  std::vector<double> f;
  for (const RobustnessJob& j : jobs)
    f.push_back(90.0 + 10.0 * genomes[j.genome].genome.lrf.alleles[0] + 10.0 * j.trial.index);
  const auto fitness = fitness_by_genome(genomes.size(), trials, f);
  ASSERT_EQ(fitness.size(), 3u);
  EXPECT_EQ(fitness[0], (std::vector<double>{90, 100, 110}));
  EXPECT_EQ(fitness[2], (std::vector<double>{100, 110, 120}));
  const auto rows = robustness_table(genomes, fitness, 100.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].approach, "gt");
  EXPECT_EQ(rows[0].genomes, 2);
  EXPECT_EQ(rows[0].trials, 6);
  EXPECT_DOUBLE_EQ(rows[0].mean, 105.0);
  EXPECT_DOUBLE_EQ(rows[0].min, 90.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_of_worst, 95.0);
  EXPECT_DOUBLE_EQ(rows[0].share_above, 3.0 / 6.0);  // 110, 110, 120
  EXPECT_EQ(rows[1].approach, "canonical");
  EXPECT_DOUBLE_EQ(rows[1].share_above, 1.0 / 3.0);
  const std::string md = robustness_markdown(rows, 100.0);
  EXPECT_NE(md.find("| gt | 2 | 6 | 105.0 | 90.0 | 95.0 | 50.0% |"), std::string::npos) << md;
  EXPECT_NE(robustness_csv(rows).find("\ngt,2,6,105,90,95,0.5\n"), std::string::npos);
}

TEST(Robustness, EachRunsRobustValueIsItsMeanOverTheUnseenTrials) {
  std::vector<BestOfRun> genomes(3);
  genomes[0] = {"gt", 4, {}};
  genomes[1] = {"canonical", 0, {}};
  genomes[2] = {"gt", 7, {}};
  // Genome 1 was not re-run (no trial): it has no robust value.
  const std::vector<std::vector<double>> fitness = {{10, 20, 60}, {}, {0.1, 0.2}};
  const std::vector<RunRobustValue> v = robust_values(genomes, fitness);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].approach, "gt");
  EXPECT_EQ(v[0].run, 4);
  EXPECT_EQ(v[0].trials, 3);
  EXPECT_DOUBLE_EQ(v[0].mean, 30.0);
  EXPECT_EQ(v[1].run, 7);
  EXPECT_EQ(v[1].trials, 2);
  EXPECT_EQ(v[1].mean, (0.1 + 0.2) / 2.0);
}

TEST(Robustness, ResultsOfAnotherCountAreAFailure) {
  std::vector<BestOfRun> genomes(2);
  EXPECT_THROW(fitness_by_genome(genomes.size(), unseen_trials(1, 2), std::vector<double>{1}),
               RuntimeFailure);
}

}  // namespace
}  // namespace snakebot::report
