#include "master/variation.hpp"

#include <gtest/gtest.h>

#include "master/initialisation.hpp"
#include "master/primitives.hpp"

namespace snakebot {
namespace {

// True if `child` is `parent` with the subtree at one point replaced by one complete subtree
// satisfying `ok`.
template <class Ok>
bool one_subtree_replaced(const Tree& parent, const Tree& child, Ok ok) {
  for (std::size_t p = 0; p < parent.size(); ++p) {
    const std::size_t end = parent.subtree_end(p);
    const std::size_t tail = parent.size() - end;
    if (child.size() < p + tail + 1) continue;
    if (!std::equal(parent.nodes.begin(), parent.nodes.begin() + static_cast<long>(p),
                    child.nodes.begin()))
      continue;
    if (!std::equal(parent.nodes.end() - static_cast<long>(tail), parent.nodes.end(),
                    child.nodes.end() - static_cast<long>(tail)))
      continue;
    Tree middle;
    middle.nodes.assign(child.nodes.begin() + static_cast<long>(p),
                        child.nodes.end() - static_cast<long>(tail));
    if (middle.well_formed() && ok(middle)) return true;
  }
  return false;
}

bool is_subtree_of(const Tree& sub, const Tree& t) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t.subtree_end(i) - i == sub.size() &&
        std::equal(sub.nodes.begin(), sub.nodes.end(), t.nodes.begin() + static_cast<long>(i)))
      return true;
  return false;
}

Genome random_parent(const GpDef& def, Sensing sensing, Rng& rng, int max_depth = 6) {
  const int depth =
      2 + static_cast<int>(uniform_index(rng, static_cast<std::uint64_t>(max_depth - 1)));
  return random_genome(sensing, RampSlot{depth, InitMethod::Grow}, def, rng);
}

TEST(Variation, PickComponentIsUniformOverWhatIsExpressed) {
  Rng rng(1);
  std::array<int, 3> on{};
  std::array<int, 3> off{};
  for (int k = 0; k < 30000; ++k) {
    ++on[static_cast<std::size_t>(pick_component(Sensing::On, rng))];
    ++off[static_cast<std::size_t>(pick_component(Sensing::Off, rng))];
  }
  for (int n : on)
    EXPECT_NEAR(n, 10000, 400);
  EXPECT_EQ(off[0], 0);
  EXPECT_NEAR(off[1], 15000, 400);
}

TEST(Variation, PickPointFollowsTheFunctionBias) {
  const Tree t{{{Symbol::Add}, {Symbol::Sin}, {Symbol::Time}, {Symbol::Pi}}};  // 2 functions
  Rng rng(2);
  int functions = 0;
  for (int k = 0; k < 20000; ++k)
    functions += is_terminal(t.nodes[pick_point(t, 0.9, rng)].symbol) ? 0 : 1;
  EXPECT_NEAR(functions / 20000.0, 0.9, 0.01);
  const Tree leaf{{{Symbol::Pi}}};
  EXPECT_EQ(pick_point(leaf, 0.9, rng), 0u);
}

TEST(Variation, CrossoverChangesOnePointOfOneComponent) {
  const GpDef def;
  Rng rng(3);
  std::array<int, 3> seen{};
  for (int k = 0; k < 600; ++k) {
    const Genome a = random_parent(def, Sensing::On, rng);
    const Genome b = random_parent(def, Sensing::On, rng);
    const VariationResult r = crossover(a, b, Sensing::On, def, rng);
    ASSERT_FALSE(r.gave_up);
    ++seen[static_cast<std::size_t>(r.component)];
    if (r.component == Component::Lrf) {
      EXPECT_EQ(r.child.horizontal, a.horizontal);
      EXPECT_EQ(r.child.vertical, a.vertical);
      // One point: alleles [0, cut) from a, [cut, 3) from b, cut in 1..2.
      bool one_point = false;
      for (std::size_t cut = 1; cut <= 2; ++cut) {
        bool match = true;
        for (std::size_t i = 0; i < 3; ++i)
          match = match && r.child.lrf.alleles[i] == (i < cut ? a : b).lrf.alleles[i];
        one_point = one_point || match;
      }
      EXPECT_TRUE(one_point);
      continue;
    }
    const TreeRole role =
        r.component == Component::Horizontal ? TreeRole::Horizontal : TreeRole::Vertical;
    const TreeRole other = role == TreeRole::Horizontal ? TreeRole::Vertical : TreeRole::Horizontal;
    EXPECT_EQ(r.child.lrf, a.lrf);
    EXPECT_EQ(r.child.tree(other), a.tree(other));
    // The inserted material is a whole subtree of b's tree of the same role.
    EXPECT_TRUE(one_subtree_replaced(a.tree(role), r.child.tree(role), [&](const Tree& m) {
      return is_subtree_of(m, b.tree(role));
    }));
  }
  for (int n : seen)
    EXPECT_GT(n, 150);
}

