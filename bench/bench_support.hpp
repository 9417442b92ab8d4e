// What several benchmark programs share: the shipped sidewinder and the median of a sample.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/genome/genome_xml.hpp"

namespace snakebot::bench {

// configs/genomes/sidewinder.xml, read from the source tree (the one copy, which the tests read
// too): Eq. 1 on the vertical actuators, a phase-shifted copy on the horizontal ones. With
// `with_lrf`, 0 x LRF is added to the horizontal tree: the same trajectory bit for bit
// (tests/worker/trial_test.cpp checks it), plus the cost of casting the 15 rays every control step.
inline Genome sidewinder(bool with_lrf = false) {
  Genome g = read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml");
  if (with_lrf) {
    const auto op = [](Symbol s) { return Node{s, 0.0}; };
    g.horizontal.nodes.insert(g.horizontal.nodes.begin(), op(Symbol::Add));
    for (const Node& n : {op(Symbol::Mul), Node{Symbol::Constant, 0.0}, op(Symbol::Lrf)})
      g.horizontal.nodes.push_back(n);
    g.lrf.alleles = {128, 255, 0};  // perpendicular, 2 m, always active
  }
  return g;
}

// The median of `v` (the mean of the middle two for an even count); 0 for an empty sample.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace snakebot::bench
