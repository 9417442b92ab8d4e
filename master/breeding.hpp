// One generation of breeding: elitism, tournament selection, crossover or copy by the configured
// ratios, mutation, limits. Each offspring slot draws from its own streams derived from
// (run seed, stage, generation, slot), so the new population depends only on the old population,
// its fitness and these coordinates, never on the order in which fitness arrived.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/genome/stage.hpp"
#include "master/gp_def.hpp"

namespace snakebot {

// Counts over one or more calls of next_generation (they accumulate; reset by assigning {}).
struct BreedingStats {
  std::size_t elites = 0;              // individuals copied as elites
  std::size_t crossovers = 0;          // offspring made by crossover
  std::size_t copies = 0;              // offspring made by copying a tournament winner
  std::size_t mutations = 0;           // offspring then mutated
  std::size_t rejected_attempts = 0;   // operator attempts whose result broke the limits
  std::size_t crossover_give_ups = 0;  // crossovers that returned the first parent unchanged
  std::size_t mutation_give_ups = 0;   // mutations that left the offspring unchanged
  BreedingStats& operator+=(const BreedingStats& o);
};

// The offspring of slot `slot` (>= GpDef::elitism) of the next generation: tournament winner(s)
// from derive_rng(run_seed, stage_number(stage), generation, slot, Selection), crossover or copy
// and then mutation from derive_rng(..., Variation). A non-finite fitness ranks below every finite
// one.
Genome breed_offspring(const std::vector<Genome>& pop, const std::vector<double>& fitness,
                       const GpDef& def, Sensing sensing, std::uint64_t run_seed, Stage stage,
                       std::uint32_t generation, std::size_t slot, BreedingStats* stats = nullptr);

// The next generation, GpDef::population_size individuals: the GpDef::elitism fittest of `pop`
// unchanged at slots 0.. (best first), then breed_offspring() for every other slot. Fitness is
// maximised. InternalError if `pop` is empty or sizes differ.
std::vector<Genome> next_generation(const std::vector<Genome>& pop,
                                    const std::vector<double>& fitness, const GpDef& def,
                                    Sensing sensing, std::uint64_t run_seed, Stage stage,
                                    std::uint32_t generation, BreedingStats* stats = nullptr);

}  // namespace snakebot
