#include "master/gp_def.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/base/name_table.hpp"
#include "common/base/parse_number.hpp"

namespace snakebot {

TreeLimits gt_tree_bound(const TreeLimits& seed, int control_depth, GtConstruction construction) {
  // Literal:    f(A, g(R, B)), or f(A, B) without R: B sits two levels down (one without R) and R
  //             (at most 2^d - 1 nodes when every node is binary) three levels down.
  // Preserving: f(A, mul(LRF, g(R, B))), or f(A, mul(LRF, B)): the gate adds a level and two nodes.
  const int gate_levels = construction == GtConstruction::Preserving ? 1 : 0;
  const std::size_t gate_nodes = construction == GtConstruction::Preserving ? 2 : 0;
  if (control_depth <= 0)
    return TreeLimits{.max_depth = seed.max_depth + 1 + gate_levels,
                      .max_size = 2 * seed.max_size + 1 + gate_nodes};
  const std::size_t r_size = (std::size_t{1} << control_depth) - 1;
  return TreeLimits{.max_depth = std::max(seed.max_depth + 2, 2 + control_depth) + gate_levels,
                    .max_size = 2 * seed.max_size + 2 + r_size + gate_nodes};
}

namespace {
constexpr NameTable<GtConstruction, 2> kGtConstructionNames = {
    {{"preserving", GtConstruction::Preserving}, {"literal", GtConstruction::Literal}}};
constexpr NameTable<SeedAssignment, 2> kSeedAssignmentNames = {
    {{"round_robin", SeedAssignment::RoundRobin}, {"random", SeedAssignment::Random}}};
}  // namespace

std::string_view gt_construction_name(GtConstruction c) {
  return name_of(kGtConstructionNames, c);
}

GpDef read_gp_def(TableReader& t) {
  GpDef d;
  const auto count = [&](std::string_view key, std::size_t fallback, std::int64_t lo,
                         std::int64_t hi) {
    return static_cast<std::size_t>(t.integer(key, static_cast<std::int64_t>(fallback), lo, hi));
  };
  const auto level = [&](std::string_view key, int fallback, std::int64_t lo, std::int64_t hi) {
    return static_cast<int>(t.integer(key, fallback, lo, hi));
  };

  d.population_size = count("population_size", d.population_size, 2, 100000);
  d.tournament_size = count("tournament_size", d.tournament_size, 1, 64);
  d.elitism = count("elitism", d.elitism, 0, 100000);
  if (d.elitism >= d.population_size)
    t.fail_keys({"elitism", "population_size"}, "gp.elitism must be below gp.population_size",
                t.origin("population_size") < t.origin("elitism")
                    ? t.fix_by_setting("population_size", std::to_string(d.elitism + 1))
                    : t.fix_by_setting("elitism", std::to_string(d.population_size - 1)));

  d.selection_ratio = t.real("selection_ratio", d.selection_ratio, 0.0, 1.0);
  d.reproduction_ratio = t.real("reproduction_ratio", d.reproduction_ratio, 0.0, 1.0);
  if (std::abs(d.selection_ratio + d.reproduction_ratio - 1.0) > 1e-9) {
    // The value given with less precedence (the default, or the file under a --set) is the one
    // to change; reproduction_ratio when both came alike.
    const bool change_selection = t.origin("selection_ratio") < t.origin("reproduction_ratio");
    t.fail_keys(
        {"selection_ratio", "reproduction_ratio"},
        "gp.selection_ratio + gp.reproduction_ratio must be 1 (the two ways of making an "
        "offspring), not " +
            format_double(d.selection_ratio + d.reproduction_ratio),
        change_selection
            ? t.fix_by_setting("selection_ratio", format_double(1.0 - d.reproduction_ratio))
            : t.fix_by_setting("reproduction_ratio", format_double(1.0 - d.selection_ratio)));
  }
  d.mutation_rate = t.real("mutation_rate", d.mutation_rate, 0.0, 1.0);

  constexpr TreeLimits kMost = kLargestTreeLimits;
  d.limits.max_depth = level("max_depth", d.limits.max_depth, 2, kMost.max_depth);
  d.limits.max_size =
      count("max_size", d.limits.max_size, 3, static_cast<std::int64_t>(kMost.max_size));
  d.sensorless_limits.max_depth =
      level("sensorless_max_depth", d.sensorless_limits.max_depth, 2, kMost.max_depth);
  d.sensorless_limits.max_size = count("sensorless_max_size", d.sensorless_limits.max_size, 3,
                                       static_cast<std::int64_t>(kMost.max_size));

  d.init_min_depth = level("init_min_depth", d.init_min_depth, 1, 200);
  d.init_max_depth = level("init_max_depth", d.init_max_depth, 1, 200);
  if (d.init_max_depth < d.init_min_depth)
    t.fail("init_max_depth",
           "= " + std::to_string(d.init_max_depth) +
               " must not be below gp.init_min_depth = " + std::to_string(d.init_min_depth));
  // A full binary tree of the largest initial depth must fit the tighter (sensorless) limits.
  const TreeLimits& tight = d.sensorless_limits;
  const double full_size = std::ldexp(1.0, d.init_max_depth) - 1.0;
  if (d.init_max_depth > tight.max_depth || full_size > static_cast<double>(tight.max_size))
    t.fail("init_max_depth", "= " + std::to_string(d.init_max_depth) +
                                 ": a full tree of that depth must fit gp.sensorless_max_depth = " +
                                 std::to_string(tight.max_depth) +
                                 " and gp.sensorless_max_size = " + std::to_string(tight.max_size));
  d.mutation_max_depth = level("mutation_max_depth", d.mutation_max_depth, 1, 200);
  if (d.mutation_max_depth > tight.max_depth)
    t.fail("mutation_max_depth",
           "= " + std::to_string(d.mutation_max_depth) +
               " exceeds gp.sensorless_max_depth = " + std::to_string(tight.max_depth));
  d.function_point_bias = t.real("function_point_bias", d.function_point_bias, 0.0, 1.0);
  d.constant_min = t.real("constant_min", d.constant_min, -1e6, 1e6);
  d.constant_max = t.real("constant_max", d.constant_max, -1e6, 1e6);
  if (d.constant_max < d.constant_min) t.fail("constant_max", "must not be below gp.constant_min");
  d.max_attempts = level("max_attempts", d.max_attempts, 1, 1000);

  d.pool_size = count("pool_size", d.pool_size, 1, 100000);
  if (d.pool_size > d.population_size)
    t.fail_keys({"pool_size", "population_size"}, "gp.pool_size must not exceed gp.population_size",
                t.origin("population_size") < t.origin("pool_size")
                    ? t.fix_by_setting("population_size", std::to_string(d.pool_size))
                    : t.fix_by_setting("pool_size", std::to_string(d.population_size)));
  d.gt_construction = t.choice("gt_construction", d.gt_construction, kGtConstructionNames);
  d.gt_control_depth = level("gt_control_depth", d.gt_control_depth, 0, 10);
  d.gt_seed_assignment = t.choice("gt_seed_assignment", d.gt_seed_assignment, kSeedAssignmentNames);

  // GT builds C(A, B) from stage-1 trees: the largest it can build must fit the stage-2 limits.
  const TreeLimits gt = gt_tree_bound(tight, d.gt_control_depth, d.gt_construction);
  if (gt.max_depth > d.limits.max_depth)
    t.fail("max_depth", "= " + std::to_string(d.limits.max_depth) +
                            " leaves no room for GT: C(A, B) of a stage-1 tree of depth " +
                            std::to_string(tight.max_depth) +
                            " (gp.sensorless_max_depth) reaches " + std::to_string(gt.max_depth));
  if (gt.max_size > d.limits.max_size)
    t.fail("max_size", "= " + std::to_string(d.limits.max_size) +
                           " leaves no room for GT: C(A, B) of a stage-1 tree of " +
                           std::to_string(tight.max_size) +
                           " nodes (gp.sensorless_max_size) reaches " +
                           std::to_string(gt.max_size));

  t.finish();
  return d;
}

}  // namespace snakebot
