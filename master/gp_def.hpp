// The parameters of the genetic programming: population, selection, variation, limits, seeding.
// Defaults are the paper's Table 1 where it gives a value; the others are documented choices.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/base/config_reader.hpp"
#include "common/genome/genome.hpp"

namespace snakebot {

// How GT seeding assigns a seed of the pool to each of the non-elite individuals it builds.
enum class SeedAssignment : std::uint8_t {
  RoundRobin,  // individual k (counted after the copied seeds) uses seed k mod pool size
  Random,      // each individual draws its seed uniformly from its own stream
};

// How GT's control gene C joins the seed A and the transposon B (master/seeding.hpp).
enum class GtConstruction : std::uint8_t {
  Preserving,  // f(A, LRF * g(R, B)): exactly A wherever the LRF reads 0 (the default)
  Literal,     // f(A, g(R, B)): Figure 1 read literally; B can override A everywhere
};

struct GpDef {
  // Individuals per generation (Table 1: 200).
  std::size_t population_size = 200;
  // Individuals drawn per tournament, with replacement (Table 1: binary, 2).
  std::size_t tournament_size = 2;
  // Best individuals copied unchanged into the next generation (Table 1: 4).
  std::size_t elitism = 4;

  // Table 1's "selection ratio 0.1, reproduction ratio 0.9", read as Koza's reproduction and
  // crossover fractions: each non-elite offspring is, with probability `selection_ratio`, a copy of
  // one tournament winner, and with probability `reproduction_ratio`, the crossover child of two
  // tournament winners. Both are probabilities in [0, 1]; they must sum to 1.
  double selection_ratio = 0.1;
  double reproduction_ratio = 0.9;
  // Probability that an offspring (copy or crossover child) is then mutated once (Table 1: 1%).
  double mutation_rate = 0.01;

  // Ramped half-and-half initialisation: tree depths ramp over [init_min_depth, init_max_depth]
  // (levels, a single terminal = 1), half of each depth built by "full", half by "grow".
  int init_min_depth = 2;
  int init_max_depth = 6;
  // Maximum depth (levels) of the random subtree grown by subtree mutation.
  int mutation_max_depth = 4;
  // Probability that a crossover or mutation point is a function node rather than a terminal
  // (Koza's 90/10 rule; when a tree is a single terminal, the terminal is taken).
  double function_point_bias = 0.9;
  // Range of the ephemeral random constant, drawn uniformly at creation (paper: [0, 2]).
  double constant_min = 0.0;
  double constant_max = 2.0;

  // Limits on every tree where sensing is on (canonical GP, stage 2 of seeding and GT): checked on
  // the output of every operator and of GT seeding. They leave room for C(A, B).
  TreeLimits limits{.max_depth = 24, .max_size = 600};
  // Tighter limits for the sensorless stage 1, chosen so that C(A, B) of any stage-1 genome fits in
  // `limits` (read_gp_def checks it with gt_tree_bound()).
  TreeLimits sensorless_limits{.max_depth = 17, .max_size = 250};
  // Attempts an operator makes to produce an offspring within the limits before it gives up and
  // returns the (first) parent unchanged; the give-ups are counted in BreedingStats.
  int max_attempts = 8;

  // Seeding: how many of the best stage-1 genomes form the pool copied into stage 2 (paper: 6).
  std::size_t pool_size = 6;
  // How GT's control gene joins A and B; see GtConstruction and seeding.hpp.
  GtConstruction gt_construction = GtConstruction::Preserving;
  // Depth (levels) of the random subtree R of GT's control gene (f(A, LRF * g(R, B)) or
  // f(A, g(R, B))); 0 leaves R and g out. See seeding.hpp.
  int gt_control_depth = 2;
  // Which pool seed each GT-built individual is made from.
  SeedAssignment gt_seed_assignment = SeedAssignment::RoundRobin;
};

// The limits that apply to trees evolved with this sensing (stage 1 is the sensorless stage).
inline const TreeLimits& limits_for(const GpDef& def, Sensing sensing) {
  return sensing == Sensing::On ? def.limits : def.sensorless_limits;
}

// The largest depth and size a GT tree C(A, B) of `construction` can have when its seed tree
// respects `seed` and the control gene's random subtree has at most `control_depth` levels.
TreeLimits gt_tree_bound(const TreeLimits& seed, int control_depth, GtConstruction construction);

// Reads the [gp] table (every key optional, defaults above), checks ranges and consistency, and
// calls finish() so that an unknown key is an error. Errors are InputErrors naming file, line, key.
GpDef read_gp_def(TableReader& gp_table);

std::string_view gt_construction_name(GtConstruction c);  // "preserving", "literal"

}  // namespace snakebot
