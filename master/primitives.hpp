// The GP language of each tree: its function set and its terminal set, which depend on the tree's
// role (ADF only in the vertical tree) and on whether sensing is on (LRF only then).
#pragma once

#include <span>
#include <string>

#include "common/genome/genome.hpp"

namespace snakebot {

// +, -, *, protected /, sin, cos: the same for both trees and both stages.
std::span<const Symbol> function_set();
// Functions of the given arity (1 or 2).
std::span<const Symbol> functions_of_arity(int n);
// time, segment_ID, pi, the random constant; ADF in the vertical tree; LRF where sensing is on.
std::span<const Symbol> terminal_set(TreeRole role, Sensing sensing);

// Whether `s` may appear in a tree of this role with this sensing.
bool allowed(Symbol s, TreeRole role, Sensing sensing);

// Why the genome breaks the typing rules or the limits ("" if it respects them): a malformed
// tree, a symbol not allowed in its tree, a non-finite constant, a tree too deep or too large.
// The same check as the XML reader's, check_genome() in common/genome/genome_rules.hpp.
std::string violation(const Genome& g, Sensing sensing, const TreeLimits& limits);

}  // namespace snakebot
