#include "common/genome/genome_rules.hpp"

#include <cmath>

namespace snakebot {

const char* role_name(TreeRole role) {
  return role == TreeRole::Horizontal ? "horizontal" : "vertical";
}

bool symbol_allowed(Symbol s, TreeRole role, Sensing sensing) {
  if (static_cast<std::size_t>(s) >= kSymbolCount) return false;
  if (s == Symbol::Adf) return role == TreeRole::Vertical;
  if (s == Symbol::Lrf) return sensing == Sensing::On;
  return true;
}

std::optional<std::string> check_tree(const Tree& tree, TreeRole role, const GenomeRules& rules) {
  const std::string where = std::string(role_name(role)) + " tree";
  if (tree.nodes.empty()) return where + " is empty";
  // Symbols first: arity() and symbol_name() are only meaningful for known symbols.
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Node& n = tree.nodes[i];
    const std::string at = where + ", node " + std::to_string(i);
    if (static_cast<std::size_t>(n.symbol) >= kSymbolCount)
      return at + ": unknown symbol code " + std::to_string(static_cast<int>(n.symbol));
    const std::string name(symbol_name(n.symbol));
    if (n.symbol == Symbol::Adf && role != TreeRole::Vertical)
      return at + ": <adf> is allowed only in the vertical tree";
    if (n.symbol == Symbol::Lrf && rules.sensing != Sensing::On)
      return at + ": <lrf> terminal is not allowed when sensing is off (stage 1)";
    if (n.symbol == Symbol::Constant && !std::isfinite(n.value))
      return at + ": constant is not finite";
    if (n.symbol != Symbol::Constant && n.value != 0.0)
      return at + ": <" + name + "> carries a value (only constants do)";
  }
  if (!tree.well_formed())
    return where + " is not one complete prefix tree (arities do not add up)";
  if (tree.size() > rules.limits.max_size)
    return where + " has " + std::to_string(tree.size()) + " nodes, more than the limit of " +
           std::to_string(rules.limits.max_size);
  if (tree.depth() > rules.limits.max_depth)
    return where + " is " + std::to_string(tree.depth()) + " levels deep, more than the limit of " +
           std::to_string(rules.limits.max_depth);
  return std::nullopt;
}

std::optional<std::string> check_genome(const Genome& genome, const GenomeRules& rules) {
  if (auto e = check_tree(genome.horizontal, TreeRole::Horizontal, rules)) return e;
  return check_tree(genome.vertical, TreeRole::Vertical, rules);
}

}  // namespace snakebot
