// Trees for humans: infix printing and a value-preserving simplifier (used by `snakebot show`).
#pragma once

#include <limits>
#include <string>

#include "common/genome/genome.hpp"

namespace snakebot {

// Infix text of a well-formed tree ("<not a complete tree>" otherwise), e.g. "0.45 * sin(segment_id
// + time)". Binary operators are
// + - * / ("/" is the protected division of the GP: 1 where |divisor| < kDivisionGuard);
// parentheses where precedence needs them and around a right operand of equal precedence
// (floating-point a + (b + c) is not (a + b) + c).
std::string to_infix(const Tree& tree);

// What the simplifier assumes of the terminals time, segment_id and lrf: finite, with magnitude
// at most this (the worker's values are a few hundred at most). ADF's bound is the caller's.
inline constexpr double kTerminalMagnitudeBound = 1e6;

// An upper bound on |value| of a well-formed tree for every input, given the bound of ADF
// (infinity if unknown); infinity if the tree may overflow or give NaN.
double magnitude_bound(const Tree& tree,
                       double adf_bound = std::numeric_limits<double>::infinity());

// A tree that evaluates (common/genome/tree_eval.hpp) to the same value as `tree` on every input —
// equal as doubles, only the sign of a zero may differ — and is smaller where possible: constant
// folding (through the evaluator itself, so folded values are bit-identical), x+0, 0+x, x-0, x*1,
// 1*x, x/1, x+x = 2*x, a-(0-b) = a+b, a+(0-b) = a-b, (0-b)+a = a-b, double negation 0-(0-x) = x,
// and, where x provably stays finite (magnitude_bound), x*0 = 0, x-x = 0, x/x = 1 (also right
// for |x| < kDivisionGuard, where protected division gives 1). Folds never produce a non-finite
// constant. `adf_bound` as for magnitude_bound (for a vertical tree: the horizontal tree's bound).
// A tree that is not well formed is returned unchanged. Recursion depth is the tree's depth.
Tree simplify(const Tree& tree, double adf_bound = std::numeric_limits<double>::infinity());

// Constants smaller than this in magnitude are rounding residue (sin(pi) folds to 1.2e-16): the
// reading form shows them as 0.
inline constexpr double kNegligibleConstant = 1e-12;

// For people (`show`, best.txt): simplify(), then every constant of magnitude below
// kNegligibleConstant set to 0 and the tree simplified again (x + 1.2e-16 is shown as x). Not
// value-preserving to the last bit (off by at most about kNegligibleConstant times the tree's
// gain); `show --exact` prints simplify()'s form.
Tree simplify_for_reading(const Tree& tree,
                          double adf_bound = std::numeric_limits<double>::infinity());

}  // namespace snakebot
