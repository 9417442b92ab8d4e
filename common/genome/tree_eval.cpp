#include "common/genome/tree_eval.hpp"

#include <numbers>

namespace snakebot {

namespace {
// Postfix order of a prefix tree: children before their parent.
void to_postfix(const Tree& t, std::size_t root, std::vector<Node>& out) {
  const int n = arity(t.nodes[root].symbol);
  std::size_t child = root + 1;
  for (int k = 0; k < n; ++k) {
    to_postfix(t, child, out);
    child = t.subtree_end(child);
  }
  out.push_back(t.nodes[root]);
}
}  // namespace

CompiledTree::CompiledTree(const Tree& tree) {
  program_.reserve(tree.size());
  if (!tree.nodes.empty()) to_postfix(tree, 0, program_);
  std::size_t depth = 0;
  for (const Node& n : program_) {
    depth = depth + 1 - static_cast<std::size_t>(arity(n.symbol));
    max_stack_ = std::max(max_stack_, depth);
  }
  stack_.resize(max_stack_ + 1);
}

SegmentValues CompiledTree::evaluate(const TerminalInputs& in) const {
  if (program_.empty()) return SegmentValues::Zero();
  std::size_t top = 0;  // number of values on the stack
  for (const Node& n : program_) {
    switch (n.symbol) {
      case Symbol::Add:
        stack_[top - 2] += stack_[top - 1];
        --top;
        break;
      case Symbol::Sub:
        stack_[top - 2] -= stack_[top - 1];
        --top;
        break;
      case Symbol::Mul:
        stack_[top - 2] *= stack_[top - 1];
        --top;
        break;
      case Symbol::Div: {
        // Protected division: 1 where the divisor is (nearly) zero, as in Koza's GP.
        const SegmentValues& b = stack_[top - 1];
        stack_[top - 2] = (b.abs() < kDivisionGuard).select(1.0, stack_[top - 2] / b);
        --top;
        break;
      }
      case Symbol::Sin:
        stack_[top - 1] = stack_[top - 1].sin();
        break;
      case Symbol::Cos:
        stack_[top - 1] = stack_[top - 1].cos();
        break;
      case Symbol::Time:
        stack_[top++].setConstant(in.time);
        break;
      case Symbol::SegmentId:
        stack_[top++] = in.segment_id;
        break;
      case Symbol::Adf:
        stack_[top++] = in.adf;
        break;
      case Symbol::Lrf:
        stack_[top++] = in.lrf;
        break;
      case Symbol::Pi:
        stack_[top++].setConstant(std::numbers::pi);
        break;
      case Symbol::Constant:
        stack_[top++].setConstant(n.value);
        break;
    }
  }
  return stack_[0];
}

SegmentValues evaluate(const Tree& tree, const TerminalInputs& in) {
  return CompiledTree(tree).evaluate(in);
}

}  // namespace snakebot
