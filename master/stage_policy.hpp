// The stage and curriculum policy of a run (the paper's "Incremental GP"): which stage a run
// starts in, how many generations a stage may take, when it ends early, what stage 1 hands over
// to stage 2, and when the corridor's rough terrain switches on. Pure functions of the config
// and the generation's fitness; the generation loop (master/evolution.cpp) follows them.
#pragma once

#include <cstdint>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/genome/stage.hpp"
#include "common/run/hall_of_fame.hpp"
#include "common/trial/evolution_trials.hpp"
#include "common/trial/trial_spec.hpp"
#include "master/run_config.hpp"

namespace snakebot {

// Canonical GP and a run seeded from a pool file start in the corridor stage; every other run
// in the sensorless stage 1.
Stage first_stage(const RunConfig& config);

// The approach that builds a stage's first population: canonical in stage 1 (random genomes),
// the run's own approach in stage 2.
Approach stage_approach(const RunConfig& config, Stage stage);

// The generation cap of `stage` (canonical_generations for canonical GP's single stage).
std::uint32_t stage_cap(const RunConfig& config, Stage stage);

// The most generations a run can take, both stages counted (a run seeded from a pool file has no
// stage 1; a run with run.stages = "stage1" no stage 2).
std::uint32_t run_generation_cap(const RunConfig& config);

// Generations still to run after `generation` of `stage`, the stages the run runs counted, at
// most.
std::uint32_t remaining_generations(const RunConfig& config, Stage stage, std::uint32_t generation);

// The terrain of generation 0 of `stage`: rough only in stage 2 with curriculum "always rough".
Terrain stage_start_terrain(const RunConfig& config, Stage stage);

// The curriculum: the terrain of the generation after one on `terrain` whose best fitness was
// `best`. Rough terrain appears from the generation after the best reaches rough_threshold
// (curriculum "threshold", stage 2 only), and stays.
Terrain next_terrain(const RunConfig& config, Stage stage, Terrain terrain, double best);

// Whether `stage` ends after `generation`, whose genomes `population` scored `fitness`: at the
// cap, when stage 2's best reaches target_fitness, or when stage 1's stop rule (run.stage1_stop)
// says so.
bool stage_over(const RunConfig& config, Stage stage, std::uint32_t generation,
                const std::vector<Genome>& population, const std::vector<double>& fitness);

// What stage 1 hands over to stage 2: its gp.pool_size best distinct genomes, best first (fewer
// when there were fewer distinct ones), with where each came from.
struct HandedPool {
  std::vector<Genome> genomes;
  std::vector<double> fitness;             // what ranks them: the re-run or the recorded fitness
  std::vector<double> recorded_fitness;    // as the evolution scored them
  std::vector<std::uint32_t> generations;  // the stage-1 generation that scored each
  GenerationTrials rerun;                  // the re-run's trials (no seeds for LastGeneration)
};
// PoolSource::LastGeneration: the best distinct genomes of the last generation, by fitness.
HandedPool stage1_pool(const RunConfig& config, const std::vector<Genome>& population,
                       const std::vector<double>& fitness, std::uint32_t generation);

// PoolSource::HallOfFame: the trials that re-run the candidates: run.pool_trials fresh seeds
// (derive_seed(run seed, 1, generation, k, PoolTrials)) on the plain, after stage-1 generation
// `generation`, the last.
GenerationTrials pool_rerun_trials(const RunConfig& config, std::uint32_t generation);
// The gp.pool_size candidates (stage 1's hall of fame, best first) with the best re-run fitness,
// best first; ties keep the hall's order.
HandedPool rank_pool(const RunConfig& config, const std::vector<HallOfFameEntry>& candidates,
                     const std::vector<double>& rerun_fitness, const GenerationTrials& rerun);

}  // namespace snakebot
