#include "master/stage_policy.hpp"

#include <algorithm>

#include "common/base/random.hpp"
#include "master/seeding.hpp"

namespace snakebot {

Stage first_stage(const RunConfig& config) {
  if (config.approach == Approach::Canonical || !config.seed_pool.empty()) return Stage::Sensing;
  return Stage::Locomotion;
}

Approach stage_approach(const RunConfig& config, Stage stage) {
  return stage == Stage::Locomotion ? Approach::Canonical : config.approach;
}

std::uint32_t stage_cap(const RunConfig& config, Stage stage) {
  if (config.approach == Approach::Canonical) return config.canonical_generations;
  return stage == Stage::Locomotion ? config.stage1_generations : config.stage2_generations;
}

std::uint32_t run_generation_cap(const RunConfig& config) {
  if (first_stage(config) == Stage::Sensing) return stage_cap(config, Stage::Sensing);
  if (config.stages == RunStages::Stage1) return config.stage1_generations;
  return config.stage1_generations + config.stage2_generations;
}

std::uint32_t remaining_generations(const RunConfig& config, Stage stage,
                                    std::uint32_t generation) {
  const std::uint32_t cap = stage_cap(config, stage);
  std::uint32_t left = cap - 1 - std::min(cap - 1, generation);
  if (stage == Stage::Locomotion && config.stages == RunStages::Both)
    left += config.stage2_generations;
  return left;
}

Terrain stage_start_terrain(const RunConfig& config, Stage stage) {
  return stage == Stage::Sensing && config.curriculum == Curriculum::AlwaysRough ? Terrain::Rough
                                                                                 : Terrain::Smooth;
}

Terrain next_terrain(const RunConfig& config, Stage stage, Terrain terrain, double best) {
  if (stage == Stage::Sensing && terrain == Terrain::Smooth &&
      config.curriculum == Curriculum::RoughAfterThreshold && best >= config.rough_threshold)
    return Terrain::Rough;
  return terrain;
}

bool stage_over(const RunConfig& config, Stage stage, std::uint32_t generation,
                const std::vector<Genome>& population, const std::vector<double>& fitness) {
  if (generation + 1 >= stage_cap(config, stage)) return true;
  const double best = fitness.empty() ? 0.0 : *std::max_element(fitness.begin(), fitness.end());
  if (stage == Stage::Sensing) return best >= config.target_fitness;
  switch (config.stage1_stop) {
    case Stage1Stop::First:
      return best >= config.target_fitness;
    case Stage1Stop::Pool: {
      const auto idx = best_distinct_indices(population, fitness, config.gp.pool_size);
      return idx.size() == config.gp.pool_size && fitness[idx.back()] >= config.target_fitness;
    }
    case Stage1Stop::Generations:
      return false;
  }
  return false;
}

HandedPool stage1_pool(const RunConfig& config, const std::vector<Genome>& population,
                       const std::vector<double>& fitness, std::uint32_t generation) {
  HandedPool pool;
  for (std::size_t i : best_distinct_indices(population, fitness, config.gp.pool_size)) {
    pool.genomes.push_back(population[i]);
    pool.fitness.push_back(fitness[i]);
    pool.recorded_fitness.push_back(fitness[i]);
    pool.generations.push_back(generation);
  }
  return pool;
}

GenerationTrials pool_rerun_trials(const RunConfig& config, std::uint32_t generation) {
  GenerationTrials t;
  t.scene.kind = SceneKind::Plain;
  t.scene.terrain = Terrain::Smooth;
  t.scene.map_seed = config.map_seed;
  for (std::uint32_t k = 0; k < config.pool_trials; ++k)
    t.trial_seeds.push_back(derive_seed(config.seed, stage_number(Stage::Locomotion), generation, k,
                                        StreamPurpose::PoolTrials));
  return t;
}

HandedPool rank_pool(const RunConfig& config, const std::vector<HallOfFameEntry>& candidates,
                     const std::vector<double>& rerun_fitness, const GenerationTrials& rerun) {
  std::vector<std::size_t> order(candidates.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return rerun_fitness[a] > rerun_fitness[b];
  });
  HandedPool pool;
  pool.rerun = rerun;
  for (std::size_t k = 0; k < order.size() && k < config.gp.pool_size; ++k) {
    const HallOfFameEntry& e = candidates[order[k]];
    pool.genomes.push_back(e.genome);
    pool.fitness.push_back(rerun_fitness[order[k]]);
    pool.recorded_fitness.push_back(e.fitness);
    pool.generations.push_back(e.generation);
  }
  return pool;
}

}  // namespace snakebot
