#include "master/gp_def.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "common/base/errors.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;

GpDef read(const std::string& text) {
  const toml::table t = parse_toml_text(text, "run.toml");
  TableReader root(t, "run.toml");
  TableReader gp = root.sub("gp");
  return read_gp_def(gp);
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GpDef, DefaultsAreThePapersTable1) {
  const GpDef d;
  EXPECT_EQ(d.population_size, 200u);
  EXPECT_EQ(d.tournament_size, 2u);
  EXPECT_EQ(d.elitism, 4u);
  EXPECT_DOUBLE_EQ(d.selection_ratio, 0.1);
  EXPECT_DOUBLE_EQ(d.reproduction_ratio, 0.9);
  EXPECT_DOUBLE_EQ(d.mutation_rate, 0.01);
  EXPECT_DOUBLE_EQ(d.constant_min, 0.0);
  EXPECT_DOUBLE_EQ(d.constant_max, 2.0);
  EXPECT_EQ(d.pool_size, 6u);
}

TEST(GpDef, AnEmptyTableGivesTheDefaults) {
  const GpDef d = read("");
  const GpDef e;
  EXPECT_EQ(d.population_size, e.population_size);
  EXPECT_EQ(d.limits.max_depth, e.limits.max_depth);
  EXPECT_EQ(d.sensorless_limits.max_size, e.sensorless_limits.max_size);
  EXPECT_EQ(d.gt_seed_assignment, SeedAssignment::RoundRobin);
}

TEST(GpDef, ReadsEveryKey) {
  const GpDef d = read(
      "[gp]\npopulation_size = 50\ntournament_size = 3\nelitism = 2\nselection_ratio = 0.25\n"
      "reproduction_ratio = 0.75\nmutation_rate = 0.2\ninit_min_depth = 3\ninit_max_depth = 5\n"
      "mutation_max_depth = 3\nfunction_point_bias = 0.5\nconstant_min = -1\nconstant_max = 1\n"
      "max_depth = 30\nmax_size = 800\nsensorless_max_depth = 20\nsensorless_max_size = 300\n"
      "max_attempts = 3\npool_size = 4\ngt_control_depth = 1\ngt_seed_assignment = \"random\"\n");
  EXPECT_EQ(d.population_size, 50u);
  EXPECT_EQ(d.tournament_size, 3u);
  EXPECT_EQ(d.elitism, 2u);
  EXPECT_DOUBLE_EQ(d.selection_ratio, 0.25);
  EXPECT_DOUBLE_EQ(d.reproduction_ratio, 0.75);
  EXPECT_DOUBLE_EQ(d.mutation_rate, 0.2);
  EXPECT_EQ(d.init_min_depth, 3);
  EXPECT_EQ(d.init_max_depth, 5);
  EXPECT_EQ(d.mutation_max_depth, 3);
  EXPECT_DOUBLE_EQ(d.function_point_bias, 0.5);
  EXPECT_DOUBLE_EQ(d.constant_min, -1.0);
  EXPECT_DOUBLE_EQ(d.constant_max, 1.0);
  EXPECT_EQ(d.limits.max_depth, 30);
  EXPECT_EQ(d.limits.max_size, 800u);
  EXPECT_EQ(d.sensorless_limits.max_depth, 20);
  EXPECT_EQ(d.sensorless_limits.max_size, 300u);
  EXPECT_EQ(d.max_attempts, 3);
  EXPECT_EQ(d.pool_size, 4u);
  EXPECT_EQ(d.gt_control_depth, 1);
  EXPECT_EQ(d.gt_seed_assignment, SeedAssignment::Random);
}

TEST(GpDef, OutOfRangeNamesTheKeyAndLine) {
  const std::string e = error_of("[gp]\n\nmutation_rate = 1.5\n");
  EXPECT_THAT(e, HasSubstr("run.toml:3"));
  EXPECT_THAT(e, HasSubstr("gp.mutation_rate"));
  EXPECT_THAT(e, HasSubstr("out of range"));
  EXPECT_THAT(error_of("[gp]\npopulation_size = 1\n"), HasSubstr("gp.population_size"));
  EXPECT_THAT(error_of("[gp]\ntournament_size = \"two\"\n"), HasSubstr("must be an integer"));
}

TEST(GpDef, UnknownKeyIsAnError) {
  EXPECT_THAT(error_of("[gp]\nmutaton_rate = 0.1\n"), HasSubstr("unknown key \"gp.mutaton_rate\""));
}

TEST(GpDef, RatiosMustSumToOne) {
  const std::string e = error_of("[gp]\nselection_ratio = 0.2\n");
  EXPECT_THAT(e, HasSubstr("gp.reproduction_ratio"));
  EXPECT_THAT(e, HasSubstr("must be 1"));
  EXPECT_EQ(error_of("[gp]\nselection_ratio = 0.2\nreproduction_ratio = 0.8\n"), "");
  // Each value with where it came from, and the fix on the one of less precedence.
  EXPECT_EQ(e,
            "run.toml:2: gp.selection_ratio + gp.reproduction_ratio must be 1 (the two ways of "
            "making an offspring), not 1.1: gp.selection_ratio = 0.2 (run.toml:2), "
            "gp.reproduction_ratio = 0.9 (default); add --set gp.reproduction_ratio=0.8");
  EXPECT_THAT(error_of("[gp]\nreproduction_ratio = 0.5\n"),
              HasSubstr("add --set gp.selection_ratio=0.5"));
}

