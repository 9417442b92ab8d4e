#include "common/trial/fitness_aggregate.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace snakebot {
namespace {

TEST(FitnessAggregate, MeanMedianAndMinimumOfTrialFitness) {
  EXPECT_DOUBLE_EQ(aggregate_fitness({4, 1, 7}, FitnessAggregate::Mean), 4.0);
  EXPECT_EQ(aggregate_fitness({4, 1, 7}, FitnessAggregate::Median), 4.0);
  EXPECT_EQ(aggregate_fitness({4, 1, 7, 2}, FitnessAggregate::Median), 3.0);
  EXPECT_EQ(aggregate_fitness({4, 1, 7}, FitnessAggregate::Minimum), 1.0);
  EXPECT_EQ(aggregate_fitness({}, FitnessAggregate::Mean), 0.0);
  // The mean sums in trial order (the recorded fitness of a run is reproduced bit for bit).
  EXPECT_EQ(aggregate_fitness({0.1, 0.2, 0.3}, FitnessAggregate::Mean), (0.1 + 0.2 + 0.3) / 3.0);
}

TEST(FitnessAggregate, NamesRoundTrip) {
  for (FitnessAggregate a :
       {FitnessAggregate::Mean, FitnessAggregate::Median, FitnessAggregate::Minimum})
    EXPECT_EQ(aggregate_from_name(aggregate_name(a)), a);
  EXPECT_EQ(aggregate_name(FitnessAggregate::Minimum), "min");
  EXPECT_FALSE(aggregate_from_name("average").has_value());
}

// A trial that could not run, or whose fitness is not finite, scores 0; the others their fitness.
TEST(FitnessAggregate, ErrorsAndNonFiniteTrialsScoreZero) {
  TrialResult ok;
  ok.fitness = 42.5;
  TrialResult unstable;
  unstable.status = TrialStatus::Unstable;
  unstable.fitness = 7;
  TrialResult error;
  error.status = TrialStatus::Error;
  error.fitness = 9;
  TrialResult nan;
  nan.fitness = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(trial_score(ok), 42.5);
  EXPECT_EQ(trial_score(unstable), 7.0);
  EXPECT_EQ(trial_score(error), 0.0);
  EXPECT_EQ(trial_score(nan), 0.0);
  EXPECT_EQ(genome_fitness({ok, error, nan}, FitnessAggregate::Mean), 42.5 / 3.0);
  EXPECT_EQ(genome_fitness({ok, unstable}, FitnessAggregate::Minimum), 7.0);
}

}  // namespace
}  // namespace snakebot
