#include "common/genome/infix.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "common/genome/genome_xml.hpp"
#include "common/genome/tree_eval.hpp"

namespace snakebot {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- printing ----

// Binding strength of an operator in infix text: sums < products < atoms (terminals, calls).
int precedence(Symbol s) {
  switch (s) {
    case Symbol::Add:
    case Symbol::Sub:
      return 1;
    case Symbol::Mul:
    case Symbol::Div:
      return 2;
    default:
      return 3;
  }
}

const char* operator_text(Symbol s) {
  switch (s) {
    case Symbol::Add:
      return " + ";
    case Symbol::Sub:
      return " - ";
    case Symbol::Mul:
      return " * ";
    default:
      return " / ";
  }
}

struct Printed {
  std::string text;
  std::size_t end;  // one past the printed subtree
};

Printed print(const Tree& t, std::size_t i) {
  const Node& n = t.nodes[i];
  switch (n.symbol) {
    case Symbol::Constant:
      return {format_double(n.value), i + 1};
    case Symbol::Pi:
      return {"pi", i + 1};
    case Symbol::Sin:
    case Symbol::Cos: {
      Printed arg = print(t, i + 1);
      return {std::string(symbol_name(n.symbol)) + "(" + arg.text + ")", arg.end};
    }
    case Symbol::Add:
    case Symbol::Sub:
    case Symbol::Mul:
    case Symbol::Div: {
      const std::size_t right_at = t.subtree_end(i + 1);
      Printed left = print(t, i + 1);
      Printed right = print(t, right_at);
      const Symbol ls = t.nodes[i + 1].symbol;
      const Symbol rs = t.nodes[right_at].symbol;
      const int p = precedence(n.symbol);
      // Floating-point sums and products are not associative: a right operand of equal
      // precedence keeps its parentheses (a + (b + c)), and so does a negative right constant.
      const bool left_parens = precedence(ls) < p;
      const bool right_parens =
          precedence(rs) <= p || (rs == Symbol::Constant && std::signbit(t.nodes[right_at].value));
      std::string s = left_parens ? "(" + left.text + ")" : std::move(left.text);
      // a + (-c) is a - c and a - (-c) is a + c, bit for bit (IEEE subtraction adds the negated
      // operand): printed without the double sign.
      const bool flip = (n.symbol == Symbol::Add || n.symbol == Symbol::Sub) &&
                        rs == Symbol::Constant && std::signbit(t.nodes[right_at].value) &&
                        !std::isnan(t.nodes[right_at].value);
      if (flip) {
        s += n.symbol == Symbol::Add ? " - " : " + ";
        s += format_double(-t.nodes[right_at].value);
        return {std::move(s), right.end};
      }
      s += operator_text(n.symbol);
      s += right_parens ? "(" + right.text + ")" : right.text;
      return {std::move(s), right.end};
    }
    default:
      return {std::string(symbol_name(n.symbol)), i + 1};
  }
}

// ---- bounds ----

struct Bounded {
  double bound;
  std::size_t end;
};

Bounded bound_at(const std::vector<Node>& nodes, std::size_t i, double adf_bound) {
  const Node& n = nodes[i];
  const auto finite_or_inf = [](double a, double b, double r) {
    return std::isfinite(a) && std::isfinite(b) && std::isfinite(r) ? r : kInf;
  };
  switch (n.symbol) {
    case Symbol::Constant:
      return {std::abs(n.value), i + 1};
    case Symbol::Pi:
      return {std::numbers::pi, i + 1};
    case Symbol::Time:
    case Symbol::SegmentId:
    case Symbol::Lrf:
      return {kTerminalMagnitudeBound, i + 1};
    case Symbol::Adf:
      return {adf_bound, i + 1};
    case Symbol::Sin:
    case Symbol::Cos: {
      const Bounded a = bound_at(nodes, i + 1, adf_bound);
      return {std::isfinite(a.bound) ? 1.0 : kInf, a.end};
    }
    default: {
      const Bounded a = bound_at(nodes, i + 1, adf_bound);
      const Bounded b = bound_at(nodes, a.end, adf_bound);
      // Rounding is monotonic, so the rounded bound still bounds the rounded result.
      double r = kInf;
      if (n.symbol == Symbol::Add || n.symbol == Symbol::Sub) r = a.bound + b.bound;
      if (n.symbol == Symbol::Mul) r = a.bound * b.bound;
      if (n.symbol == Symbol::Div) r = std::max(1.0, a.bound / kDivisionGuard);
      return {finite_or_inf(a.bound, b.bound, r), b.end};
    }
  }
}

// ---- simplification ----

using Nodes = std::vector<Node>;

bool is_constant(const Nodes& e) {
  return e.size() == 1 && (e[0].symbol == Symbol::Constant || e[0].symbol == Symbol::Pi);
}
bool is_number(const Nodes& e, double v) {
  return e.size() == 1 && e[0].symbol == Symbol::Constant && e[0].value == v;
}
// 0 - x: the language's negation.
bool is_negation(const Nodes& e) {
  return e.size() > 1 && e[0].symbol == Symbol::Sub && is_number(Nodes{e[1]}, 0.0);
}
// x of 0 - x.
Nodes negated(const Nodes& e) {
  return Nodes(e.begin() + 2, e.end());
}

Nodes make(Symbol op, const Nodes& a) {
  Nodes out{Node{op, 0.0}};
  out.insert(out.end(), a.begin(), a.end());
  return out;
}
Nodes make(Symbol op, const Nodes& a, const Nodes& b) {
  Nodes out = make(op, a);
  out.insert(out.end(), b.begin(), b.end());
  return out;
}
Nodes number(double v) {
  return Nodes{Node{Symbol::Constant, v}};
}

class Simplifier {
 public:
  explicit Simplifier(double adf_bound) : adf_bound_(adf_bound) {}