TEST(GpDef, ConsistencyChecks) {
  EXPECT_THAT(error_of("[gp]\npopulation_size = 10\nelitism = 10\npool_size = 2\n"),
              HasSubstr("gp.elitism"));
  EXPECT_THAT(error_of("[gp]\ninit_min_depth = 5\ninit_max_depth = 4\n"),
              HasSubstr("gp.init_max_depth"));
  // A full tree of depth 9 has 511 nodes: more than the stage-1 size limit.
  EXPECT_THAT(error_of("[gp]\ninit_max_depth = 9\n"), HasSubstr("sensorless_max_size"));
  EXPECT_THAT(error_of("[gp]\nconstant_min = 3\n"), HasSubstr("gp.constant_max"));
  EXPECT_EQ(error_of("[gp]\npopulation_size = 5\nelitism = 1\n"),
            "run.toml:2: gp.pool_size must not exceed gp.population_size: gp.pool_size = 6 "
            "(default), gp.population_size = 5 (run.toml:2); add --set gp.pool_size=5");
  EXPECT_EQ(error_of("[gp]\npopulation_size = 4\n"),
            "run.toml:2: gp.elitism must be below gp.population_size: gp.elitism = 4 (default), "
            "gp.population_size = 4 (run.toml:2); add --set gp.elitism=3");
  EXPECT_THAT(error_of("[gp]\ngt_seed_assignment = \"cyclic\"\n"),
              HasSubstr("must be one of round_robin, random"));
}

TEST(GpDef, StageTwoLimitsMustLeaveRoomForGt) {
  // Stage-1 trees of depth 17 give a preserving C(A, B) of depth 20: a limit of 19 cannot hold it.
  EXPECT_THAT(error_of("[gp]\nmax_depth = 19\n"), HasSubstr("leaves no room for GT"));
  EXPECT_EQ(error_of("[gp]\nmax_depth = 20\n"), "");
  // 2 * 250 + 2 + 3 + 2 (the LRF gate) = 507 nodes.
  EXPECT_THAT(error_of("[gp]\nmax_size = 506\n"), HasSubstr("gp.max_size"));
  EXPECT_EQ(error_of("[gp]\nmax_size = 507\n"), "");
  // The literal construction has no gate: 505 nodes and 19 levels suffice.
  EXPECT_EQ(error_of("[gp]\ngt_construction = \"literal\"\nmax_size = 505\nmax_depth = 19\n"), "");
  EXPECT_THAT(error_of("[gp]\ngt_construction = \"literal\"\nmax_size = 504\n"),
              HasSubstr("gp.max_size"));
}

TEST(GpDef, GtConstructionIsAChoice) {
  EXPECT_EQ(GpDef{}.gt_construction, GtConstruction::Preserving);
  EXPECT_THAT(error_of("[gp]\ngt_construction = \"gated\"\n"), HasSubstr("gp.gt_construction"));
  EXPECT_EQ(gt_construction_name(GtConstruction::Preserving), "preserving");
  EXPECT_EQ(gt_construction_name(GtConstruction::Literal), "literal");
}

TEST(GpDef, GtTreeBound) {
  const TreeLimits seed{.max_depth = 10, .max_size = 100};
  const TreeLimits with_r = gt_tree_bound(seed, 2, GtConstruction::Literal);
  EXPECT_EQ(with_r.max_depth, 12);
  EXPECT_EQ(with_r.max_size, 205u);
  const TreeLimits bare = gt_tree_bound(seed, 0, GtConstruction::Literal);
  EXPECT_EQ(bare.max_depth, 11);
  EXPECT_EQ(bare.max_size, 201u);
  // A deep control subtree can be deeper than the seed.
  EXPECT_EQ(gt_tree_bound(TreeLimits{.max_depth = 2, .max_size = 3}, 5, GtConstruction::Literal)
                .max_depth,
            7);
  // The preserving gate (mul, lrf) adds one level and two nodes.
  const TreeLimits gated = gt_tree_bound(seed, 2, GtConstruction::Preserving);
  EXPECT_EQ(gated.max_depth, 13);
  EXPECT_EQ(gated.max_size, 207u);
  const TreeLimits gated_bare = gt_tree_bound(seed, 0, GtConstruction::Preserving);
  EXPECT_EQ(gated_bare.max_depth, 12);
  EXPECT_EQ(gated_bare.max_size, 203u);
}

TEST(GpDef, LimitsFollowSensing) {
  const GpDef d;
  EXPECT_EQ(&limits_for(d, Sensing::On), &d.limits);
  EXPECT_EQ(&limits_for(d, Sensing::Off), &d.sensorless_limits);
}

}  // namespace
}  // namespace snakebot
