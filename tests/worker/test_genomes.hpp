// Genomes for the worker tests: built in code, or the shipped ones read from configs/genomes/.
#pragma once

#include <initializer_list>
#include <string>

#include "common/genome/genome.hpp"
#include "common/genome/genome_xml.hpp"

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

// The shipped sidewinder, read from configs/genomes/sidewinder.xml (the one copy, which the
// benchmarks read too): Eq. 1 on the vertical actuators, a phase-shifted copy on the horizontal.
inline Genome sidewinder() {
  return read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml");
}

// Both trees the constant `value` (rad).
inline Genome constant_genome(double value) {
  Genome g;
  g.horizontal = tree({k(value)});
  g.vertical = tree({k(value)});
  return g;
}

}  // namespace snakebot::testing
