#include "master/primitives.hpp"

#include <array>
#include <cmath>

namespace snakebot {

namespace {
constexpr std::array kFunctions = {Symbol::Add, Symbol::Sub, Symbol::Mul,
                                   Symbol::Div, Symbol::Sin, Symbol::Cos};
constexpr std::array kBinary = {Symbol::Add, Symbol::Sub, Symbol::Mul, Symbol::Div};
constexpr std::array kUnary = {Symbol::Sin, Symbol::Cos};

// The four terminal sets, the optional terminals last so each set is a prefix-free list.
constexpr std::array kHorizontalOff = {Symbol::Time, Symbol::SegmentId, Symbol::Pi,
                                       Symbol::Constant};
constexpr std::array kHorizontalOn = {Symbol::Time, Symbol::SegmentId, Symbol::Pi, Symbol::Constant,
                                      Symbol::Lrf};
constexpr std::array kVerticalOff = {Symbol::Time, Symbol::SegmentId, Symbol::Pi, Symbol::Constant,
                                     Symbol::Adf};
constexpr std::array kVerticalOn = {Symbol::Time,     Symbol::SegmentId, Symbol::Pi,
                                    Symbol::Constant, Symbol::Adf,       Symbol::Lrf};
}  // namespace

std::span<const Symbol> function_set() {
  return kFunctions;
}

std::span<const Symbol> functions_of_arity(int n) {
  if (n == 1) return kUnary;
  return kBinary;
}

std::span<const Symbol> terminal_set(TreeRole role, Sensing sensing) {
  if (role == TreeRole::Horizontal)
    return sensing == Sensing::On ? std::span<const Symbol>(kHorizontalOn) : kHorizontalOff;
  return sensing == Sensing::On ? std::span<const Symbol>(kVerticalOn) : kVerticalOff;
}

bool allowed(Symbol s, TreeRole role, Sensing sensing) {
  if (s == Symbol::Adf) return role == TreeRole::Vertical;
  if (s == Symbol::Lrf) return sensing == Sensing::On;
  return static_cast<std::size_t>(s) < kSymbolCount;
}

std::string_view role_name(TreeRole role) {
  return role == TreeRole::Horizontal ? "horizontal" : "vertical";
}

std::string violation(const Genome& g, Sensing sensing, const TreeLimits& limits) {
  for (const TreeRole role : {TreeRole::Horizontal, TreeRole::Vertical}) {
    const Tree& t = g.tree(role);
    const std::string where = std::string(role_name(role)) + " tree: ";
    if (!t.well_formed()) return where + "not one complete prefix tree";
    for (const Node& n : t.nodes) {
      if (!allowed(n.symbol, role, sensing))
        return where + std::string(symbol_name(n.symbol)) + " is not allowed here";
      if (n.symbol == Symbol::Constant && !std::isfinite(n.value))
        return where + "non-finite constant";
    }
    if (t.size() > limits.max_size)
      return where + std::to_string(t.size()) + " nodes exceed the limit of " +
             std::to_string(limits.max_size);
    if (t.depth() > limits.max_depth)
      return where + "depth " + std::to_string(t.depth()) + " exceeds the limit of " +
             std::to_string(limits.max_depth);
  }
  return "";
}

}  // namespace snakebot
