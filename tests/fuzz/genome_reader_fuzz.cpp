// libFuzzer target of the genome reader. Any input must either be rejected with an InputError or
// give genomes that obey the rules, write back to XML that reads back bit-identical, and simplify
// to trees with the same values. Anything else (another exception, a sanitizer report, a failed
// check) is a bug that libFuzzer reports with the input.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/genome/infix.hpp"
#include "common/genome/tree_eval.hpp"

namespace {

using namespace snakebot;

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "genome_reader_fuzz: %s\n", what);
  std::abort();
}

bool same_bits(const Tree& a, const Tree& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.nodes[i].symbol != b.nodes[i].symbol ||
        std::memcmp(&a.nodes[i].value, &b.nodes[i].value, sizeof(double)) != 0)
      return false;
  return true;
}

bool same_value(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

void check_simplifier(const Genome& g) {
  TerminalInputs in;
  in.time = 1.75;
  for (int i = 0; i < kSegmentCount; ++i) {
    in.segment_id[i] = 0.4 * i;
    in.lrf[i] = i % 2 == 0 ? 0.0 : 0.05 * i;
  }
  const Tree h = simplify(g.horizontal);
  const Tree v = simplify(g.vertical, magnitude_bound(g.horizontal));
  in.adf = evaluate(g.horizontal, in);
  const SegmentValues a = evaluate(g.horizontal, in), as = evaluate(h, in);
  const SegmentValues b = evaluate(g.vertical, in), bs = evaluate(v, in);
  for (int i = 0; i < kSegmentCount; ++i)
    if (!same_value(a[i], as[i]) || !same_value(b[i], bs[i])) bug("simplify changed a value");
  if (to_infix(h).empty() || to_infix(g.vertical).empty()) bug("empty infix text");
}

void check(std::string_view xml, const GenomeRules& rules) {
  std::vector<GenomeRecord> records;
  try {
    records = genome_records_from_xml(xml, "fuzz", rules);
  } catch (const InputError&) {
    return;  // rejected with a located message: the expected outcome for most inputs
  }
  for (const GenomeRecord& r : records) {
    if (check_genome(r.genome, rules)) bug("the reader accepted a genome that breaks the rules");
    const std::string text = genome_to_xml(r.genome);
    const Genome back = genome_from_xml(text, "rewritten", rules);
    if (back.lrf != r.genome.lrf || !same_bits(back.horizontal, r.genome.horizontal) ||
        !same_bits(back.vertical, r.genome.vertical))
      bug("round trip changed the genome");
    check_simplifier(r.genome);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  check(xml, GenomeRules{Sensing::On, {}});
  check(xml, GenomeRules{Sensing::Off, {}});
  return 0;
}
