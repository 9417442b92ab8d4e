#include "master/breeding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/base/errors.hpp"
#include "common/base/random.hpp"
#include "master/selection.hpp"
#include "master/variation.hpp"

namespace snakebot {

namespace {
// Tournaments compare with >, which a NaN would break: rank non-finite values lowest.
std::vector<double> rankable(const std::vector<double>& fitness) {
  std::vector<double> f = fitness;
  for (double& v : f)
    if (!std::isfinite(v)) v = std::numeric_limits<double>::lowest();
  return f;
}

void check_sizes(const std::vector<Genome>& pop, const std::vector<double>& fitness) {
  if (pop.empty()) throw InternalError("breeding: empty population");
  if (pop.size() != fitness.size())
    throw InternalError("breeding: " + std::to_string(pop.size()) + " genomes but " +
                        std::to_string(fitness.size()) + " fitness values");
}

Genome breed(const std::vector<Genome>& pop, const std::vector<double>& f, const GpDef& def,
             Sensing sensing, std::uint64_t run_seed, Stage stage, std::uint32_t generation,
             std::size_t slot, BreedingStats& stats) {
  Rng select =
      derive_rng(run_seed, stage_number(stage), generation, slot, StreamPurpose::Selection);
  Rng vary = derive_rng(run_seed, stage_number(stage), generation, slot, StreamPurpose::Variation);
  Genome child;
  if (bernoulli(vary, def.reproduction_ratio)) {
    const Genome& a = pop[tournament(f, def.tournament_size, select)];
    const Genome& b = pop[tournament(f, def.tournament_size, select)];
    VariationResult r = crossover(a, b, sensing, def, vary);
    ++stats.crossovers;
    stats.rejected_attempts += static_cast<std::size_t>(r.rejected_attempts);
    stats.crossover_give_ups += r.gave_up ? 1 : 0;
    child = std::move(r.child);
  } else {
    child = pop[tournament(f, def.tournament_size, select)];
    ++stats.copies;
  }
  if (bernoulli(vary, def.mutation_rate)) {
    VariationResult r = mutate(child, sensing, def, vary);
    ++stats.mutations;
    stats.rejected_attempts += static_cast<std::size_t>(r.rejected_attempts);
    stats.mutation_give_ups += r.gave_up ? 1 : 0;
    child = std::move(r.child);
  }
  return child;
}
}  // namespace

BreedingStats& BreedingStats::operator+=(const BreedingStats& o) {
  elites += o.elites;
  crossovers += o.crossovers;
  copies += o.copies;
  mutations += o.mutations;
  rejected_attempts += o.rejected_attempts;
  crossover_give_ups += o.crossover_give_ups;
  mutation_give_ups += o.mutation_give_ups;
  return *this;
}

Genome breed_offspring(const std::vector<Genome>& pop, const std::vector<double>& fitness,
                       const GpDef& def, Sensing sensing, std::uint64_t run_seed, Stage stage,
                       std::uint32_t generation, std::size_t slot, BreedingStats* stats) {
  check_sizes(pop, fitness);
  BreedingStats local;
  Genome child = breed(pop, rankable(fitness), def, sensing, run_seed, stage, generation, slot,
                       stats != nullptr ? *stats : local);
  return child;
}

std::vector<Genome> next_generation(const std::vector<Genome>& pop,
                                    const std::vector<double>& fitness, const GpDef& def,
                                    Sensing sensing, std::uint64_t run_seed, Stage stage,
                                    std::uint32_t generation, BreedingStats* stats) {
  check_sizes(pop, fitness);
  const std::vector<double> f = rankable(fitness);
  BreedingStats local;
  BreedingStats& s = stats != nullptr ? *stats : local;
  std::vector<Genome> next;
  next.reserve(def.population_size);
  for (std::size_t i : elite_indices(f, std::min(def.elitism, def.population_size))) {
    next.push_back(pop[i]);
    ++s.elites;
  }
  for (std::size_t slot = next.size(); slot < def.population_size; ++slot)
    next.push_back(breed(pop, f, def, sensing, run_seed, stage, generation, slot, s));
  return next;
}

}  // namespace snakebot
