#include "master/seeding.hpp"

#include "common/genome/genome_rules.hpp"

#include <algorithm>
#include <set>
#include <string>

#include "common/base/errors.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "master/initialisation.hpp"
#include "master/primitives.hpp"
#include "master/selection.hpp"
#include "master/variation.hpp"

namespace snakebot {

std::string_view approach_name(Approach a) {
  return name_of(kApproachNames, a);
}

std::optional<Approach> approach_from_name(std::string_view name) {
  return from_name(kApproachNames, name);
}

std::vector<std::size_t> best_distinct_indices(const std::vector<Genome>& population,
                                               const std::vector<double>& fitness,
                                               std::size_t count) {
  std::vector<std::size_t> out;
  std::set<GenomeKey> seen;
  for (std::size_t i : elite_indices(fitness, fitness.size())) {
    if (out.size() == count) break;
    if (seen.insert(genome_key(genome_to_xml(population[i]))).second) out.push_back(i);
  }
  return out;
}

std::vector<Genome> best_genomes(const std::vector<Genome>& population,
                                 const std::vector<double>& fitness, std::size_t count) {
  std::vector<Genome> out;
  for (std::size_t i : best_distinct_indices(population, fitness, count))
    out.push_back(population[i]);
  return out;
}

std::vector<Genome> first_distinct(const std::vector<Genome>& genomes, std::size_t count) {
  std::vector<Genome> out;
  std::set<GenomeKey> seen;
  for (const Genome& g : genomes) {
    if (out.size() == count) break;
    if (seen.insert(genome_key(genome_to_xml(g))).second) out.push_back(g);
  }
  return out;
}

namespace {

// + or -, uniformly: the functions f for which f(A, 0) == A.
Node random_additive_function(Rng& rng) {
  return Node{uniform_index(rng, 2) == 0 ? Symbol::Add : Symbol::Sub, 0.0};
}

}  // namespace

Tree gt_tree(const Tree& seed, TreeRole role, Sensing sensing, const GpDef& def, Rng& rng) {
  const bool preserving = def.gt_construction == GtConstruction::Preserving;
  if (preserving && sensing != Sensing::On)
    throw InputError(
        "GT seeding: the preserving construction gates the transposon by the LRF, "
        "so it needs sensing on (GT seeds the corridor stage)");
  Tree out;
  // f: the control gene's root. Preserving draws it from {+, -} so that f(A, 0) is A itself;
  // Literal from all four binary functions, as Figure 1 draws no distinction.
  out.nodes.push_back(preserving ? random_additive_function(rng) : random_function(2, rng));
  out.nodes.insert(out.nodes.end(), seed.nodes.begin(), seed.nodes.end());  // A, intact
  if (preserving) {
    // The gate: the transposon acts in proportion to the segment's LRF reading, so where no
    // sensor sees anything the individual moves exactly as its seed.
    out.nodes.push_back({Symbol::Mul, 0.0});
    out.nodes.push_back({Symbol::Lrf, 0.0});
  }
  if (def.gt_control_depth > 0) {
    out.nodes.push_back(random_function(2, rng));  // g
    append_random_tree(out.nodes, role, sensing, def.gt_control_depth, InitMethod::Grow, false, def,
                       rng);  // R
  }
  const Tree b = mutate_every_node(seed, role, sensing, def, rng);
  out.nodes.insert(out.nodes.end(), b.nodes.begin(), b.nodes.end());  // B, the transposon
  const TreeLimits& limits = limits_for(def, sensing);
  if (!within(out, limits))
    throw InputError(
        "GT seeding: seed too large for GT: its " + std::string(role_name(role)) + " tree of " +
        std::to_string(seed.size()) + " nodes and depth " + std::to_string(seed.depth()) +
        " gives C(A, B) of " + std::to_string(out.size()) + " nodes and depth " +
        std::to_string(out.depth()) + ", beyond gp.max_size = " + std::to_string(limits.max_size) +
        " / gp.max_depth = " + std::to_string(limits.max_depth) +
        "; seeds must respect gp.sensorless_max_size / gp.sensorless_max_depth");
  return out;
}

Genome gt_genome(const Genome& seed, Sensing sensing, const GpDef& def, Rng& rng) {
  Genome g;
  g.lrf = random_lrf(rng);
  g.horizontal = gt_tree(seed.horizontal, TreeRole::Horizontal, sensing, def, rng);
  g.vertical = gt_tree(seed.vertical, TreeRole::Vertical, sensing, def, rng);
  return g;
}

std::vector<Genome> initial_population(Approach approach, const std::vector<Genome>& pool,
                                       const GpDef& def, Sensing sensing, std::uint64_t run_seed,
                                       Stage stage) {
  std::vector<Genome> pop;
  pop.reserve(def.population_size);
  std::size_t copies = 0;
  if (approach != Approach::Canonical) {
    if (pool.empty())
      throw InputError("approach \"" + std::string(approach_name(approach)) +
                       "\" needs a seed pool, and the pool is empty");
    copies = std::min({def.pool_size, pool.size(), def.population_size});
    pop.assign(pool.begin(), pool.begin() + static_cast<long>(copies));
  }
  for (std::size_t i = copies; i < def.population_size; ++i) {
    if (approach != Approach::Gt) {
      pop.push_back(initial_individual(def, sensing, run_seed, stage, i));
      continue;
    }
    Rng rng = derive_rng(run_seed, stage_number(stage), 0, i, StreamPurpose::Seeding);
    const std::size_t s = def.gt_seed_assignment == SeedAssignment::RoundRobin
                              ? (i - copies) % copies
                              : uniform_index(rng, copies);
    pop.push_back(gt_genome(pool[s], sensing, def, rng));
  }
  return pop;
}

}  // namespace snakebot