  Nodes run(const Tree& t, std::size_t i) {
    const Symbol op = t.nodes[i].symbol;
    if (arity(op) == 0) return Nodes{t.nodes[i]};
    Nodes a = run(t, i + 1);
    if (arity(op) == 1) return reduce(make(op, a));
    Nodes b = run(t, t.subtree_end(i + 1));
    return reduce(make(op, a, b));
  }

 private:
  bool finite(const Nodes& e) const { return std::isfinite(bound_at(e, 0, adf_bound_).bound); }

  // Applies the rules at the root of `e`, whose operands are already simplified, until none does.
  Nodes reduce(Nodes e) {
    for (;;) {
      std::optional<Nodes> next = step(e);
      if (!next) return e;
      e = std::move(*next);
    }
  }

  std::optional<Nodes> step(const Nodes& e) const {
    const Symbol op = e[0].symbol;
    if (arity(op) == 0) return std::nullopt;
    const Tree whole{e};
    const std::size_t b_at = whole.subtree_end(1);
    const Nodes a(e.begin() + 1, e.begin() + static_cast<std::ptrdiff_t>(b_at));
    const Nodes b(e.begin() + static_cast<std::ptrdiff_t>(b_at), e.end());

    // Constant folding through the evaluator: the folded value is the one a trial would compute.
    if (is_constant(a) && (arity(op) == 1 || is_constant(b))) {
      const double v = evaluate(whole, TerminalInputs{})[0];
      if (std::isfinite(v)) return number(v);
      return std::nullopt;
    }
    if (arity(op) == 1) return std::nullopt;
    switch (op) {
      case Symbol::Add:
        if (is_number(a, 0.0)) return b;
        if (is_number(b, 0.0)) return a;
        if (a == b) return make(Symbol::Mul, number(2.0), a);
        if (is_negation(b)) return make(Symbol::Sub, a, negated(b));
        if (is_negation(a)) return make(Symbol::Sub, b, negated(a));
        break;
      case Symbol::Sub:
        if (is_number(b, 0.0)) return a;
        if (a == b && finite(a)) return number(0.0);
        if (is_negation(b)) return make(Symbol::Add, a, negated(b));
        break;
      case Symbol::Mul:
        if (is_number(a, 1.0)) return b;
        if (is_number(b, 1.0)) return a;
        if ((is_number(a, 0.0) && finite(b)) || (is_number(b, 0.0) && finite(a)))
          return number(0.0);
        break;
      case Symbol::Div:
        if (is_number(b, 1.0)) return a;
        if (a == b && finite(a)) return number(1.0);
        break;
      default:
        break;
    }
    return std::nullopt;
  }

  double adf_bound_;
};

// A tree the functions below can walk: complete, and of known symbols only.
bool walkable(const Tree& t) {
  for (const Node& n : t.nodes)
    if (static_cast<std::size_t>(n.symbol) >= kSymbolCount) return false;
  return t.well_formed();
}

}  // namespace

std::string to_infix(const Tree& tree) {
  if (!walkable(tree)) return "<not a complete tree>";
  return print(tree, 0).text;
}

double magnitude_bound(const Tree& tree, double adf_bound) {
  if (!walkable(tree)) return kInf;
  return bound_at(tree.nodes, 0, adf_bound).bound;
}

Tree simplify(const Tree& tree, double adf_bound) {
  if (!walkable(tree)) return tree;
  return Tree{Simplifier(adf_bound).run(tree, 0)};
}

Tree simplify_for_reading(const Tree& tree, double adf_bound) {
  if (!walkable(tree)) return tree;
  Tree exact = simplify(tree, adf_bound);
  bool changed = false;
  for (Node& n : exact.nodes)
    if (n.symbol == Symbol::Constant && n.value != 0.0 &&
        std::fabs(n.value) < kNegligibleConstant) {
      n.value = 0.0;
      changed = true;
    }
  return changed ? simplify(exact, adf_bound) : exact;
}

}  // namespace snakebot
