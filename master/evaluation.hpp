// Scoring a generation: every genome on every trial of the generation through a BatchEvaluator,
// each trial's fitness combined by [fitness] aggregate. A (genome, scene, trial seed) result
// already known is reused, not simulated again: from an earlier generation, or from a copy of the
// genome in the same one. The known results are the run's cache, kept in the checkpoint.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/genome/genome_key.hpp"
#include "common/run/checkpoint.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "common/trial/evolution_trials.hpp"
#include "common/trial/fitness_aggregate.hpp"

namespace snakebot {

// One generation's scores and what it cost.
struct GenerationScore {
  std::vector<double> fitness;              // per genome, the aggregate of its trials
  std::size_t evaluations = 0;              // (genome, trial) values used: population × trials
  std::size_t simulated = 0;                // trials simulated (the rest reused known results)
  std::size_t reused = 0;                   // evaluations - simulated
  int unstable = 0;                         // simulated trials that blew up (fitness 0)
  int escaped = 0;                          // simulated trials that left the corridor (fitness 0)
  int errors = 0;                           // simulated trials that could not run (fitness 0)
  std::vector<std::string> error_messages;  // the first three errors' messages
};

class PopulationEvaluator {
 public:
  // `cache` is the run's list of known results (CheckpointState::cache): read now, and kept in
  // step with every evaluation. Both references must outlive this object.
  PopulationEvaluator(BatchEvaluator& evaluator, std::vector<CacheEntry>& cache,
                      FitnessAggregate aggregate);

  // Scores `population` on `trials`. First forgets the known results of any other trials: a
  // run's trials change only forward (stage 1 -> 2, smooth -> rough, or every generation under
  // the "generation" policies) and never come back, so this keeps the cache, and the checkpoint,
  // to what can still be reused without changing any result. Each trial counts its
  // trial_score() (common/trial/fitness_aggregate.hpp: 0 for an error). Nothing when the evaluator
  // was stopped.
  std::optional<GenerationScore> evaluate(const std::vector<Genome>& population,
                                          const GenerationTrials& trials);

 private:
  struct Key {
    GenomeKey genome;
    SceneKind kind;
    Terrain terrain;
    std::uint64_t map_seed;
    std::uint64_t trial_seed;
    auto operator<=>(const Key&) const = default;
  };
  void forget_other_trials(const GenerationTrials& trials);

  BatchEvaluator& evaluator_;
  std::vector<CacheEntry>& cache_;
  FitnessAggregate aggregate_;
  std::map<Key, double> known_;  // fitness of every entry of cache_
};

}  // namespace snakebot
