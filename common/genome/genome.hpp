// The Snakebot genome: a linear LRF chromosome and two parse trees (desired turning angles of the
// horizontal and of the vertical actuator of one segment; all segments run the same genome).
// Its one file and wire form is XML (common/genome/genome_xml.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace snakebot {

inline constexpr int kSegmentCount = 15;

// Every node kind of the GP language. Functions first, then terminals.
enum class Symbol : std::uint8_t {
  Add,        // a + b
  Sub,        // a - b
  Mul,        // a * b
  Div,        // protected a / b: 1 where |b| < kDivisionGuard
  Sin,        // sin(a), a in rad
  Cos,        // cos(a), a in rad
  Time,       // elapsed trial time, scaled to rad (worker's TerminalUnits)
  SegmentId,  // index of the segment 0..14, scaled to rad (worker's TerminalUnits)
  Adf,        // vertical tree only: the horizontal tree's value for the same segment
  Lrf,        // this segment's laser range finder reading; only where sensing is on
  Pi,         // the constant pi
  Constant,   // ephemeral random constant, drawn in [0, 2] at creation, then fixed
};

inline constexpr std::size_t kSymbolCount = 12;
inline constexpr double kDivisionGuard = 1e-9;

// Number of children of a node of this kind (0, 1 or 2).
int arity(Symbol s);
// The XML element name of the symbol ("add", "sub", ..., "segment_id", "const").
std::string_view symbol_name(Symbol s);
// The symbol of an XML element name, if it is one.
std::optional<Symbol> symbol_from_name(std::string_view name);
inline bool is_terminal(Symbol s) {
  return arity(s) == 0;
}

// One node; `value` is meaningful for Constant only (and 0 elsewhere).
struct Node {
  Symbol symbol = Symbol::Constant;
  double value = 0.0;
  bool operator==(const Node&) const = default;
};

// A parse tree in prefix order: a node is followed by its children's subtrees, left to right.
struct Tree {
  std::vector<Node> nodes;

  std::size_t size() const { return nodes.size(); }
  // Depth of the tree: a single terminal has depth 1.
  int depth() const;
  // One past the last node of the subtree rooted at `root`.
  std::size_t subtree_end(std::size_t root) const;
  // Depth of the node at `index` below the root (the root is at depth 0).
  int depth_of(std::size_t index) const;
  // True if the prefix sequence forms exactly one complete tree.
  bool well_formed() const;
  bool contains(Symbol s) const;
  bool operator==(const Tree&) const = default;
};

// Which of the two trees: it decides which terminals are allowed (ADF only in the vertical one).
enum class TreeRole : std::uint8_t { Horizontal, Vertical };

// The three LRF parameters shared by all segments, each an 8-bit allele decoded linearly:
// orientation in [-pi, pi) rad, range in [kLrfRangeMinCm, kLrfRangeMaxCm] cm, activation threshold
// in [-pi/4, pi/4] rad on the horizontal actuator's turning angle.
enum class LrfAllele : std::uint8_t { Orientation = 0, Range = 1, Threshold = 2 };
inline constexpr double kLrfRangeMinCm = 10.0;
inline constexpr double kLrfRangeMaxCm = 200.0;

struct LrfChromosome {
  std::array<std::uint8_t, 3> alleles{};
  std::uint8_t& operator[](LrfAllele a) { return alleles[static_cast<std::size_t>(a)]; }
  std::uint8_t operator[](LrfAllele a) const { return alleles[static_cast<std::size_t>(a)]; }
  bool operator==(const LrfChromosome&) const = default;
};

// Decoded LRF parameters in their units.
struct LrfParams {
  double
      orientation_rad;  // angle of the ray to the joint's horizontal axis, in the segment's
                        // horizontal plane; 0 = perpendicular to the body, positive toward the head
  double range_cm;      // the ray's length
  double threshold_rad;  // active while the horizontal actuator's angle >= this
};

LrfParams decode(const LrfChromosome& c);

struct Genome {
  LrfChromosome lrf;
  Tree horizontal;
  Tree vertical;

  const Tree& tree(TreeRole r) const { return r == TreeRole::Horizontal ? horizontal : vertical; }
  Tree& tree(TreeRole r) { return r == TreeRole::Horizontal ? horizontal : vertical; }
  bool operator==(const Genome&) const = default;
};

// Whether the LRF terminal may appear (it is excluded in stage 1).
enum class Sensing : std::uint8_t { Off, On };

// Structural limits every genome respects (checked on reading and on every operator's output).
struct TreeLimits {
  int max_depth = 24;          // levels, root = 1; the stage-2 limit of GpDef (room for C(A, B))
  std::size_t max_size = 600;  // nodes per tree; the stage-2 limit of GpDef
};

// The largest limits a run config may set (gp.max_depth, gp.max_size and their sensorless
// twins, master/gp_def.cpp): what a checkpoint's genomes are read with before its config is.
inline constexpr TreeLimits kLargestTreeLimits{.max_depth = 200, .max_size = 100000};

}  // namespace snakebot