TEST(Variation, OperatorsKeepTypingAndLimitsOverManySamples) {
  GpDef def;
  def.limits = TreeLimits{.max_depth = 7, .max_size = 40};
  def.sensorless_limits = TreeLimits{.max_depth = 6, .max_size = 30};
  // One attempt: every rejection becomes a give-up, so the fallback path is exercised too.
  def.max_attempts = 1;
  int gave_up = 0;
  for (Sensing sensing : {Sensing::Off, Sensing::On}) {
    const TreeLimits& limits = limits_for(def, sensing);
    Rng rng(sensing == Sensing::On ? 4 : 5);
    std::vector<Genome> pop;
    for (int k = 0; k < 50; ++k)
      pop.push_back(random_parent(def, sensing, rng, 4));
    // Let the population evolve under the operators alone, so trees press against the limits.
    for (int k = 0; k < 4000; ++k) {
      const Genome& a = pop[uniform_index(rng, pop.size())];
      const Genome& b = pop[uniform_index(rng, pop.size())];
      VariationResult r =
          bernoulli(rng, 0.5) ? crossover(a, b, sensing, def, rng) : mutate(a, sensing, def, rng);
      ASSERT_EQ(violation(r.child, sensing, limits), "");
      if (r.gave_up) {
        ++gave_up;
        EXPECT_EQ(r.child, a);
        EXPECT_EQ(r.rejected_attempts, def.max_attempts);
      }
      pop[uniform_index(rng, pop.size())] = std::move(r.child);
    }
  }
  EXPECT_GT(gave_up, 0);  // the tight limits were really reached
}

TEST(Variation, CrossoverGivesUpAndReturnsTheParentWhenNothingFits) {
  GpDef def;
  def.function_point_bias = 1.0;
  def.sensorless_limits = TreeLimits{.max_depth = 5, .max_size = 2};
  Genome a;
  a.horizontal = Tree{{{Symbol::Sin}, {Symbol::Pi}}};
  a.vertical = a.horizontal;
  Genome b;
  b.horizontal = Tree{{{Symbol::Add}, {Symbol::Time}, {Symbol::Time}}};
  b.vertical = b.horizontal;
  Rng rng(6);
  for (int k = 0; k < 20; ++k) {
    const VariationResult r = crossover(a, b, Sensing::Off, def, rng);
    EXPECT_TRUE(r.gave_up);
    EXPECT_EQ(r.rejected_attempts, def.max_attempts);
    EXPECT_EQ(r.child, a);
  }
}

TEST(Variation, MutationChangesOneAlleleOrOneSubtree) {
  const GpDef def;
  Rng rng(7);
  std::array<int, 3> seen{};
  for (int k = 0; k < 900; ++k) {
    const Genome p = random_parent(def, Sensing::On, rng);
    const VariationResult r = mutate(p, Sensing::On, def, rng);
    ASSERT_FALSE(r.gave_up);
    ++seen[static_cast<std::size_t>(r.component)];
    if (r.component == Component::Lrf) {
      EXPECT_EQ(r.child.horizontal, p.horizontal);
      EXPECT_EQ(r.child.vertical, p.vertical);
      int changed = 0;
      for (std::size_t i = 0; i < 3; ++i)
        changed += r.child.lrf.alleles[i] != p.lrf.alleles[i];
      EXPECT_EQ(changed, 1);
      continue;
    }
    const TreeRole role =
        r.component == Component::Horizontal ? TreeRole::Horizontal : TreeRole::Vertical;
    const TreeRole other = role == TreeRole::Horizontal ? TreeRole::Vertical : TreeRole::Horizontal;
    EXPECT_EQ(r.child.lrf, p.lrf);
    EXPECT_EQ(r.child.tree(other), p.tree(other));
    EXPECT_TRUE(one_subtree_replaced(p.tree(role), r.child.tree(role), [&](const Tree& m) {
      return m.depth() <= def.mutation_max_depth;
    }));
  }
  for (int n : seen)
    EXPECT_GT(n, 230);
}

TEST(Variation, EveryNodeMutationKeepsTheShapeAndChangesEveryNode) {
  const GpDef def;
  Rng rng(8);
  std::size_t lrf = 0;
  for (int k = 0; k < 300; ++k) {
    for (TreeRole role : {TreeRole::Horizontal, TreeRole::Vertical}) {
      const Tree s = random_tree(role, Sensing::Off, 5, InitMethod::Grow, def, rng);
      const Tree m = mutate_every_node(s, role, Sensing::On, def, rng);
      ASSERT_EQ(m.size(), s.size());
      for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(arity(m.nodes[i].symbol), arity(s.nodes[i].symbol));
        EXPECT_NE(m.nodes[i].symbol, s.nodes[i].symbol);
        EXPECT_TRUE(allowed(m.nodes[i].symbol, role, Sensing::On));
      }
      lrf += m.contains(Symbol::Lrf);
    }
  }
  EXPECT_GT(lrf, 200u);  // stage-2 sets: the sensor appears in the transposon
}

}  // namespace
}  // namespace snakebot
