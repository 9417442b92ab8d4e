#include "report/eq1.hpp"

#include <cmath>
#include <numbers>

namespace snakebot::report {

namespace {

// The two children of the binary node at `i`.
std::pair<std::size_t, std::size_t> children(const Tree& t, std::size_t i) {
  const std::size_t left = i + 1;
  return {left, t.subtree_end(left)};
}

struct SumTerms {
  int segment_ids = 0;
  int times = 0;
  double constant = 0.0;
  bool ok = true;
};

// Adds the subtree at `i` to the sum with sign `sign`; anything but +ID, +time and constants
// spoils it.
void collect_sum(const Tree& t, std::size_t i, double sign, SumTerms& terms) {
  if (!terms.ok) return;
  if (const auto c = constant_value(t, i)) {
    terms.constant += sign * *c;
    return;
  }
  const Symbol s = t.nodes[i].symbol;
  if (s == Symbol::SegmentId || s == Symbol::Time) {
    if (sign < 0) terms.ok = false;
    (s == Symbol::SegmentId ? terms.segment_ids : terms.times)++;
    return;
  }
  if (s == Symbol::Add || s == Symbol::Sub) {
    const auto [l, r] = children(t, i);
    collect_sum(t, l, sign, terms);
    collect_sum(t, r, s == Symbol::Add ? sign : -sign, terms);
    return;
  }
  terms.ok = false;
}

std::optional<Eq1Match> match_at(const Tree& t, std::size_t i) {
  // A bare sine is the form with C1 = 1.
  if (t.nodes[i].symbol == Symbol::Sin) {
    SumTerms terms;
    collect_sum(t, i + 1, 1.0, terms);
    if (terms.ok && terms.segment_ids == 1 && terms.times == 1)
      return Eq1Match{i, 1.0, terms.constant};
    return std::nullopt;
  }
  if (t.nodes[i].symbol != Symbol::Mul) return std::nullopt;
  const auto [l, r] = children(t, i);
  for (const auto& [factor, sine] : {std::pair(l, r), std::pair(r, l)}) {
    const auto c1 = constant_value(t, factor);
    if (!c1 || t.nodes[sine].symbol != Symbol::Sin) continue;
    SumTerms terms;
    collect_sum(t, sine + 1, 1.0, terms);
    if (terms.ok && terms.segment_ids == 1 && terms.times == 1)
      return Eq1Match{i, *c1, terms.constant};
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> constant_value(const Tree& t, std::size_t i) {
  const Node& n = t.nodes[i];
  switch (n.symbol) {
    case Symbol::Constant:
      return n.value;
    case Symbol::Pi:
      return std::numbers::pi;
    case Symbol::Sin:
    case Symbol::Cos: {
      const auto a = constant_value(t, i + 1);
      if (!a) return std::nullopt;
      return n.symbol == Symbol::Sin ? std::sin(*a) : std::cos(*a);
    }
    case Symbol::Add:
    case Symbol::Sub:
    case Symbol::Mul:
    case Symbol::Div: {
      const auto [l, r] = children(t, i);
      const auto a = constant_value(t, l);
      const auto b = constant_value(t, r);
      if (!a || !b) return std::nullopt;
      if (n.symbol == Symbol::Add) return *a + *b;
      if (n.symbol == Symbol::Sub) return *a - *b;
      if (n.symbol == Symbol::Mul) return *a * *b;
      // Protected division, as the tree evaluator does it.
      return std::abs(*b) < kDivisionGuard ? 1.0 : *a / *b;
    }
    default:
      return std::nullopt;
  }
}

std::optional<Eq1Match> find_eq1(const Tree& tree) {
  if (!tree.well_formed()) return std::nullopt;
  for (std::size_t i = 0; i < tree.size(); ++i)
    if (const auto m = match_at(tree, i)) return m;
  return std::nullopt;
}

}  // namespace snakebot::report
