// The initial population of a stage, by one of the paper's three approaches ("Experimental
// Cases"): canonical (all random), typical seeding (Figure 1, Stage 2a) and genetic transposition
// (Figure 1, Stage 2b). Every individual comes from its own stream, derived from
// (run seed, stage, generation 0, index), so the population does not depend on any order.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "common/base/name_table.hpp"
#include "common/base/random.hpp"
#include "common/genome/genome.hpp"
#include "common/genome/stage.hpp"
#include "master/gp_def.hpp"

namespace snakebot {

enum class Approach : std::uint8_t {
  Canonical,  // one stage from a random population
  Seeding,    // stage 2 starts from the pool copied in unchanged plus random individuals
  Gt,         // stage 2 starts from the pool copied in plus C(A, B) individuals built from it
};

inline constexpr NameTable<Approach, 3> kApproachNames = {
    {{"canonical", Approach::Canonical}, {"seeding", Approach::Seeding}, {"gt", Approach::Gt}}};

std::string_view approach_name(Approach a);  // "canonical", "seeding", "gt"
std::optional<Approach> approach_from_name(std::string_view name);

// Indices of the `count` fittest *distinct* genomes (by genome key of their XML), best first
// (ties to the lower index; of identical genomes the first): fewer when the population holds
// fewer distinct genomes.
std::vector<std::size_t> best_distinct_indices(const std::vector<Genome>& population,
                                               const std::vector<double>& fitness,
                                               std::size_t count);

// The genomes at best_distinct_indices(): the pool a stage hands on.
std::vector<Genome> best_genomes(const std::vector<Genome>& population,
                                 const std::vector<double>& fitness, std::size_t count);

// The first `count` distinct genomes of `genomes`, in order (a pool file's, best first).
std::vector<Genome> first_distinct(const std::vector<Genome>& genomes, std::size_t count);

// GT's C(A, B) for one tree of a seed: A is `seed` intact, B = mutate_every_node(seed) drawn from
// the role's sets for `sensing` (so LRF can appear), g a uniform binary function (+ - * /) and R a
// random "grow" tree of at most GpDef::gt_control_depth levels from the same sets. The control
// gene C, by GpDef::gt_construction:
//   Preserving  f(A, LRF * g(R, B)), f uniform in {+, -}: where the segment's LRF reads 0 (no
//               sensor active or nothing in range) the tree's value is A's, so the individual
//               keeps its seed's gait until it senses something. Needs Sensing::On.
//               Prefix order: [f] [A ...] [mul] [lrf] [g] [R ...] [B ...].
//   Literal     f(A, g(R, B)), f uniform in {+ - * /}: Figure 1 read literally.
//               Prefix order: [f] [A ...] [g] [R ...] [B ...].
// With gt_control_depth = 0, g and R are left out (f(A, LRF * B), f(A, B)). A starts at index 1.
// Throws InputError if the result breaks limits_for(def, sensing) (the seed is too large).
Tree gt_tree(const Tree& seed, TreeRole role, Sensing sensing, const GpDef& def, Rng& rng);

// A GT individual: both trees by gt_tree(), a random LRF chromosome.
Genome gt_genome(const Genome& seed, Sensing sensing, const GpDef& def, Rng& rng);

// The initial population (GpDef::population_size individuals) of a stage:
// - Canonical: every individual random (ramped half-and-half, initial_individual()).
// - Seeding: the first min(pool_size, pool.size()) genomes of `pool` (best first) copied unchanged
//   at indices 0.., the rest random as in Canonical.
// - Gt: the same copies at indices 0..k-1; every other individual i is gt_genome() of one seed,
//   chosen by GpDef::gt_seed_assignment (round robin: seed (i - k) mod k), from the stream
//   derive_rng(run_seed, stage_number(stage), 0, i, Seeding).
// `pool` is ignored by Canonical; Seeding and Gt need a non-empty pool (else InputError).
std::vector<Genome> initial_population(Approach approach, const std::vector<Genome>& pool,
                                       const GpDef& def, Sensing sensing, std::uint64_t run_seed,
                                       Stage stage);

}  // namespace snakebot
