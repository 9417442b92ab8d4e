#include "master/shape_statistics.hpp"

#include <algorithm>

namespace snakebot {

PopulationShape population_shape(const std::vector<Genome>& pop) {
  PopulationShape s;
  if (pop.empty()) return s;
  double size = 0.0;
  double depth = 0.0;
  std::size_t lrf = 0;
  std::size_t adf = 0;
  for (const Genome& g : pop) {
    for (const Tree* t : {&g.horizontal, &g.vertical}) {
      const int d = t->depth();
      size += static_cast<double>(t->size());
      depth += d;
      s.max_tree_size = std::max(s.max_tree_size, t->size());
      s.max_tree_depth = std::max(s.max_tree_depth, d);
    }
    lrf += (g.horizontal.contains(Symbol::Lrf) || g.vertical.contains(Symbol::Lrf)) ? 1 : 0;
    adf += g.vertical.contains(Symbol::Adf) ? 1 : 0;
  }
  const double trees = 2.0 * static_cast<double>(pop.size());
  s.mean_tree_size = size / trees;
  s.mean_tree_depth = depth / trees;
  s.lrf_share = static_cast<double>(lrf) / static_cast<double>(pop.size());
  s.adf_share = static_cast<double>(adf) / static_cast<double>(pop.size());
  return s;
}

double mean_tree_size(const std::vector<Genome>& pop) {
  if (pop.empty()) return 0.0;
  double size = 0.0;
  for (const Genome& g : pop)
    size += static_cast<double>(g.horizontal.size() + g.vertical.size());
  return size / (2.0 * static_cast<double>(pop.size()));
}

}  // namespace snakebot
