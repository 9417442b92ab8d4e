// Variation operators: crossover and mutation on whole genomes, and the 100% mutation GT applies
// to its transposon. Each takes the Rng explicitly and keeps every output within the limits of
// its sensing (limits_for()): an attempt that breaks them is retried with new points, up to
// GpDef::max_attempts times, after which the operator returns the parent unchanged and says so.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/base/random.hpp"
#include "common/genome/genome.hpp"
#include "master/gp_def.hpp"

namespace snakebot {

// The three components of a genome (the paper's crossover point is chosen among them).
enum class Component : std::uint8_t { Lrf, Horizontal, Vertical };

// What an operator produced.
struct VariationResult {
  Genome child;
  Component component = Component::Lrf;  // where it acted
  int rejected_attempts = 0;             // attempts whose result broke the limits
  bool gave_up = false;                  // all attempts broke them: `child` is the parent
};

// The component an operator acts on: uniform over the three where sensing is on; where it is off
// the LRF chromosome is not expressed, so only the two trees are chosen.
Component pick_component(Sensing sensing, Rng& rng);

// A crossover or mutation point of the tree: with probability `function_bias` a uniformly chosen
// function node, otherwise a uniformly chosen terminal (a tree without functions gives a terminal).
std::size_t pick_point(const Tree& t, double function_bias, Rng& rng);

// `t` with the subtree rooted at `at` replaced by nodes [first, last) (one complete subtree).
Tree replace_subtree(const Tree& t, std::size_t at, const Node* first, const Node* last);

bool within(const Tree& t, const TreeLimits& limits);

// One child of parents `a` and `b`, equal to `a` except at one point of the component chosen by
// pick_component: in the chromosome, one-point crossover (alleles before a cut point in 1..2 from
// `a`, the rest from `b`); in a tree, the subtree at a point of `a`'s tree replaced by the subtree
// at a point of `b`'s tree of the same role (so ADF stays in vertical trees).
VariationResult crossover(const Genome& a, const Genome& b, Sensing sensing, const GpDef& def,
                          Rng& rng);

// The parent with one change in the component chosen by pick_component: one allele set to a new
// uniformly random value different from the old one, or the subtree at a point of one tree replaced
// by a random "grow" subtree of at most GpDef::mutation_max_depth levels.
VariationResult mutate(const Genome& parent, Sensing sensing, const GpDef& def, Rng& rng);

// 100% mutation: the same shape with every node replaced by a random node of the same arity and a
// different symbol, drawn from the role's sets for `sensing` (a function by another function of its
// arity; a terminal by another terminal; a new constant gets a random value).
Tree mutate_every_node(const Tree& t, TreeRole role, Sensing sensing, const GpDef& def, Rng& rng);

}  // namespace snakebot
