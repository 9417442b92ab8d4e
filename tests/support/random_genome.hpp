// Random genomes for the tests of the XML codec and the simplifier (not the GP's initialisation,
// which lives in master/): any shape within a depth, symbols allowed by role and sensing.
#pragma once

#include <cstring>
#include <limits>
#include <vector>

#include "common/base/random.hpp"
#include "common/genome/genome.hpp"
#include "common/genome/genome_rules.hpp"

namespace snakebot::testing {

// Constants that are hard to write exactly, mixed in with uniform ones in [0, 2].
inline const std::vector<double>& awkward_constants() {
  static const std::vector<double> values = {0.1,
                                             1e-300,
                                             2.0 - std::numeric_limits<double>::epsilon(),
                                             1.0 / 3.0,
                                             -0.0,
                                             0.0,
                                             1.0,
                                             2.0,
                                             5e-324,
                                             2.2250738585072014e-308,
                                             1e300,
                                             -1.5,
                                             123456789.123456789,
                                             0.30000000000000004};
  return values;
}

inline Node random_node(Rng& rng, bool terminal, TreeRole role, Sensing sensing) {
  for (;;) {
    const auto s = static_cast<Symbol>(uniform_index(rng, kSymbolCount));
    if (is_terminal(s) != terminal || !symbol_allowed(s, role, sensing)) continue;
    Node n{s, 0.0};
    if (s == Symbol::Constant) {
      const auto& awkward = awkward_constants();
      n.value = bernoulli(rng, 0.3) ? awkward[uniform_index(rng, awkward.size())]
                                    : uniform(rng, 0.0, 2.0);
    }
    return n;
  }
}

// A tree of depth at most `max_depth`, built by the grow method.
inline void grow(Rng& rng, int max_depth, TreeRole role, Sensing sensing, std::vector<Node>& out) {
  const bool terminal = max_depth <= 1 || bernoulli(rng, 0.3);
  const Node n = random_node(rng, terminal, role, sensing);
  out.push_back(n);
  for (int k = 0; k < arity(n.symbol); ++k)
    grow(rng, max_depth - 1, role, sensing, out);
}

inline Tree random_tree(Rng& rng, int max_depth, TreeRole role, Sensing sensing = Sensing::On) {
  Tree t;
  grow(rng, max_depth, role, sensing, t.nodes);
  return t;
}

inline Genome random_genome(Rng& rng, int max_depth = 8, Sensing sensing = Sensing::On) {
  Genome g;
  for (auto& a : g.lrf.alleles)
    a = static_cast<std::uint8_t>(uniform_index(rng, 256));
  g.horizontal = random_tree(rng, max_depth, TreeRole::Horizontal, sensing);
  g.vertical = random_tree(rng, max_depth, TreeRole::Vertical, sensing);
  return g;
}

// Bitwise equality of trees (== treats 0.0 and -0.0 as equal; a round trip must not).
inline bool bit_identical(const Tree& a, const Tree& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.nodes[i].symbol != b.nodes[i].symbol) return false;
    if (std::memcmp(&a.nodes[i].value, &b.nodes[i].value, sizeof(double)) != 0) return false;
  }
  return true;
}

inline bool bit_identical(const Genome& a, const Genome& b) {
  return a.lrf == b.lrf && bit_identical(a.horizontal, b.horizontal) &&
         bit_identical(a.vertical, b.vertical);
}

}  // namespace snakebot::testing
