// Random genomes: trees by Koza's "full" and "grow" methods, ramped half-and-half over a depth
// range, random LRF chromosomes. Every function draws only from the Rng it is given.
#pragma once

#include <cstddef>

#include "common/base/random.hpp"
#include "common/genome/genome.hpp"
#include "common/genome/stage.hpp"
#include "master/gp_def.hpp"

namespace snakebot {

enum class InitMethod : std::uint8_t {
  Full,  // every branch reaches the requested depth: functions above it, terminals at it
  Grow,  // every node below the requested depth is drawn from functions and terminals alike
};

// A random terminal node of the role's terminal set (a constant gets a value in the def's range).
Node random_terminal(TreeRole role, Sensing sensing, const GpDef& def, Rng& rng);
// A random function node of the given arity (1 or 2).
Node random_function(int arity, Rng& rng);

// Appends to `out` a random tree of at most `depth` levels (exactly `depth` with Full). With
// `function_root`, a depth >= 2 tree never is a lone terminal (used for whole initial trees).
void append_random_tree(std::vector<Node>& out, TreeRole role, Sensing sensing, int depth,
                        InitMethod method, bool function_root, const GpDef& def, Rng& rng);
Tree random_tree(TreeRole role, Sensing sensing, int depth, InitMethod method, const GpDef& def,
                 Rng& rng);

// Three uniformly random 8-bit alleles.
LrfChromosome random_lrf(Rng& rng);

// The (depth, method) of ramped half-and-half for the individual at `index`: depths cycle over
// [init_min_depth, init_max_depth], and each depth alternates full and grow, so a population of
// any size covers the ramp evenly.
struct RampSlot {
  int depth;
  InitMethod method;
};
RampSlot ramp_slot(const GpDef& def, std::size_t index);

// A random genome: random LRF chromosome, both trees built with the given depth and method.
Genome random_genome(Sensing sensing, RampSlot slot, const GpDef& def, Rng& rng);

// The random individual at `index` of an initial population, from its own stream
// derive_rng(run_seed, stage_number(stage), 0, index, Initialisation), so it is independent of the
// others.
Genome initial_individual(const GpDef& def, Sensing sensing, std::uint64_t run_seed, Stage stage,
                          std::size_t index);

}  // namespace snakebot
