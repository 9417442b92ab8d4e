// Evaluation of a parse tree for all 15 segments at once (one Eigen array lane per segment).
#pragma once

#include <Eigen/Core>

#include "common/genome/genome.hpp"

namespace snakebot {

using SegmentValues = Eigen::Array<double, kSegmentCount, 1>;

// The terminal values of one control step, already in the GP's units.
struct TerminalInputs {
  double time = 0.0;         // value of the time terminal (rad; see worker's TerminalUnits)
  SegmentValues segment_id;  // value of segment_ID per segment (rad)
  SegmentValues lrf;         // LRF reading per segment (0 when nothing in range or inactive)
  SegmentValues adf;         // horizontal tree's value per segment (used by the vertical tree)
};

// A tree compiled to a flat postfix program, evaluated with a value stack; built once per trial.
class CompiledTree {
 public:
  explicit CompiledTree(const Tree& tree);
  // The tree's value for every segment. May hold non-finite values (e.g. sin of an overflow):
  // the caller decides how to treat them.
  SegmentValues evaluate(const TerminalInputs& in) const;

 private:
  std::vector<Node> program_;  // postfix order
  std::size_t max_stack_ = 0;
  mutable std::vector<SegmentValues> stack_;
};

// Convenience: evaluate a tree once (compiles it each call; use CompiledTree in loops).
SegmentValues evaluate(const Tree& tree, const TerminalInputs& in);

}  // namespace snakebot
