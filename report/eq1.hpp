// The paper's Equation 1, C1 · sin(ID + time + C2): the generic sidewinding controller that the
// successful GT genomes keep as one part of their tree. Finding it tells whether a best-of-run
// genome has "a portion in the form of Equation 1".
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "common/genome/genome.hpp"

namespace snakebot::report {

// Where the matching subtree sits: a term of the tree's output (reached from the root through
// add and sub only: the output is the wave plus other terms), or nested in another function.
enum class Eq1Placement : std::uint8_t { Term, Nested };

struct Eq1Match {
  std::size_t root = 0;  // prefix index of the matching subtree
  double c1 = 0.0;       // amplitude (the constant factor)
  double c2 = 0.0;       // phase (sum of the constant terms of the sine's argument; 0 if none)
  Eq1Placement placement = Eq1Placement::Term;
};

// The first subtree (in prefix order; a term of the output before a nested one) of the form
// C1 · sin(ID + time + C2), either factor order,
// where C1 and C2 are constant subexpressions (const and pi under any functions), the argument is
// a sum (add, sub) of exactly one segment_id, one time and constants; a bare sin(ID + time + C2)
// is the form with C1 = 1. Identities that keep the form are counted, with the phase C2 they
// give: cos(u) = sin(u + π/2) and sin(−u) = sin(u + π), u = ID + time + c. ID and time of
// opposite signs (the wave running the other way) are not the form.
std::optional<Eq1Match> find_eq1(const Tree& tree);

// The value of a constant-only subtree rooted at `root` (empty if it holds a variable).
std::optional<double> constant_value(const Tree& tree, std::size_t root);

}  // namespace snakebot::report
