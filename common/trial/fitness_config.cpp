#include "common/trial/fitness_config.hpp"

#include <cstdint>

namespace snakebot {

std::string_view curriculum_name(Curriculum c) {
  return name_of(kCurriculumNames, c);
}

FitnessConfig legacy_fitness_defaults() {
  FitnessConfig f;
  f.trial_seeds = TrialSeedPolicy::Stage;
  f.map = MapPolicy::Fixed;
  return f;
}

FitnessConfig read_fitness_config(TableReader& fitness, const FitnessConfig& defaults) {
  FitnessConfig f;
  f.trials = static_cast<int>(fitness.integer("trials", defaults.trials, 1, 1000));
  f.aggregate = fitness.choice("aggregate", defaults.aggregate, kFitnessAggregateNames);
  f.trial_seeds = fitness.choice("trial_seeds", defaults.trial_seeds, kTrialSeedPolicyNames);
  f.map = fitness.choice("map", defaults.map, kMapPolicyNames);
  f.map_seed = static_cast<std::uint64_t>(
      fitness.integer("map_seed", static_cast<std::int64_t>(defaults.map_seed), 0, INT64_MAX));
  f.curriculum = fitness.choice("curriculum", defaults.curriculum, kCurriculumNames);
  f.rough_threshold = fitness.real("rough_threshold", defaults.rough_threshold, 0, 1e9);
  return f;
}

}  // namespace snakebot
