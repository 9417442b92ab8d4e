// Cost of the genome's XML form (the wire format between master and workers): writing, reading
// with every grammar check, and the simplifier of `snakebot show`, for genomes at the size limit
// and at a typical size.
//   build/bench/genome_xml_bench [genomes]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/base/random.hpp"
#include "common/genome/genome_rules.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/genome/infix.hpp"

namespace {

using namespace snakebot;

// A random tree of about `size` nodes within the depth limit, grown breadth-first so that it is
// bushy like GP's trees (the writer indents by depth, so a chain would be unrepresentative).
Tree sized_tree(Rng& rng, std::size_t size, TreeRole role, int max_depth) {
  static const Symbol kFunctions[] = {Symbol::Add, Symbol::Sub, Symbol::Mul,
                                      Symbol::Div, Symbol::Sin, Symbol::Cos};
  const std::vector<Symbol> terminals =
      role == TreeRole::Vertical
          ? std::vector<Symbol>{Symbol::Time, Symbol::SegmentId, Symbol::Adf,
                                Symbol::Lrf,  Symbol::Pi,        Symbol::Constant}
          : std::vector<Symbol>{Symbol::Time, Symbol::SegmentId, Symbol::Lrf, Symbol::Pi,
                                Symbol::Constant};
  struct Built {
    Node node;
    int depth;
    std::vector<std::size_t> children;
  };
  std::vector<Built> built{{Node{}, 1, {}}};
  for (std::size_t i = 0; i < built.size(); ++i) {
    // Functions while the open slots still fit in `size`, terminals after.
    const bool function = built.size() + 2 <= size && built[i].depth < max_depth;
    const Symbol s = function ? kFunctions[uniform_index(rng, 6)]
                              : terminals[uniform_index(rng, terminals.size())];
    built[i].node = Node{s, s == Symbol::Constant ? uniform(rng, 0.0, 2.0) : 0.0};
    for (int k = 0; k < arity(s); ++k) {
      built[i].children.push_back(built.size());
      built.push_back({Node{}, built[i].depth + 1, {}});
    }
  }
  Tree t;
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    t.nodes.push_back(built[i].node);
    for (auto c = built[i].children.rbegin(); c != built[i].children.rend(); ++c)
      stack.push_back(*c);
  }
  return t;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 2000;
  const GenomeRules rules{};
  std::printf("%-24s %8s %8s %10s %12s %12s %12s\n", "genome", "nodes", "depth", "bytes",
              "write us", "read us", "simplify us");
  for (std::size_t size : {25u, 100u, 400u}) {
    Rng rng = derive_rng(1, 0, 0, size, StreamPurpose::Test);
    std::vector<Genome> genomes(static_cast<std::size_t>(count));
    std::size_t nodes = 0;
    int depth = 0;
    for (Genome& g : genomes) {
      g.lrf.alleles = {1, 2, 3};
      g.horizontal = sized_tree(rng, size, TreeRole::Horizontal, rules.limits.max_depth);
      g.vertical = sized_tree(rng, size, TreeRole::Vertical, rules.limits.max_depth);
      nodes += g.horizontal.size() + g.vertical.size();
      depth = std::max({depth, g.horizontal.depth(), g.vertical.depth()});
    }
    std::vector<std::string> texts;
    texts.reserve(genomes.size());
    auto start = std::chrono::steady_clock::now();
    for (const Genome& g : genomes)
      texts.push_back(genome_to_xml(g));
    const double write = seconds_since(start);
    std::size_t bytes = 0;
    std::size_t checksum = 0;
    start = std::chrono::steady_clock::now();
    for (const std::string& t : texts) {
      bytes += t.size();
      checksum += genome_from_xml(t, "bench", rules).horizontal.size();
    }
    const double read = seconds_since(start);
    start = std::chrono::steady_clock::now();
    for (const Genome& g : genomes)
      checksum += simplify(g.horizontal).size();
    const double simp = seconds_since(start);
    const double n = static_cast<double>(count);
    std::printf("%-24s %8.0f %8d %10.0f %12.1f %12.1f %12.1f\n",
                ("2 trees of ~" + std::to_string(size)).c_str(), static_cast<double>(nodes) / n,
                depth, static_cast<double>(bytes) / n, write / n * 1e6, read / n * 1e6,
                simp / n * 1e6);
    if (checksum == 0) std::printf("(checksum 0)\n");
  }
  return 0;
}
