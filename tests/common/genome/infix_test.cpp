#include "common/genome/infix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/base/random.hpp"
#include "common/genome/tree_eval.hpp"

namespace snakebot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Node c(double v) {
  return Node{Symbol::Constant, v};
}
Node n(Symbol s) {
  return Node{s, 0.0};
}
const Node kAdd = n(Symbol::Add), kSub = n(Symbol::Sub), kMul = n(Symbol::Mul),
           kDiv = n(Symbol::Div), kSin = n(Symbol::Sin), kCos = n(Symbol::Cos),
           kTime = n(Symbol::Time), kSeg = n(Symbol::SegmentId), kAdf = n(Symbol::Adf),
           kLrf = n(Symbol::Lrf), kPi = n(Symbol::Pi);

std::string infix(std::vector<Node> nodes) {
  return to_infix(Tree{std::move(nodes)});
}
std::string simplified(std::vector<Node> nodes, double adf_bound = kInf) {
  return to_infix(simplify(Tree{std::move(nodes)}, adf_bound));
}

TEST(Infix, PrintsWithPrecedenceAndNeededParentheses) {
  EXPECT_EQ(infix({kMul, c(0.45), kSin, kAdd, kSeg, kTime}), "0.45 * sin(segment_id + time)");
  EXPECT_EQ(infix({kSub, kSub, kTime, kSeg, kPi}), "time - segment_id - pi");
  EXPECT_EQ(infix({kSub, kTime, kSub, kSeg, kPi}), "time - (segment_id - pi)");
  EXPECT_EQ(infix({kAdd, kTime, kAdd, kSeg, kPi}), "time + (segment_id + pi)");
  EXPECT_EQ(infix({kMul, kAdd, kTime, kLrf, kAdf}), "(time + lrf) * adf");
  EXPECT_EQ(infix({kAdd, kMul, kTime, kLrf, kAdf}), "time * lrf + adf");
  EXPECT_EQ(infix({kDiv, kTime, kMul, kSeg, kPi}), "time / (segment_id * pi)");
  EXPECT_EQ(infix({kCos, kDiv, kPi, c(2)}), "cos(pi / 2)");
  EXPECT_EQ(infix({kMul, kTime, c(-0.5)}), "time * (-0.5)");
  EXPECT_EQ(infix({kAdd, c(-0.5), kTime}), "-0.5 + time");
  EXPECT_EQ(infix({c(0.1)}), "0.1");
  // A negative constant after + or - flips the operator (the same value, bit for bit).
  EXPECT_EQ(infix({kAdd, kTime, c(-1.07)}), "time - 1.07");
  EXPECT_EQ(infix({kSub, kTime, c(-1.07)}), "time + 1.07");
  EXPECT_EQ(infix({kAdd, kTime, c(-0.0)}), "time - 0");
  EXPECT_EQ(infix({kAdd, kTime}), "<not a complete tree>");
  EXPECT_EQ(infix({Node{static_cast<Symbol>(99), 0.0}}), "<not a complete tree>");
}

TEST(Infix, MinusAConstantIsAddingItsNegation) {
  for (const double v : {-1.07, -0.0, -1e-300, -3.5e300})
    for (const double t : {0.0, 1.0, -2.5, 1e-17, 123.456}) {
      TerminalInputs in;
      in.time = t;
      EXPECT_EQ(evaluate(Tree{{kAdd, kTime, c(v)}}, in)[0],
                evaluate(Tree{{kSub, kTime, c(-v)}}, in)[0]);
    }
}

// The reading form drops the rounding residue that folding leaves (sin(pi) = 1.2e-16).
TEST(Simplify, TheReadingFormShowsNegligibleConstantsAsZero) {
  const auto reading = [](std::vector<Node> nodes, double adf_bound = kInf) {
    return to_infix(simplify_for_reading(Tree{std::move(nodes)}, adf_bound));
  };
  EXPECT_EQ(simplified({kAdd, kTime, kSin, kPi}), "time + 1.2246467991473532e-16");
  EXPECT_EQ(reading({kAdd, kTime, kSin, kPi}), "time");
  EXPECT_EQ(reading({kMul, kSeg, kSin, kPi}), "0");
  EXPECT_EQ(reading({kAdd, kTime, c(1e-9)}), "time + 1e-09");
  EXPECT_EQ(reading({kAdd, kTime, c(-0.5)}), "time - 0.5");
  // Otherwise the same as simplify().
  EXPECT_EQ(reading({kMul, c(0.45), kSin, kAdd, kSeg, kTime}),
            simplified({kMul, c(0.45), kSin, kAdd, kSeg, kTime}));
}

