// common/genome/genome_key.cpp: the key evaluation's cache and the hall of fame find genomes by.
// Equal genomes give equal keys, every change to a genome changes its key, a genome read back from
// its XML keeps its key, and the key's text form reads back.
#include "common/genome/genome_key.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "common/base/random.hpp"
#include "common/genome/genome_xml.hpp"
#include "support/random_genome.hpp"

namespace snakebot {
namespace {

GenomeKey key_of(const Genome& g) {
  return genome_key(genome_to_xml(g));
}

// Published FNV-1a 64 test vectors (the checkpoint's digest must stay FNV-1a).
TEST(GenomeKey, Fnv1a64IsTheStandardHash) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

// The key of given bytes is fixed: checkpoints store keys, and a resumed run finds its cached
// trials by them. Its first half is FNV-1a; the second a hash of a different structure.
TEST(GenomeKey, TheKeyOfGivenBytesIsPinned) {
  const std::string text = "<genome version=\"2\"/>";
  EXPECT_EQ(genome_key(text).high, fnv1a64(text));
  EXPECT_EQ(to_hex(genome_key(text)), to_hex(genome_key(std::string(text))));
  EXPECT_EQ(to_hex(genome_key("")), "cbf29ce484222325" + to_hex(genome_key("")).substr(16));
  EXPECT_EQ(to_hex(genome_key(text)), "2d5b961555566ed4a3e2b77016580a43");
  EXPECT_NE(genome_key(text).low, fnv1a64(text));
}

TEST(GenomeKey, EqualGenomesBuiltApartHaveEqualKeys) {
  for (std::uint64_t i = 0; i < 50; ++i) {
    Rng a = derive_rng(11, 0, 0, i, StreamPurpose::Test);
    Rng b = derive_rng(11, 0, 0, i, StreamPurpose::Test);
    const Genome ga = testing::random_genome(a);
    const Genome gb = testing::random_genome(b);
    ASSERT_TRUE(testing::bit_identical(ga, gb));
    EXPECT_EQ(key_of(ga), key_of(gb)) << genome_to_xml(ga);
  }
}

// Reading a genome back from its XML (a checkpoint, a message from a worker) keeps its key, also
// for constants that are hard to write exactly.
TEST(GenomeKey, AGenomeReadBackFromItsXmlKeepsItsKey) {
  for (std::uint64_t i = 0; i < 200; ++i) {
    Rng rng = derive_rng(12, 0, 0, i, StreamPurpose::Test);
    const Genome g = testing::random_genome(rng);
    const std::string xml = genome_to_xml(g);
    const Genome back = genome_from_xml(xml, "round trip");
    EXPECT_EQ(key_of(back), genome_key(xml)) << xml;
    EXPECT_EQ(key_of(genome_from_xml(genome_to_xml(back), "second round trip")), genome_key(xml));
  }
}

// Whether every symbol of `t` is allowed in the tree of `role`.
bool fits(const Tree& t, TreeRole role) {
  for (const Node& n : t.nodes)
    if (!symbol_allowed(n.symbol, role, Sensing::On)) return false;
  return true;
}

// Every variant of `g` that differs in one thing: a node's symbol, the two subtrees of a node
// swapped, a constant's last bit or sign, an LRF allele, the two trees swapped.
struct Variant {
  std::string change;
  Genome genome;
};

std::vector<Variant> one_change_variants(const Genome& g) {
  std::vector<Variant> out;
  for (const TreeRole role : {TreeRole::Horizontal, TreeRole::Vertical}) {
    const Tree& t = g.tree(role);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Node& n = t.nodes[i];
      if (n.symbol == Symbol::Constant) {
        Genome up = g;
        up.tree(role).nodes[i].value = std::nextafter(n.value, INFINITY);
        out.push_back({"last bit of a constant", up});
        Genome negated = g;
        negated.tree(role).nodes[i].value = -n.value;  // 0.0 and -0.0 too
        out.push_back({"sign of a constant", negated});
        continue;
      }
      // Another symbol of the same arity allowed in this tree: the same shape, one node changed.
      for (std::size_t s = 0; s < kSymbolCount; ++s) {
        const auto other = static_cast<Symbol>(s);
        if (other == n.symbol || other == Symbol::Constant || arity(other) != arity(n.symbol) ||
            !symbol_allowed(other, role, Sensing::On))
          continue;
        Genome changed = g;
        changed.tree(role).nodes[i].symbol = other;
        out.push_back({"symbol", changed});
        break;
      }
      // The shape: a binary node's two different subtrees swapped.
      if (arity(n.symbol) == 2) {
        const std::size_t left = i + 1;
        const std::size_t right = t.subtree_end(left);
        const std::size_t end = t.subtree_end(right);
        const std::vector<Node> a(t.nodes.begin() + left, t.nodes.begin() + right);
        const std::vector<Node> b(t.nodes.begin() + right, t.nodes.begin() + end);
        Genome swapped = g;
        std::vector<Node>& nodes = swapped.tree(role).nodes;
        std::copy(b.begin(), b.end(), nodes.begin() + left);
        std::copy(a.begin(), a.end(), nodes.begin() + left + (end - right));
        if (!testing::bit_identical(swapped, g)) out.push_back({"subtrees swapped", swapped});
      }
    }
  }
  for (std::size_t a = 0; a < g.lrf.alleles.size(); ++a) {
    Genome changed = g;
    ++changed.lrf.alleles[a];
    out.push_back({"LRF allele", changed});
  }
  if (!testing::bit_identical(g.horizontal, g.vertical) && fits(g.horizontal, TreeRole::Vertical) &&
      fits(g.vertical, TreeRole::Horizontal)) {
    Genome swapped = g;
    std::swap(swapped.horizontal, swapped.vertical);
    out.push_back({"trees swapped", swapped});
  }
  return out;
}

TEST(GenomeKey, AnyChangeToAGenomeChangesBothHalvesOfItsKey) {
  std::set<std::string> changes;
  for (std::uint64_t i = 0; i < 40; ++i) {
    Rng rng = derive_rng(13, 0, 0, i, StreamPurpose::Test);
    const Genome g = testing::random_genome(rng, 5);
    const GenomeKey k = key_of(g);
    for (const Variant& v : one_change_variants(g)) {
      changes.insert(v.change);
      const GenomeKey kv = key_of(v.genome);
      EXPECT_NE(kv.high, k.high) << v.change << ": " << genome_to_xml(v.genome);
      EXPECT_NE(kv.low, k.low) << v.change << ": " << genome_to_xml(v.genome);
    }
  }
  EXPECT_EQ(changes.size(), 6u);  // every kind of change above occurred
}

TEST(GenomeKey, DistinctGenomesHaveDistinctKeysInEachHalf) {
  std::set<std::string> texts;
  std::set<std::uint64_t> highs, lows;
  for (std::uint64_t i = 0; i < 3000; ++i) {
    Rng rng = derive_rng(14, 0, 0, i, StreamPurpose::Test);
    const std::string xml = genome_to_xml(testing::random_genome(rng, 4));
    if (!texts.insert(xml).second) continue;
    const GenomeKey k = genome_key(xml);
    EXPECT_TRUE(highs.insert(k.high).second) << xml;
    EXPECT_TRUE(lows.insert(k.low).second) << xml;
  }
  EXPECT_GT(texts.size(), 2000u);
}

TEST(GenomeKey, OrdersByTheHighHalfFirst) {
  EXPECT_LT((GenomeKey{0, ~0ULL}), (GenomeKey{1, 0}));
  EXPECT_LT((GenomeKey{1, 0}), (GenomeKey{1, 1}));
  EXPECT_EQ((GenomeKey{2, 3}), (GenomeKey{2, 3}));
}

TEST(GenomeKey, HexIsThirtyTwoLowerCaseDigitsAndReadsBack) {
  EXPECT_EQ(to_hex(GenomeKey{1, 0xabc}),
            "0000000000000001"
            "0000000000000abc");
  EXPECT_EQ(to_hex(GenomeKey{~0ULL, 0}),
            "ffffffffffffffff"
            "0000000000000000");
  Rng rng = derive_rng(15, 0, 0, 0, StreamPurpose::Test);
  for (int i = 0; i < 100; ++i) {
    const GenomeKey k{rng(), rng()};
    const std::string hex = to_hex(k);
    ASSERT_EQ(hex.size(), 32u);
    GenomeKey back;
    ASSERT_TRUE(key_from_hex(hex, back)) << hex;
    EXPECT_EQ(back, k) << hex;
  }
}

TEST(GenomeKey, MalformedHexIsRefused) {
  const std::string good = to_hex(GenomeKey{0x0123456789abcdefULL, 0xfedcba9876543210ULL});
  for (const std::string& bad :
       {std::string(""), good.substr(1), good + "0", std::string("g") + good.substr(1),
        good.substr(0, 31) + "x", good.substr(0, 16) + "+" + good.substr(17),
        std::string("-") + good.substr(1), std::string(" ") + good.substr(1),
        good.substr(0, 16) + std::string(" ") + good.substr(17), std::string("0x") + good.substr(2),
        good.substr(0, 16) + std::string("0x") + good.substr(18)}) {
    GenomeKey k;
    EXPECT_FALSE(key_from_hex(bad, k)) << '"' << bad << '"';
  }
}

}  // namespace
}  // namespace snakebot
