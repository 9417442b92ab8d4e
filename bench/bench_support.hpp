// What several benchmark programs share: the shipped sidewinder built in code (so that a bench
// needs no file) and the median of a sample.
#pragma once

#include <algorithm>
#include <vector>

#include "common/genome.hpp"

namespace snakebot::bench {

// configs/genomes/sidewinder.xml (Eq. 1 on the vertical actuators, a phase-shifted copy on the
// horizontal ones; tests/worker/trial_test.cpp checks it is the file's genome); with `with_lrf`,
// 0 x LRF is added to the horizontal tree: the same trajectory bit for bit, plus the cost of
// casting the 15 rays every control step.
inline Genome sidewinder(bool with_lrf = false) {
  const auto op = [](Symbol s) { return Node{s, 0.0}; };
  const auto k = [](double v) { return Node{Symbol::Constant, v}; };
  Genome g;
  g.vertical.nodes = {op(Symbol::Mul),  k(0.5),          op(Symbol::Sin),
                      op(Symbol::Add),  op(Symbol::Add), op(Symbol::SegmentId),
                      op(Symbol::Time), k(0.0)};
  g.horizontal.nodes = {op(Symbol::Sub),
                        op(Symbol::Mul),
                        k(-0.2656),
                        op(Symbol::Mul),
                        k(0.5),
                        op(Symbol::Sin),
                        op(Symbol::Add),
                        op(Symbol::Add),
                        op(Symbol::SegmentId),
                        op(Symbol::Time),
                        k(0.0),
                        op(Symbol::Mul),
                        k(0.3238),
                        op(Symbol::Cos),
                        op(Symbol::Add),
                        op(Symbol::Add),
                        op(Symbol::SegmentId),
                        op(Symbol::Time),
                        k(0.0)};
  if (with_lrf) {
    g.horizontal.nodes.insert(g.horizontal.nodes.begin(), op(Symbol::Add));
    for (const Node& n : {op(Symbol::Mul), k(0.0), op(Symbol::Lrf)})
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
