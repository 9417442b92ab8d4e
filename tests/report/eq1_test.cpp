#include "report/eq1.hpp"

#include <gtest/gtest.h>

#include <numbers>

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
  // cos instead of sin; time subtracted.
  Tree cosine{{op(Symbol::Mul), k(1.0), op(Symbol::Cos), op(Symbol::Add), op(Symbol::SegmentId),
               op(Symbol::Time)}};
  EXPECT_FALSE(find_eq1(cosine).has_value());
  Tree minus{{op(Symbol::Mul), k(1.0), op(Symbol::Sin), op(Symbol::Sub), op(Symbol::SegmentId),
              op(Symbol::Time)}};
  EXPECT_FALSE(find_eq1(minus).has_value());
  EXPECT_FALSE(find_eq1(Tree{}).has_value());
}

TEST(Eq1, ConstantValueUsesProtectedDivision) {
  Tree t{{op(Symbol::Div), k(3.0), op(Symbol::Sub), k(1.0), k(1.0)}};
  EXPECT_DOUBLE_EQ(*constant_value(t, 0), 1.0);
  Tree v{{op(Symbol::Add), k(1.0), op(Symbol::Time)}};
  EXPECT_FALSE(constant_value(v, 0).has_value());
}

}  // namespace
}  // namespace snakebot::report
