#include "common/genome/genome_rules.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random_genome.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;

Genome valid() {
  Genome g;
  g.lrf.alleles = {1, 2, 3};
  g.horizontal = Tree{{{Symbol::Mul}, {Symbol::Lrf}, {Symbol::Sin}, {Symbol::Time}}};
  g.vertical = Tree{{{Symbol::Add}, {Symbol::Adf}, {Symbol::Constant, 0.5}}};
  return g;
}

std::string problem(const Genome& g, const GenomeRules& rules = {}) {
  return check_genome(g, rules).value_or("");
}

TEST(GenomeRules, ValidGenomePasses) {
  EXPECT_EQ(check_genome(valid(), {}), std::nullopt);
}

TEST(GenomeRules, AdfOnlyInVerticalTree) {
  Genome g = valid();
  g.horizontal.nodes[1] = Node{Symbol::Adf};
  EXPECT_THAT(problem(g),
              HasSubstr("horizontal tree, node 1: <adf> is allowed only in the vertical"));
  EXPECT_TRUE(symbol_allowed(Symbol::Adf, TreeRole::Vertical, Sensing::Off));
  EXPECT_FALSE(symbol_allowed(Symbol::Adf, TreeRole::Horizontal, Sensing::On));
}

TEST(GenomeRules, LrfOnlyWhereSensingIsOn) {
  EXPECT_THAT(
      problem(valid(), GenomeRules{Sensing::Off, {}}),
      HasSubstr("horizontal tree, node 1: <lrf> terminal is not allowed when sensing is off"));
  EXPECT_FALSE(symbol_allowed(Symbol::Lrf, TreeRole::Vertical, Sensing::Off));
}

TEST(GenomeRules, ConstantsFiniteAndOnlyConstantsCarryValues) {
  Genome g = valid();
  g.vertical.nodes[2].value = std::numeric_limits<double>::infinity();
  EXPECT_THAT(problem(g), HasSubstr("vertical tree, node 2: constant is not finite"));
  g = valid();
  g.vertical.nodes[1].value = 3.0;
  EXPECT_THAT(problem(g), HasSubstr("vertical tree, node 1: <adf> carries a value"));
}

TEST(GenomeRules, ShapeAndUnknownSymbols) {
  Genome g = valid();
  g.horizontal.nodes.pop_back();
  EXPECT_THAT(problem(g), HasSubstr("horizontal tree is not one complete prefix tree"));
  g.horizontal.nodes.clear();
  EXPECT_THAT(problem(g), HasSubstr("horizontal tree is empty"));
  g = valid();
  g.vertical.nodes[0].symbol = static_cast<Symbol>(200);
  EXPECT_THAT(problem(g), HasSubstr("vertical tree, node 0: unknown symbol code 200"));
}

TEST(GenomeRules, DepthAndSizeLimits) {
  GenomeRules tight;
  tight.limits.max_depth = 2;
  EXPECT_THAT(problem(valid(), tight),
              HasSubstr("horizontal tree is 3 levels deep, more than the limit of 2"));
  tight.limits = TreeLimits{17, 3};
  EXPECT_THAT(problem(valid(), tight),
              HasSubstr("horizontal tree has 4 nodes, more than the limit of 3"));
  tight.limits = TreeLimits{3, 4};
  EXPECT_EQ(check_genome(valid(), tight), std::nullopt);
}

TEST(GenomeRules, RandomGenomesOfTheTestGeneratorAreValid) {
  Rng rng = derive_rng(1, 0, 0, 0, StreamPurpose::Test);
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(
        check_genome(testing::random_genome(rng, 8, Sensing::Off), GenomeRules{Sensing::Off, {}}),
        std::nullopt);
  }
}

}  // namespace
}  // namespace snakebot
