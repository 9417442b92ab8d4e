#include "common/genome/tree_eval.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace snakebot {
namespace {

TerminalInputs inputs(double time) {
  TerminalInputs in;
  in.time = time;
  for (int i = 0; i < kSegmentCount; ++i) {
    in.segment_id[i] = 0.55 * i;
    in.lrf[i] = 0.1 * i;
    in.adf[i] = -1.0 * i;
  }
  return in;
}

TEST(TreeEval, EvaluatesEveryFunctionPerSegment) {
  // mul(const 0.45, sin(add(segment_id, time)))
  const Tree t{{{Symbol::Mul},
                {Symbol::Constant, 0.45},
                {Symbol::Sin},
                {Symbol::Add},
                {Symbol::SegmentId},
                {Symbol::Time}}};
  const auto in = inputs(2.0);
  const SegmentValues v = evaluate(t, in);
  for (int i = 0; i < kSegmentCount; ++i)
    EXPECT_DOUBLE_EQ(v[i], 0.45 * std::sin(0.55 * i + 2.0));
}

TEST(TreeEval, OperandOrderOfNonCommutativeFunctions) {
  const auto in = inputs(0.0);
  const SegmentValues sub = evaluate(Tree{{{Symbol::Sub}, {Symbol::Pi}, {Symbol::Lrf}}}, in);
  const SegmentValues div = evaluate(Tree{{{Symbol::Div}, {Symbol::Adf}, {Symbol::Pi}}}, in);
  for (int i = 0; i < kSegmentCount; ++i) {
    EXPECT_DOUBLE_EQ(sub[i], M_PI - 0.1 * i);
    EXPECT_DOUBLE_EQ(div[i], -1.0 * i / M_PI);
  }
}

TEST(TreeEval, ProtectedDivisionGivesOneForZeroDivisor) {
  // div(cos(time), segment_id): segment 0 has segment_id 0.
  const SegmentValues v = evaluate(
      Tree{{{Symbol::Div}, {Symbol::Cos}, {Symbol::Time}, {Symbol::SegmentId}}}, inputs(0.0));
  EXPECT_EQ(v[0], 1.0);
  EXPECT_DOUBLE_EQ(v[1], 1.0 / 0.55);
}

TEST(TreeEval, CompiledTreeIsReusableAcrossSteps) {
  const CompiledTree c(Tree{{{Symbol::Cos}, {Symbol::Time}}});
  EXPECT_DOUBLE_EQ(c.evaluate(inputs(0.0))[3], 1.0);
  EXPECT_DOUBLE_EQ(c.evaluate(inputs(M_PI))[3], -1.0);
}

}  // namespace
}  // namespace snakebot
