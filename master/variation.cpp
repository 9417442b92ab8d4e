#include "master/variation.hpp"

#include <vector>

#include "master/initialisation.hpp"
#include "master/primitives.hpp"

namespace snakebot {

namespace {
TreeRole role_of(Component c) {
  return c == Component::Horizontal ? TreeRole::Horizontal : TreeRole::Vertical;
}

// A uniformly random symbol of `set` other than `old` (the set holds `old` and at least one more).
Symbol other_symbol(std::span<const Symbol> set, Symbol old, Rng& rng) {
  std::vector<Symbol> others;
  others.reserve(set.size());
  for (Symbol s : set)
    if (s != old) others.push_back(s);
  return others[uniform_index(rng, others.size())];
}
}  // namespace

Component pick_component(Sensing sensing, Rng& rng) {
  if (sensing == Sensing::On) return static_cast<Component>(uniform_index(rng, 3));
  return uniform_index(rng, 2) == 0 ? Component::Horizontal : Component::Vertical;
}

std::size_t pick_point(const Tree& t, double function_bias, Rng& rng) {
  std::size_t functions = 0;
  for (const Node& n : t.nodes)
    functions += is_terminal(n.symbol) ? 0 : 1;
  const std::size_t terminals = t.size() - functions;
  const bool want_function = functions > 0 && (terminals == 0 || bernoulli(rng, function_bias));
  // The k-th node of the wanted kind, in prefix order.
  std::size_t k = uniform_index(rng, want_function ? functions : terminals);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (is_terminal(t.nodes[i].symbol) == want_function) continue;
    if (k == 0) return i;
    --k;
  }
  return 0;  // unreachable for a well-formed tree
}

Tree replace_subtree(const Tree& t, std::size_t at, const Node* first, const Node* last) {
  const std::size_t end = t.subtree_end(at);
  Tree out;
  out.nodes.reserve(t.size() - (end - at) + static_cast<std::size_t>(last - first));
  out.nodes.insert(out.nodes.end(), t.nodes.begin(), t.nodes.begin() + static_cast<long>(at));
  out.nodes.insert(out.nodes.end(), first, last);
  out.nodes.insert(out.nodes.end(), t.nodes.begin() + static_cast<long>(end), t.nodes.end());
  return out;
}

bool within(const Tree& t, const TreeLimits& limits) {
  return t.size() <= limits.max_size && t.depth() <= limits.max_depth;
}

VariationResult crossover(const Genome& a, const Genome& b, Sensing sensing, const GpDef& def,
                          Rng& rng) {
  VariationResult r{a, pick_component(sensing, rng)};
  if (r.component == Component::Lrf) {
    const std::size_t cut = 1 + uniform_index(rng, 2);
    for (std::size_t i = cut; i < r.child.lrf.alleles.size(); ++i)
      r.child.lrf.alleles[i] = b.lrf.alleles[i];
    return r;
  }
  const TreeRole role = role_of(r.component);
  const Tree& ta = a.tree(role);
  const Tree& tb = b.tree(role);
  const TreeLimits& limits = limits_for(def, sensing);
  for (int attempt = 0; attempt < def.max_attempts; ++attempt) {
    const std::size_t pa = pick_point(ta, def.function_point_bias, rng);
    const std::size_t pb = pick_point(tb, def.function_point_bias, rng);
    const std::size_t removed = ta.subtree_end(pa) - pa;
    const std::size_t added = tb.subtree_end(pb) - pb;
    // Check the size before building the tree; the depth needs the tree.
    if (ta.size() - removed + added <= limits.max_size) {
      Tree child = replace_subtree(ta, pa, tb.nodes.data() + pb, tb.nodes.data() + pb + added);
      if (child.depth() <= limits.max_depth) {
        r.child.tree(role) = std::move(child);
        return r;
      }
    }
    ++r.rejected_attempts;
  }
  r.gave_up = true;
  return r;
}

VariationResult mutate(const Genome& parent, Sensing sensing, const GpDef& def, Rng& rng) {
  VariationResult r{parent, pick_component(sensing, rng)};
  if (r.component == Component::Lrf) {
    auto& allele = r.child.lrf.alleles[uniform_index(rng, 3)];
    allele = static_cast<std::uint8_t>((allele + 1 + uniform_index(rng, 255)) % 256);
    return r;
  }
  const TreeRole role = role_of(r.component);
  const Tree& t = parent.tree(role);
  const TreeLimits& limits = limits_for(def, sensing);
  std::vector<Node> grown;
  for (int attempt = 0; attempt < def.max_attempts; ++attempt) {
    const std::size_t p = pick_point(t, def.function_point_bias, rng);
    grown.clear();
    append_random_tree(grown, role, sensing, def.mutation_max_depth, InitMethod::Grow, false, def,
                       rng);
    Tree child = replace_subtree(t, p, grown.data(), grown.data() + grown.size());
    if (within(child, limits)) {
      r.child.tree(role) = std::move(child);
      return r;
    }
    ++r.rejected_attempts;
  }
  r.gave_up = true;
  return r;
}

Tree mutate_every_node(const Tree& t, TreeRole role, Sensing sensing, const GpDef& def, Rng& rng) {
  Tree out = t;
  const auto terminals = terminal_set(role, sensing);
  for (Node& n : out.nodes) {
    const int k = arity(n.symbol);
    if (k == 0) {
      n.symbol = other_symbol(terminals, n.symbol, rng);
      n.value =
          n.symbol == Symbol::Constant ? uniform(rng, def.constant_min, def.constant_max) : 0.0;
    } else {
      n.symbol = other_symbol(functions_of_arity(k), n.symbol, rng);
      n.value = 0.0;
    }
  }
  return out;
}

}  // namespace snakebot
