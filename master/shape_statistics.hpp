// Shape statistics of a population, for the generation loop's stats.csv and progress line.
#pragma once

#include <cstddef>
#include <vector>

#include "common/genome/genome.hpp"

namespace snakebot {

struct PopulationShape {
  double mean_tree_size = 0.0;   // nodes per tree, over both trees of every genome
  double mean_tree_depth = 0.0;  // levels per tree, over both trees of every genome
  std::size_t max_tree_size = 0;
  int max_tree_depth = 0;
  double lrf_share = 0.0;  // fraction of genomes whose trees use the LRF terminal at all
  double adf_share = 0.0;  // fraction of genomes whose vertical tree uses ADF
};

PopulationShape population_shape(const std::vector<Genome>& pop);
// Mean number of nodes per tree over both trees of every genome (0 for an empty population).
double mean_tree_size(const std::vector<Genome>& pop);

}  // namespace snakebot
