#include "common/trial/fitness_aggregate.hpp"

#include <algorithm>
#include <cmath>

#include "common/base/sample_summary.hpp"

namespace snakebot {

std::string_view aggregate_name(FitnessAggregate a) {
  return name_of(kFitnessAggregateNames, a);
}

std::optional<FitnessAggregate> aggregate_from_name(std::string_view name) {
  return from_name(kFitnessAggregateNames, name);
}

double aggregate_fitness(std::vector<double> f, FitnessAggregate how) {
  if (f.empty()) return 0;
  switch (how) {
    case FitnessAggregate::Mean: {
      double sum = 0;
      for (double x : f)
        sum += x;
      return sum / static_cast<double>(f.size());
    }
    case FitnessAggregate::Median: {
      std::sort(f.begin(), f.end());
      return median_of_sorted(f);
    }
    case FitnessAggregate::Minimum:
      return *std::min_element(f.begin(), f.end());
  }
  return 0;
}

double trial_score(const TrialResult& result) {
  return result.status == TrialStatus::Error || !std::isfinite(result.fitness) ? 0.0
                                                                               : result.fitness;
}

double genome_fitness(const std::vector<TrialResult>& results, FitnessAggregate how) {
  std::vector<double> scores;
  scores.reserve(results.size());
  for (const TrialResult& r : results)
    scores.push_back(trial_score(r));
  return aggregate_fitness(std::move(scores), how);
}

}  // namespace snakebot
