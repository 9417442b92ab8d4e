// The grammar every genome obeys, checked on reading (common/genome/genome_xml.hpp) and on every
// operator's output: complete prefix trees, known symbols, typing (ADF only in the vertical tree,
// LRF only where sensing is on), finite constants, depth and size limits.
#pragma once

#include <optional>
#include <string>

#include "common/genome/genome.hpp"

namespace snakebot {

// What a genome may contain: whether the LRF terminal is allowed, and the structural limits.
struct GenomeRules {
  Sensing sensing = Sensing::On;
  TreeLimits limits{};
};

// Whether symbol `s` may appear in the tree of role `role` under `sensing`.
bool symbol_allowed(Symbol s, TreeRole role, Sensing sensing);

// The first violation of the rules in one tree, as a sentence naming the tree and the node index
// (prefix order), or nullopt if the tree is valid.
std::optional<std::string> check_tree(const Tree& tree, TreeRole role, const GenomeRules& rules);

// The first violation of the rules in a genome (both trees; the 8-bit alleles are valid by type),
// or nullopt if the genome is valid.
std::optional<std::string> check_genome(const Genome& genome, const GenomeRules& rules);

// The tree's role as a word ("horizontal", "vertical"): the XML element name of the tree.
const char* role_name(TreeRole role);

}  // namespace snakebot
