#include "master/seeding.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/base/errors.hpp"
#include "common/genome/tree_eval.hpp"
#include "master/initialisation.hpp"
#include "master/primitives.hpp"

namespace snakebot {
namespace {

// A stage-1-like pool: six distinct sensorless genomes of some size.
std::vector<Genome> make_pool(const GpDef& def, std::uint64_t seed = 11) {
  std::vector<Genome> pool;
  Rng rng(seed);
  while (pool.size() < 6) {
    Genome g = random_genome(Sensing::Off, RampSlot{5, InitMethod::Grow}, def, rng);
    if (g.horizontal.size() >= 5 && g.vertical.size() >= 5) pool.push_back(std::move(g));
  }
  return pool;
}

Tree slice(const Tree& t, std::size_t begin, std::size_t end) {
  Tree s;
  s.nodes.assign(t.nodes.begin() + static_cast<long>(begin),
                 t.nodes.begin() + static_cast<long>(end));
  return s;
}

// The parts of a GT tree, given the seed tree it was built from and its construction:
// preserving f(A, mul(LRF, g(R, B))), literal f(A, g(R, B)).
struct GtParts {
  Node f, gate, gate_lrf, g;
  Tree a, r, b;
};
GtParts split(const Tree& gt, const Tree& seed, GtConstruction c = GtConstruction::Preserving) {
  GtParts p;
  p.f = gt.nodes[0];
  const std::size_t a_end = gt.subtree_end(1);
  p.a = slice(gt, 1, a_end);
  std::size_t at = a_end;
  if (c == GtConstruction::Preserving) {
    p.gate = gt.nodes[at++];
    p.gate_lrf = gt.nodes[at++];
  }
  p.g = gt.nodes[at];
  const std::size_t r_end = gt.subtree_end(at + 1);
  p.r = slice(gt, at + 1, r_end);
  p.b = slice(gt, r_end, gt.size());
  EXPECT_EQ(p.b.size(), seed.size());
  return p;
}

// Equal values, a NaN equal to a NaN (the seed's own NaN is kept, not a GT artefact).
bool same_value(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

bool differs_at_every_node(const Tree& b, const Tree& s) {
  if (b.size() != s.size()) return false;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (arity(b.nodes[i].symbol) != arity(s.nodes[i].symbol) ||
        b.nodes[i].symbol == s.nodes[i].symbol)
      return false;
  return true;
}

TEST(Seeding, ApproachNamesRoundTrip) {
  for (Approach a : {Approach::Canonical, Approach::Seeding, Approach::Gt})
    EXPECT_EQ(approach_from_name(approach_name(a)), a);
  EXPECT_FALSE(approach_from_name("typical").has_value());
}

TEST(Seeding, BestGenomesAreTheFittestBestFirst) {
  const GpDef def;
  std::vector<Genome> pop;
  for (std::size_t i = 0; i < 10; ++i)
    pop.push_back(initial_individual(def, Sensing::Off, 1, Stage::Locomotion, i));
  const std::vector<double> f = {5, 1, 9, 3, 7, 0, 8, 2, 6, 4};
  const auto best = best_genomes(pop, f, 3);
  ASSERT_EQ(best.size(), 3u);
  EXPECT_EQ(best[0], pop[2]);
  EXPECT_EQ(best[1], pop[6]);
  EXPECT_EQ(best[2], pop[4]);
}

// A population with copies (elites, tournament copies): the pool holds each genotype once.
TEST(Seeding, BestGenomesAreDistinctGenotypes) {
  const GpDef def;
  std::vector<Genome> pop;
  for (std::size_t i = 0; i < 4; ++i)
    pop.push_back(initial_individual(def, Sensing::Off, 1, Stage::Locomotion, i));
  // pop[0] three times, pop[1] twice: 0 1 0 2 1 0 3 (copies score alike)
  const std::vector<Genome> with_copies = {pop[0], pop[1], pop[0], pop[2], pop[1], pop[0], pop[3]};
  const std::vector<double> f = {9, 7, 9, 5, 7, 9, 1};
  EXPECT_EQ(best_distinct_indices(with_copies, f, 3), (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_EQ(best_genomes(with_copies, f, 3), (std::vector<Genome>{pop[0], pop[1], pop[2]}));
  // Fewer distinct genomes than asked for: all of them, best first.
  EXPECT_EQ(best_genomes(with_copies, f, 6), (std::vector<Genome>{pop[0], pop[1], pop[2], pop[3]}));
  const std::vector<Genome> clones(5, pop[2]);
  EXPECT_EQ(best_distinct_indices(clones, {1, 2, 3, 3, 0}, 6), (std::vector<std::size_t>{2}));
  EXPECT_EQ(first_distinct(with_copies, 6), (std::vector<Genome>{pop[0], pop[1], pop[2], pop[3]}));
  EXPECT_EQ(first_distinct(with_copies, 2), (std::vector<Genome>{pop[0], pop[1]}));
}

TEST(Seeding, CanonicalIsAllRandomAndStageOneHasNoLrf) {
  const GpDef def;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto pop =
        initial_population(Approach::Canonical, {}, def, Sensing::Off, seed, Stage::Locomotion);
    ASSERT_EQ(pop.size(), def.population_size);
    for (const Genome& g : pop)
      EXPECT_EQ(violation(g, Sensing::Off, def.sensorless_limits), "");
    std::size_t same_as_next = 0;
    for (std::size_t i = 0; i + 1 < pop.size(); ++i)
      same_as_next += pop[i] == pop[i + 1];
    EXPECT_EQ(same_as_next, 0u);
  }
}

TEST(Seeding, TypicalSeedingCopiesExactlyTheSixBest) {
  const GpDef def;
  std::vector<Genome> pool = make_pool(def);
  // A longer pool: only its first pool_size (the best) are used.
  pool.push_back(initial_individual(def, Sensing::Off, 99, Stage::Locomotion, 0));
  const auto pop = initial_population(Approach::Seeding, pool, def, Sensing::On, 5, Stage::Sensing);
  ASSERT_EQ(pop.size(), def.population_size);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(pop[i], pool[i]);
  for (std::size_t i = 6; i < pop.size(); ++i) {
    for (const Genome& s : pool)
      EXPECT_NE(pop[i], s);
    EXPECT_EQ(pop[i], initial_individual(def, Sensing::On, 5, Stage::Sensing, i));
    EXPECT_EQ(violation(pop[i], Sensing::On, def.limits), "");
  }
}

TEST(Seeding, SeededApproachesNeedAPool) {
  const GpDef def;
  EXPECT_THROW(initial_population(Approach::Seeding, {}, def, Sensing::On, 1, Stage::Sensing),
               InputError);
  EXPECT_THROW(initial_population(Approach::Gt, {}, def, Sensing::On, 1, Stage::Sensing),
               InputError);
}

// Both constructions: A intact, B the seed's shape mutated at every node, C random per individual.
void expect_gt_structure(GtConstruction construction) {
  GpDef def;
  def.gt_construction = construction;
  const std::vector<Genome> pool = make_pool(def);
  const auto pop = initial_population(Approach::Gt, pool, def, Sensing::On, 21, Stage::Sensing);
  ASSERT_EQ(pop.size(), def.population_size);
  // The six best are copied in as elites.
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(pop[i], pool[i]);
  std::set<std::string> controls;
  std::set<std::array<std::uint8_t, 3>> chromosomes;
  std::set<Symbol> roots;
  std::size_t lrf_in_b = 0;
  for (std::size_t i = 6; i < pop.size(); ++i) {
    const Genome& g = pop[i];
    const Genome& s = pool[(i - 6) % 6];  // round robin
    EXPECT_EQ(violation(g, Sensing::On, def.limits), "") << i;
    std::string control;
    for (TreeRole role : {TreeRole::Horizontal, TreeRole::Vertical}) {
      const Tree& t = g.tree(role);
      const Tree& seed = s.tree(role);
      ASSERT_TRUE(t.well_formed());
      const GtParts p = split(t, seed, construction);
      EXPECT_EQ(arity(p.f.symbol), 2);
      roots.insert(p.f.symbol);
      if (construction == GtConstruction::Preserving) {
        // f(A, 0) = A: f is + or -, and the second operand is LRF times the rest.
        EXPECT_TRUE(p.f.symbol == Symbol::Add || p.f.symbol == Symbol::Sub) << i;
        EXPECT_EQ(p.gate.symbol, Symbol::Mul);
        EXPECT_EQ(p.gate_lrf.symbol, Symbol::Lrf);
      }
      // C: g binary and a random subtree R of at most gt_control_depth levels.
      EXPECT_EQ(arity(p.g.symbol), 2);
      EXPECT_TRUE(p.r.well_formed());
      EXPECT_LE(p.r.depth(), def.gt_control_depth);
      // A: the seed's tree intact.
      EXPECT_EQ(p.a, seed);
      // B: the seed's shape, every node different.
      EXPECT_TRUE(differs_at_every_node(p.b, seed)) << i;
      lrf_in_b += p.b.contains(Symbol::Lrf);
      control += std::string(symbol_name(p.f.symbol)) + std::string(symbol_name(p.g.symbol));
      for (const Node& n : p.r.nodes)
        control += std::string(symbol_name(n.symbol)) + std::to_string(n.value);
      control += "|";
    }
    EXPECT_FALSE(g.horizontal.contains(Symbol::Adf));
    controls.insert(control);
    chromosomes.insert(g.lrf.alleles);
  }
  // C and the chromosome are random: (nearly) every individual has its own.
  EXPECT_GT(controls.size(), 180u);
  EXPECT_GT(chromosomes.size(), 185u);
  EXPECT_GT(lrf_in_b, 100u);  // the transposon draws from the stage-2 sets
  EXPECT_EQ(roots.size(), construction == GtConstruction::Preserving ? 2u : 4u);
}

TEST(Seeding, PreservingGtGatesAMutatedCloneByTheLrfOverAnIntactSeed) {
  expect_gt_structure(GtConstruction::Preserving);
}

TEST(Seeding, LiteralGtBuildsControlGeneOverIntactSeedAndMutatedClone) {
  expect_gt_structure(GtConstruction::Literal);
}

// The property the preserving construction exists for, at the level of the trees: wherever the
// LRF reads 0, every GT tree's value is its seed's, bit for bit (the ADF included: the vertical
// tree's ADF is the GT horizontal tree's value, which is then the seed's); where it does not,
// the trees differ.
TEST(Seeding, PreservingGtEqualsItsSeedWhereTheLrfReadsZero) {
  const GpDef def;
  const std::vector<Genome> pool = make_pool(def, 5);
  const auto pop = initial_population(Approach::Gt, pool, def, Sensing::On, 8, Stage::Sensing);
  std::size_t differ_when_sensing = 0;
  for (std::size_t i = 6; i < pop.size(); ++i) {
    const Genome& g = pop[i];
    const Genome& seed = pool[(i - 6) % 6];
    for (double t : {0.0, 0.37, 5.1, 15.96}) {
      TerminalInputs in;
      in.time = 3.5 * 3.141592653589793 * t;
      for (int k = 0; k < kSegmentCount; ++k)
        in.segment_id[k] = 0.55 * k;
      in.lrf.setZero();
      in.adf.setZero();
      const SegmentValues seed_h = evaluate(seed.horizontal, in);
      const SegmentValues gt_h = evaluate(g.horizontal, in);
      in.adf = seed_h;
      const SegmentValues seed_v = evaluate(seed.vertical, in);
      in.adf = gt_h;
      const SegmentValues gt_v = evaluate(g.vertical, in);
      for (int k = 0; k < kSegmentCount; ++k) {
        EXPECT_TRUE(same_value(gt_h[k], seed_h[k]))
            << "individual " << i << " t " << t << " segment " << k;
        EXPECT_TRUE(same_value(gt_v[k], seed_v[k]))
            << "individual " << i << " t " << t << " segment " << k;
      }
      // An LRF that sees something at every segment.
      for (int k = 0; k < kSegmentCount; ++k)
        in.lrf[k] = 0.3 + 0.04 * k;
      in.adf.setZero();
      const SegmentValues sensing_h = evaluate(g.horizontal, in);
      for (int k = 0; k < kSegmentCount; ++k)
        if (!same_value(sensing_h[k], seed_h[k])) {
          ++differ_when_sensing;
          break;
        }
    }
  }
  // Nearly every individual's horizontal tree reacts to a reading (B or g can cancel, rarely).
  EXPECT_GT(differ_when_sensing, 4u * 150u);
}

TEST(Seeding, GtWithoutControlSubtreeIsAFunctionOverAAndB) {
  for (GtConstruction c : {GtConstruction::Literal, GtConstruction::Preserving}) {
    GpDef def;
    def.gt_control_depth = 0;
    def.gt_construction = c;
    const std::size_t gate = c == GtConstruction::Preserving ? 2 : 0;
    const std::vector<Genome> pool = make_pool(def);
    Rng rng(3);
    for (int k = 0; k < 50; ++k) {
      const Tree& seed = pool[static_cast<std::size_t>(k) % 6].vertical;
      const Tree t = gt_tree(seed, TreeRole::Vertical, Sensing::On, def, rng);
      ASSERT_EQ(t.size(), 2 * seed.size() + 1 + gate);
      EXPECT_EQ(arity(t.nodes[0].symbol), 2);
      EXPECT_EQ(slice(t, 1, 1 + seed.size()), seed);
      if (gate > 0) {
        EXPECT_EQ(t.nodes[1 + seed.size()].symbol, Symbol::Mul);
        EXPECT_EQ(t.nodes[2 + seed.size()].symbol, Symbol::Lrf);
      }
      EXPECT_TRUE(differs_at_every_node(slice(t, 1 + seed.size() + gate, t.size()), seed));
    }
  }
}

TEST(Seeding, PreservingGtNeedsSensing) {
  const GpDef def;
  const std::vector<Genome> pool = make_pool(def);
  Rng rng(1);
  EXPECT_THROW(gt_tree(pool[0].horizontal, TreeRole::Horizontal, Sensing::Off, def, rng),
               InputError);
}

TEST(Seeding, RandomSeedAssignmentUsesEverySeed) {
  GpDef def;
  def.gt_seed_assignment = SeedAssignment::Random;
  const std::vector<Genome> pool = make_pool(def);
  const auto pop = initial_population(Approach::Gt, pool, def, Sensing::On, 4, Stage::Sensing);
  std::array<int, 6> uses{};
  for (std::size_t i = 6; i < pop.size(); ++i) {
    int found = 0;
    for (std::size_t s = 0; s < 6; ++s) {
      const Tree& h = pop[i].horizontal;
      const Tree a = slice(h, 1, h.subtree_end(1));
      if (a == pool[s].horizontal) {
        ++uses[s];
        ++found;
      }
    }
    EXPECT_EQ(found, 1);
  }
  for (int n : uses)
    EXPECT_GT(n, 10);
}

TEST(Seeding, SameSeedSamePopulationDifferentSeedDifferent) {
  const GpDef def;
  const std::vector<Genome> pool = make_pool(def);
  for (Approach a : {Approach::Canonical, Approach::Seeding, Approach::Gt}) {
    const auto p1 = initial_population(a, pool, def, Sensing::On, 77, Stage::Sensing);
    const auto p2 = initial_population(a, pool, def, Sensing::On, 77, Stage::Sensing);
    const auto p3 = initial_population(a, pool, def, Sensing::On, 78, Stage::Sensing);
    EXPECT_EQ(p1, p2);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < p1.size(); ++i)
      differ += p1[i] != p3[i];
    EXPECT_EQ(differ, a == Approach::Canonical ? p1.size() : p1.size() - 6);
  }
}

TEST(Seeding, AGtSeedTooLargeForTheLimitsIsAnError) {
  const GpDef def;
  Rng rng(9);
  Tree big;
  while (big.size() <= def.limits.max_size / 2)
    big = random_tree(TreeRole::Horizontal, Sensing::Off, 12, InitMethod::Full, def, rng);
  try {
    gt_tree(big, TreeRole::Horizontal, Sensing::On, def, rng);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("too large for GT"));
  }
}

}  // namespace
}  // namespace snakebot
