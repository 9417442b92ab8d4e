// The paper's Equation 1, C1 · sin(ID + time + C2): the generic sidewinding controller that the
// successful GT genomes keep as one part of their tree. Finding it tells whether a best-of-run
// genome has "a portion in the form of Equation 1".
#pragma once

#include <cstddef>
#include <optional>

#include "common/genome.hpp"

namespace snakebot::report {

struct Eq1Match {
  std::size_t root = 0;  // prefix index of the matching subtree
  double c1 = 0.0;       // amplitude (the constant factor)
  double c2 = 0.0;       // phase (sum of the constant terms of the sine's argument; 0 if none)
};

// The first subtree (in prefix order) of the form C1 · sin(ID + time + C2), either factor order,
// where C1 and C2 are constant subexpressions (const and pi under any functions), the argument is
// a sum (add, or sub of a constant) of exactly one segment_id, one time and constants; a bare
// sin(ID + time + C2) is the form with C1 = 1.
std::optional<Eq1Match> find_eq1(const Tree& tree);

// The value of a constant-only subtree rooted at `root` (empty if it holds a variable).
std::optional<double> constant_value(const Tree& tree, std::size_t root);

}  // namespace snakebot::report
