#include "master/primitives.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace snakebot {
namespace {

using ::testing::HasSubstr;
using ::testing::UnorderedElementsAre;

bool has(std::span<const Symbol> set, Symbol s) {
  return std::find(set.begin(), set.end(), s) != set.end();
}

TEST(Primitives, FunctionSetIsTheSixFunctions) {
  EXPECT_THAT(std::vector<Symbol>(function_set().begin(), function_set().end()),
              UnorderedElementsAre(Symbol::Add, Symbol::Sub, Symbol::Mul, Symbol::Div, Symbol::Sin,
                                   Symbol::Cos));
  for (Symbol s : functions_of_arity(2))
    EXPECT_EQ(arity(s), 2);
  for (Symbol s : functions_of_arity(1))
    EXPECT_EQ(arity(s), 1);
}

TEST(Primitives, TerminalSetsDependOnRoleAndSensing) {
  for (TreeRole role : {TreeRole::Horizontal, TreeRole::Vertical}) {
    for (Sensing sensing : {Sensing::Off, Sensing::On}) {
      const auto set = terminal_set(role, sensing);
      for (Symbol s : set)
        EXPECT_TRUE(is_terminal(s));
      EXPECT_TRUE(has(set, Symbol::Time));
      EXPECT_TRUE(has(set, Symbol::SegmentId));
      EXPECT_TRUE(has(set, Symbol::Pi));
      EXPECT_TRUE(has(set, Symbol::Constant));
      EXPECT_EQ(has(set, Symbol::Adf), role == TreeRole::Vertical);
      EXPECT_EQ(has(set, Symbol::Lrf), sensing == Sensing::On);
      for (Symbol s : set)
        EXPECT_TRUE(allowed(s, role, sensing));
    }
  }
  EXPECT_FALSE(allowed(Symbol::Adf, TreeRole::Horizontal, Sensing::On));
  EXPECT_FALSE(allowed(Symbol::Lrf, TreeRole::Vertical, Sensing::Off));
}

TEST(Primitives, ViolationNamesTheProblem) {
  Genome g;
  g.horizontal = Tree{{{Symbol::Add}, {Symbol::Time}, {Symbol::Constant, 1.0}}};
  g.vertical = Tree{{{Symbol::Mul}, {Symbol::Adf}, {Symbol::Lrf}}};
  const TreeLimits limits{};
  EXPECT_EQ(violation(g, Sensing::On, limits), "");
  EXPECT_THAT(violation(g, Sensing::Off, limits), HasSubstr("<lrf> terminal is not allowed"));
  Genome h = g;
  h.horizontal.nodes[1].symbol = Symbol::Adf;
  EXPECT_THAT(violation(h, Sensing::On, limits),
              HasSubstr("<adf> is allowed only in the vertical tree"));
  EXPECT_THAT(violation(g, Sensing::On, TreeLimits{.max_depth = 1, .max_size = 10}),
              HasSubstr("2 levels deep, more than the limit of 1"));
  EXPECT_THAT(violation(g, Sensing::On, TreeLimits{.max_depth = 5, .max_size = 2}),
              HasSubstr("has 3 nodes, more than the limit of 2"));
  h = g;
  h.horizontal.nodes.pop_back();
  EXPECT_THAT(violation(h, Sensing::On, limits), HasSubstr("not one complete"));
}

}  // namespace
}  // namespace snakebot
