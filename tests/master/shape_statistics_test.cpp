#include "master/shape_statistics.hpp"

#include <gtest/gtest.h>

namespace snakebot {
namespace {

TEST(Population, ShapeOfAHandBuiltPopulation) {
  Genome a;
  a.horizontal = Tree{{{Symbol::Add}, {Symbol::Time}, {Symbol::Lrf}}};  // 3 nodes, depth 2
  a.vertical = Tree{{{Symbol::Adf}}};                                   // 1, 1
  Genome b;
  b.horizontal = Tree{{{Symbol::Sin}, {Symbol::Sin}, {Symbol::Pi}}};            // 3, 3
  b.vertical = Tree{{{Symbol::Mul}, {Symbol::Time}, {Symbol::Constant, 1.0}}};  // 3, 2
  const std::vector<Genome> pop = {a, b};
  EXPECT_DOUBLE_EQ(mean_tree_size(pop), 2.5);
  const PopulationShape s = population_shape(pop);
  EXPECT_DOUBLE_EQ(s.mean_tree_size, 2.5);
  EXPECT_DOUBLE_EQ(s.mean_tree_depth, 2.0);
  EXPECT_EQ(s.max_tree_size, 3u);
  EXPECT_EQ(s.max_tree_depth, 3);
  EXPECT_DOUBLE_EQ(s.lrf_share, 0.5);
  EXPECT_DOUBLE_EQ(s.adf_share, 0.5);
  EXPECT_DOUBLE_EQ(mean_tree_size({}), 0.0);
}

}  // namespace
}  // namespace snakebot