TEST(Simplify, FoldsConstantsThroughTheEvaluator) {
  EXPECT_EQ(simplified({kAdd, c(0.25), c(0.25)}), "0.5");
  EXPECT_EQ(simplified({kCos, kPi}), "-1");
  const double sin_half = evaluate(Tree{{kSin, c(0.5)}}, TerminalInputs{})[0];
  EXPECT_EQ(simplify(Tree{{kMul, kTime, kSin, c(0.5)}}), (Tree{{kMul, kTime, c(sin_half)}}));
  // Protected division folds as the evaluator computes it.
  EXPECT_EQ(simplified({kDiv, c(3), c(0)}), "1");
  // A fold that would overflow is left alone.
  EXPECT_EQ(simplified({kMul, c(1e300), c(1e300)}), "1e+300 * 1e+300");
}

TEST(Simplify, Identities) {
  EXPECT_EQ(simplified({kAdd, kTime, c(0)}), "time");
  EXPECT_EQ(simplified({kAdd, c(0), kTime}), "time");
  EXPECT_EQ(simplified({kSub, kTime, c(0)}), "time");
  EXPECT_EQ(simplified({kMul, kTime, c(1)}), "time");
  EXPECT_EQ(simplified({kMul, c(1), kTime}), "time");
  EXPECT_EQ(simplified({kDiv, kTime, c(1)}), "time");
  EXPECT_EQ(simplified({kAdd, kSin, kTime, kSin, kTime}), "2 * sin(time)");
  EXPECT_EQ(simplified({kSub, c(0), kSub, c(0), kLrf}), "lrf");
  EXPECT_EQ(simplified({kSub, kTime, kSub, c(0), kLrf}), "time + lrf");
  EXPECT_EQ(simplified({kAdd, kTime, kSub, c(0), kLrf}), "time - lrf");
  EXPECT_EQ(simplified({kAdd, kSub, c(0), kLrf, kTime}), "time - lrf");
  // Nested: (time * 1 + 0) * (0.25 + 0.25) -> time * 0.5
  EXPECT_EQ(simplified({kMul, kAdd, kMul, kTime, c(1), c(0), kAdd, c(0.25), c(0.25)}),
            "time * 0.5");
}

TEST(Simplify, IdentitiesThatNeedFiniteOperands) {
  EXPECT_EQ(simplified({kMul, kSin, kTime, c(0)}), "0");
  EXPECT_EQ(simplified({kSub, kMul, kTime, kSeg, kMul, kTime, kSeg}), "0");
  EXPECT_EQ(simplified({kDiv, kAdd, kTime, kLrf, kAdd, kTime, kLrf}), "1");
  // ADF may be anything (the horizontal tree can overflow): adf * 0 may be NaN, so it stays...
  EXPECT_EQ(simplified({kMul, kAdf, c(0)}), "adf * 0");
  EXPECT_EQ(simplified({kSub, kAdf, kAdf}), "adf - adf");
  // ...unless the caller bounds it.
  EXPECT_EQ(simplified({kMul, kAdf, c(0)}, 1.0), "0");
  // A product that may overflow to infinity is not finite.
  EXPECT_EQ(simplified({kMul, kMul, c(1e300), kTime, c(0)}), "0");  // |.| <= 1e306
  EXPECT_EQ(simplified({kMul, kMul, kMul, c(1e300), kTime, kTime, c(0)}),
            "1e+300 * time * time * 0");
}

