#include "common/genome/genome.hpp"

#include <algorithm>
#include <numbers>

namespace snakebot {

namespace {
constexpr std::array<std::string_view, kSymbolCount> kNames = {
    "add", "sub", "mul", "div", "sin", "cos", "time", "segment_id", "adf", "lrf", "pi", "const"};
}

int arity(Symbol s) {
  switch (s) {
    case Symbol::Add:
    case Symbol::Sub:
    case Symbol::Mul:
    case Symbol::Div:
      return 2;
    case Symbol::Sin:
    case Symbol::Cos:
      return 1;
    default:
      return 0;
  }
}

std::string_view symbol_name(Symbol s) {
  return kNames[static_cast<std::size_t>(s)];
}

std::optional<Symbol> symbol_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<Symbol>(i);
  return std::nullopt;
}

std::size_t Tree::subtree_end(std::size_t root) const {
  // Walk forward counting the children still owed; the subtree ends when none are.
  std::size_t owed = 1;
  std::size_t i = root;
  while (owed > 0 && i < nodes.size()) {
    owed += static_cast<std::size_t>(arity(nodes[i].symbol));
    --owed;
    ++i;
  }
  return i;
}

int Tree::depth() const {
  int max_depth = 0;
  std::vector<int> owed;  // children still owed by each open ancestor
  for (const Node& n : nodes) {
    const int level = static_cast<int>(owed.size()) + 1;
    max_depth = std::max(max_depth, level);
    if (!owed.empty()) --owed.back();
    if (arity(n.symbol) > 0) owed.push_back(arity(n.symbol));
    while (!owed.empty() && owed.back() == 0)
      owed.pop_back();
  }
  return max_depth;
}

int Tree::depth_of(std::size_t index) const {
  std::vector<int> owed;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (i == index) return static_cast<int>(owed.size());
    if (!owed.empty()) --owed.back();
    if (arity(nodes[i].symbol) > 0) owed.push_back(arity(nodes[i].symbol));
    while (!owed.empty() && owed.back() == 0)
      owed.pop_back();
  }
  return -1;
}

bool Tree::well_formed() const {
  // A prefix sequence is one complete tree when the count of owed children reaches zero exactly
  // at its last node and never before.
  if (nodes.empty()) return false;
  std::size_t owed = 1;
  for (const Node& n : nodes) {
    if (owed == 0) return false;
    owed = owed - 1 + static_cast<std::size_t>(arity(n.symbol));
  }
  return owed == 0;
}

bool Tree::contains(Symbol s) const {
  return std::any_of(nodes.begin(), nodes.end(), [s](const Node& n) { return n.symbol == s; });
}

LrfParams decode(const LrfChromosome& c) {
  constexpr double kPi = std::numbers::pi;
  const auto unit = [&](LrfAllele a) { return static_cast<double>(c[a]) / 255.0; };
  LrfParams p{};
  p.orientation_rad = -kPi + 2.0 * kPi * static_cast<double>(c[LrfAllele::Orientation]) / 256.0;
  p.range_cm = kLrfRangeMinCm + (kLrfRangeMaxCm - kLrfRangeMinCm) * unit(LrfAllele::Range);
  p.threshold_rad = -kPi / 4.0 + (kPi / 2.0) * unit(LrfAllele::Threshold);
  return p;
}

}  // namespace snakebot
