#include "master/primitives.hpp"

#include "common/genome/genome_rules.hpp"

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
  return symbol_allowed(s, role, sensing);
}

std::string violation(const Genome& g, Sensing sensing, const TreeLimits& limits) {
  // One grammar for the whole project: the reader's (common/genome/genome_rules.hpp).
  return check_genome(g, GenomeRules{sensing, limits}).value_or("");
}

}  // namespace snakebot
