#include "report/eq1.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/genome/infix.hpp"
#include "common/genome/tree_eval.hpp"

namespace snakebot::report {
namespace {

Node op(Symbol s) {
  return {s, 0.0};
}
Node k(double v) {
  return {Symbol::Constant, v};
}

TEST(Eq1, FindsTheSidewindingControllerInsideALargerTree) {
  // add(lrf, mul(0.45, sin(add(segment_id, add(time, 1.5)))))
  Tree t{{op(Symbol::Add), op(Symbol::Lrf), op(Symbol::Mul), k(0.45), op(Symbol::Sin),
          op(Symbol::Add), op(Symbol::SegmentId), op(Symbol::Add), op(Symbol::Time), k(1.5)}};
  const auto m = find_eq1(t);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->root, 2u);
  EXPECT_DOUBLE_EQ(m->c1, 0.45);
  EXPECT_DOUBLE_EQ(m->c2, 1.5);
}

TEST(Eq1, FactorOrderConstantExpressionsAndMissingPhase) {
  // mul(sin(add(time, segment_id)), div(pi, 2)): C1 = pi/2, C2 = 0.
  Tree t{{op(Symbol::Mul), op(Symbol::Sin), op(Symbol::Add), op(Symbol::Time),
          op(Symbol::SegmentId), op(Symbol::Div), op(Symbol::Pi), k(2.0)}};
  const auto m = find_eq1(t);
  ASSERT_TRUE(m.has_value());
  EXPECT_DOUBLE_EQ(m->c1, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(m->c2, 0.0);
  // sub(add(segment_id, time), 0.5): C2 = −0.5.
  Tree s{{op(Symbol::Mul), k(2.0), op(Symbol::Sin), op(Symbol::Sub), op(Symbol::Add),
          op(Symbol::SegmentId), op(Symbol::Time), k(0.5)}};
  EXPECT_DOUBLE_EQ(find_eq1(s)->c2, -0.5);
}

TEST(Eq1, BareSineHasAmplitudeOne) {
  // sub(lrf, sin(add(time, segment_id)))
  Tree t{{op(Symbol::Sub), op(Symbol::Lrf), op(Symbol::Sin), op(Symbol::Add), op(Symbol::Time),
          op(Symbol::SegmentId)}};
  const auto m = find_eq1(t);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->root, 2u);
  EXPECT_DOUBLE_EQ(m->c1, 1.0);
  EXPECT_DOUBLE_EQ(m->c2, 0.0);
}

TEST(Eq1, RejectsOtherForms) {
  // No time: C1 · sin(ID + C2).
  Tree no_time{
      {op(Symbol::Mul), k(1.0), op(Symbol::Sin), op(Symbol::Add), op(Symbol::SegmentId), k(0.3)}};
  EXPECT_FALSE(find_eq1(no_time).has_value());
  // Time twice.
  Tree twice{{op(Symbol::Mul), k(1.0), op(Symbol::Sin), op(Symbol::Add), op(Symbol::Time),
              op(Symbol::Add), op(Symbol::SegmentId), op(Symbol::Time)}};
  EXPECT_FALSE(find_eq1(twice).has_value());
  // A variable amplitude, lrf · sin(ID + time): the part with the form is the sine (C1 = 1).
  Tree variable{{op(Symbol::Mul), op(Symbol::Lrf), op(Symbol::Sin), op(Symbol::Add),
                 op(Symbol::SegmentId), op(Symbol::Time)}};
  ASSERT_TRUE(find_eq1(variable).has_value());
  EXPECT_EQ(find_eq1(variable)->root, 2u);
  EXPECT_DOUBLE_EQ(find_eq1(variable)->c1, 1.0);
  // A variable in the argument: sin(lrf + ID + time).
  Tree argument{{op(Symbol::Sin), op(Symbol::Add), op(Symbol::Lrf), op(Symbol::Add),
                 op(Symbol::SegmentId), op(Symbol::Time)}};
  EXPECT_FALSE(find_eq1(argument).has_value());
  // Time subtracted: the wave runs the other way, not the form (nor under cos).
  Tree minus{{op(Symbol::Mul), k(1.0), op(Symbol::Sin), op(Symbol::Sub), op(Symbol::SegmentId),
              op(Symbol::Time)}};
  EXPECT_FALSE(find_eq1(minus).has_value());
  Tree cos_minus{{op(Symbol::Cos), op(Symbol::Sub), op(Symbol::SegmentId), op(Symbol::Time)}};
  EXPECT_FALSE(find_eq1(cos_minus).has_value());
  EXPECT_FALSE(find_eq1(Tree{}).has_value());
}

// Forms equal to C1 · sin(ID + time + C2) through cos(u) = sin(u + π/2) and sin(−u) = sin(u + π),
// checked numerically against the tree evaluator's meaning on a grid of (ID, time).
TEST(Eq1, CosineAndNegatedArgumentsAreTheFormWithTheirPhase) {
  struct Case {
    Tree tree;
    double c1, c2;
  };
  const double pi = std::numbers::pi;
  const std::vector<Case> cases = {
      // 0.5 · cos(ID + time + 0.2) = 0.5 · sin(ID + time + 0.2 + π/2)
      {Tree{{op(Symbol::Mul), k(0.5), op(Symbol::Cos), op(Symbol::Add), op(Symbol::Add),
             op(Symbol::SegmentId), op(Symbol::Time), k(0.2)}},
       0.5, 0.2 + pi / 2},
      // sin(0.3 − ID − time) = sin(ID + time − 0.3 + π)
      {Tree{{op(Symbol::Sin), op(Symbol::Sub), op(Symbol::Sub), k(0.3), op(Symbol::SegmentId),
             op(Symbol::Time)}},
       1.0, -0.3 + pi},
      // cos(−ID − time + 1) · 2 = 2 · sin(ID + time − 1 + π/2)
      {Tree{{op(Symbol::Mul), op(Symbol::Cos), op(Symbol::Sub), op(Symbol::Sub), k(1.0),
             op(Symbol::SegmentId), op(Symbol::Time), k(2.0)}},
       2.0, -1.0 + pi / 2},
  };
  for (const Case& c : cases) {
    const auto m = find_eq1(c.tree);
    ASSERT_TRUE(m.has_value()) << to_infix(c.tree);
    EXPECT_DOUBLE_EQ(m->c1, c.c1) << to_infix(c.tree);
    EXPECT_NEAR(m->c2, c.c2, 1e-12) << to_infix(c.tree);
    // The tree, evaluated as the controller does, equals C1 · sin(ID + time + C2).
    for (double time = 0; time < 3; time += 0.37) {
      TerminalInputs in;
      in.time = time;
      for (int seg = 0; seg < kSegmentCount; ++seg)
        in.segment_id[seg] = 0.4 * seg;
      const SegmentValues v = evaluate(c.tree, in);
      for (int seg = 0; seg < kSegmentCount; ++seg)
        EXPECT_NEAR(v[seg], m->c1 * std::sin(in.segment_id[seg] + time + m->c2), 1e-12);
    }
  }
}

TEST(Eq1, ATermOfTheOutputIsPreferredToANestedPart) {
  // add(cos(sin(ID + time)), sub(lrf, mul(2, sin(ID + time)))): the first match in prefix order
  // is nested in the cos; the second is a term of the output (through add and sub).
  Tree t{{op(Symbol::Add), op(Symbol::Cos), op(Symbol::Sin), op(Symbol::Add), op(Symbol::SegmentId),
          op(Symbol::Time), op(Symbol::Sub), op(Symbol::Lrf), op(Symbol::Mul), k(2.0),
          op(Symbol::Sin), op(Symbol::Add), op(Symbol::SegmentId), op(Symbol::Time)}};
  auto m = find_eq1(t);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->root, 8u);
  EXPECT_EQ(m->placement, Eq1Placement::Term);
  EXPECT_DOUBLE_EQ(m->c1, 2.0);
  // Only the nested one: reported as such.
  Tree nested{
      {op(Symbol::Cos), op(Symbol::Sin), op(Symbol::Add), op(Symbol::SegmentId), op(Symbol::Time)}};
  m = find_eq1(nested);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->root, 1u);
  EXPECT_EQ(m->placement, Eq1Placement::Nested);
}

TEST(Eq1, ConstantValueUsesProtectedDivision) {
  Tree t{{op(Symbol::Div), k(3.0), op(Symbol::Sub), k(1.0), k(1.0)}};
  EXPECT_DOUBLE_EQ(*constant_value(t, 0), 1.0);
  Tree v{{op(Symbol::Add), k(1.0), op(Symbol::Time)}};
  EXPECT_FALSE(constant_value(v, 0).has_value());
}

}  // namespace
}  // namespace snakebot::report
