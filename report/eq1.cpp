#include "report/eq1.hpp"

#include <cmath>
#include <numbers>
#include <vector>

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
  double id_sign = 1.0;    // sign of the segment_id term
  double time_sign = 1.0;  // sign of the time term
  double constant = 0.0;
  bool ok = true;
};

// Adds the subtree at `i` to the sum with sign `sign`; anything but ±ID, ±time and constants
// spoils it.
void collect_sum(const Tree& t, std::size_t i, double sign, SumTerms& terms) {
  if (!terms.ok) return;
  if (const auto c = constant_value(t, i)) {
    terms.constant += sign * *c;
    return;
  }
  const Symbol s = t.nodes[i].symbol;
  if (s == Symbol::SegmentId) {
    ++terms.segment_ids;
    terms.id_sign = sign;
    return;
  }
  if (s == Symbol::Time) {
    ++terms.times;
    terms.time_sign = sign;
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

// The phase of the wave at `i` — sin or cos of ±(ID + time) + C — as sin(ID + time + phase):
// cos(u) = sin(u + π/2), sin(−u) = sin(u + π), cos(−u) = cos(u). ID − time (the wave running the
// other way) is not the form.
std::optional<double> wave_phase(const Tree& t, std::size_t i) {
  const Symbol s = t.nodes[i].symbol;
  if (s != Symbol::Sin && s != Symbol::Cos) return std::nullopt;
  SumTerms terms;
  collect_sum(t, i + 1, 1.0, terms);
  if (!terms.ok || terms.segment_ids != 1 || terms.times != 1 || terms.id_sign != terms.time_sign)
    return std::nullopt;
  // The argument is sign · (ID + time) + constant.
  const bool negated = terms.id_sign < 0;
  double phase = negated ? -terms.constant : terms.constant;
  if (s == Symbol::Cos) phase += 0.5 * std::numbers::pi;
  if (s == Symbol::Sin && negated) phase += std::numbers::pi;
  return phase;
}

std::optional<Eq1Match> match_at(const Tree& t, std::size_t i) {
  // A bare wave is the form with C1 = 1.
  if (const auto phase = wave_phase(t, i)) return Eq1Match{i, 1.0, *phase};
  if (t.nodes[i].symbol != Symbol::Mul) return std::nullopt;
  const auto [l, r] = children(t, i);
  for (const auto& [factor, sine] : {std::pair(l, r), std::pair(r, l)}) {
    const auto c1 = constant_value(t, factor);
    if (!c1) continue;
    if (const auto phase = wave_phase(t, sine)) return Eq1Match{i, *c1, *phase};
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
  if (!tree.well_formed() || tree.size() == 0) return std::nullopt;
  // In prefix order a parent comes before its children: mark the terms of the output as we go.
  std::vector<char> term(tree.size(), 0);
  term[0] = 1;
  std::optional<Eq1Match> nested;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const Symbol s = tree.nodes[i].symbol;
    if (term[i] && (s == Symbol::Add || s == Symbol::Sub)) {
      const auto [l, r] = children(tree, i);
      term[l] = term[r] = 1;
    }
    std::optional<Eq1Match> m = match_at(tree, i);
    if (!m) continue;
    if (term[i]) return m;
    if (!nested) {
      m->placement = Eq1Placement::Nested;
      nested = m;
    }
  }
  return nested;
}

}  // namespace snakebot::report
