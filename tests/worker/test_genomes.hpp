// Genomes built in code for the worker tests.
#pragma once

#include <initializer_list>

#include "common/genome.hpp"

namespace snakebot::testing {

inline Node op(Symbol s) {
  return {s, 0.0};
}
inline Node k(double v) {
  return {Symbol::Constant, v};
}
inline Tree tree(std::initializer_list<Node> nodes) {
  return Tree{std::vector<Node>(nodes)};
}

// The shipped configs/genomes/sidewinder.xml, in code: Eq. 1 horizontally,
//   h = 0.5 sin(ID + time + 0), v = -0.2656 ADF - 0.3238 cos(ID + time + 0)
// i.e. v = 0.35 sin(ID + time - 1.96), a phase-shifted copy of h expressed through the ADF.
inline Genome sidewinder() {
  Genome g;
  g.horizontal = tree({op(Symbol::Mul), k(0.5), op(Symbol::Sin), op(Symbol::Add), op(Symbol::Add),
                       op(Symbol::SegmentId), op(Symbol::Time), k(0.0)});
  g.vertical = tree({op(Symbol::Sub), op(Symbol::Mul), k(-0.2656), op(Symbol::Adf), op(Symbol::Mul),
                     k(0.3238), op(Symbol::Cos), op(Symbol::Add), op(Symbol::Add),
                     op(Symbol::SegmentId), op(Symbol::Time), k(0.0)});
  return g;
}

// Both trees the constant `value` (rad).
inline Genome constant_genome(double value) {
  Genome g;
  g.horizontal = tree({k(value)});
  g.vertical = tree({k(value)});
  return g;
}

}  // namespace snakebot::testing
