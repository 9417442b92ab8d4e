#include "common/genome/genome.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace snakebot {
namespace {

// sin(add(time, const 0.5)) in prefix order.
Tree sin_of_sum() {
  return Tree{{{Symbol::Sin}, {Symbol::Add}, {Symbol::Time}, {Symbol::Constant, 0.5}}};
}

TEST(Genome, SymbolNamesRoundTrip) {
  for (std::size_t i = 0; i < kSymbolCount; ++i) {
    const auto s = static_cast<Symbol>(i);
    EXPECT_EQ(symbol_from_name(symbol_name(s)), s);
  }
  EXPECT_FALSE(symbol_from_name("tan").has_value());
}

TEST(Genome, ArityOfFunctionsAndTerminals) {
  EXPECT_EQ(arity(Symbol::Add), 2);
  EXPECT_EQ(arity(Symbol::Div), 2);
  EXPECT_EQ(arity(Symbol::Cos), 1);
  EXPECT_EQ(arity(Symbol::Lrf), 0);
  EXPECT_TRUE(is_terminal(Symbol::Constant));
}

TEST(Genome, DepthSizeAndSubtreeBounds) {
  const Tree t = sin_of_sum();
  EXPECT_EQ(t.size(), 4u);
  EXPECT_EQ(t.depth(), 3);
  EXPECT_EQ(t.subtree_end(0), 4u);
  EXPECT_EQ(t.subtree_end(1), 4u);
  EXPECT_EQ(t.subtree_end(2), 3u);
  EXPECT_EQ(t.depth_of(0), 0);
  EXPECT_EQ(t.depth_of(3), 2);
  EXPECT_TRUE(t.well_formed());
}

TEST(Genome, IncompleteOrOverfullSequencesAreNotTrees) {
  EXPECT_FALSE((Tree{{{Symbol::Add}, {Symbol::Time}}}.well_formed()));
  EXPECT_FALSE((Tree{{{Symbol::Time}, {Symbol::Time}}}.well_formed()));
  EXPECT_FALSE(Tree{}.well_formed());
  EXPECT_TRUE((Tree{{{Symbol::Pi}}}.well_formed()));
}

TEST(Genome, LrfDecodesToDocumentedRanges) {
  LrfChromosome lo;
  LrfChromosome hi;
  hi.alleles = {255, 255, 255};
  const LrfParams a = decode(lo);
  const LrfParams b = decode(hi);
  EXPECT_DOUBLE_EQ(a.orientation_rad, -std::numbers::pi);
  EXPECT_LT(b.orientation_rad, std::numbers::pi);
  EXPECT_DOUBLE_EQ(a.range_cm, kLrfRangeMinCm);
  EXPECT_DOUBLE_EQ(b.range_cm, kLrfRangeMaxCm);
  EXPECT_DOUBLE_EQ(a.threshold_rad, -std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(b.threshold_rad, std::numbers::pi / 4);
}

}  // namespace
}  // namespace snakebot