TEST(Simplify, MagnitudeBounds) {
  EXPECT_EQ(magnitude_bound(Tree{{kSin, kAdf}}), kInf);
  EXPECT_EQ(magnitude_bound(Tree{{kSin, kAdf}}, 5.0), 1.0);
  EXPECT_EQ(magnitude_bound(Tree{{kAdd, kTime, c(-2)}}), kTerminalMagnitudeBound + 2);
  EXPECT_DOUBLE_EQ(magnitude_bound(Tree{{kDiv, c(1), kTime}}), 1e9);
  EXPECT_EQ(magnitude_bound(Tree{{kMul, c(1e300), c(1e300)}}), kInf);
}

// ---- simplified and original trees evaluate identically ----

// Random trees rich in what the rules look for: 0, 1, repeated operands, negations.
void grow(Rng& rng, int depth, bool vertical, std::vector<Node>& out) {
  static const Symbol kFunctions[] = {Symbol::Add, Symbol::Sub, Symbol::Mul,
                                      Symbol::Div, Symbol::Sin, Symbol::Cos};
  if (depth > 1 && bernoulli(rng, 0.7)) {
    const Symbol f = kFunctions[uniform_index(rng, 6)];
    out.push_back(n(f));
    const std::size_t left = out.size();
    grow(rng, depth - 1, vertical, out);
    if (arity(f) == 2) {
      if (bernoulli(rng, 0.2)) {
        const std::vector<Node> copy(out.begin() + static_cast<std::ptrdiff_t>(left), out.end());
        out.insert(out.end(), copy.begin(), copy.end());
      } else {
        grow(rng, depth - 1, vertical, out);
      }
    }
    return;
  }
  static const double kConstants[] = {0.0, 1.0, -0.0, 2.0, 0.5, 1e-10, 1e300};
  switch (uniform_index(rng, vertical ? 6 : 5)) {
    case 0:
      out.push_back(c(kConstants[uniform_index(rng, 7)]));
      break;
    case 1:
      out.push_back(kTime);
      break;
    case 2:
      out.push_back(kSeg);
      break;
    case 3:
      out.push_back(kLrf);
      break;
    case 4:
      out.push_back(bernoulli(rng, 0.5) ? kPi : c(uniform(rng, 0, 2)));
      break;
    default:
      out.push_back(kAdf);
  }
}

bool same_value(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

TEST(Simplify, SimplifiedTreesEvaluateIdenticallyOnSampleInputs) {
  Rng rng = derive_rng(11, 0, 0, 0, StreamPurpose::Test);
  std::size_t nodes_before = 0;
  std::size_t nodes_after = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Tree h;
    Tree v;
    grow(rng, 2 + static_cast<int>(trial % 7), false, h.nodes);
    grow(rng, 2 + static_cast<int>(trial % 7), true, v.nodes);
    const Tree hs = simplify(h);
    const Tree vs = simplify(v, magnitude_bound(h));
    ASSERT_LE(hs.size(), h.size());
    ASSERT_LE(vs.size(), v.size());
    nodes_before += h.size() + v.size();
    nodes_after += hs.size() + vs.size();
    for (double time : {0.0, 0.7, 3.25, 1e6}) {
      TerminalInputs in;
      in.time = time;
      for (int i = 0; i < kSegmentCount; ++i) {
        in.segment_id[i] = 0.3 * i;
        in.lrf[i] = i % 3 == 0 ? 0.0 : (i % 3 == 1 ? 1e-10 : 0.1 * i);
      }
      in.adf = evaluate(h, in);
      const SegmentValues a = evaluate(h, in), as = evaluate(hs, in);
      const SegmentValues b = evaluate(v, in), bs = evaluate(vs, in);
      for (int i = 0; i < kSegmentCount; ++i) {
        ASSERT_TRUE(same_value(a[i], as[i]))
            << to_infix(h) << "  ->  " << to_infix(hs) << " at time " << time << " segment " << i
            << ": " << a[i] << " vs " << as[i];
        ASSERT_TRUE(same_value(b[i], bs[i]))
            << to_infix(v) << "  ->  " << to_infix(vs) << " with h = " << to_infix(h) << ": "
            << b[i] << " vs " << bs[i];
      }
    }
  }
  // The rules do fire on such trees.
  EXPECT_LT(nodes_after, nodes_before * 9 / 10);
}

}  // namespace
}  // namespace snakebot
