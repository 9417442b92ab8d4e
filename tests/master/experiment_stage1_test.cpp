// A design's shared stage 1 (experiment.shared_stage1): the stage-1 runs it adds, the paired
// tasks seeded from their pools, the seeds it leaves alone, its cost, and every refusal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "master/experiment.hpp"
#include "master/stage_policy.hpp"
#include "support/design_file.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using testing::design_error;
using testing::design_file;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSmoke = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke.toml";

// Four arms; `shared` is the experiment.shared_stage1 line (or nothing), `extra` more tables.
std::string arms(const std::string& shared, const std::string& extra = "") {
  return R"([experiment]
seed = 3
runs = 2
arms = ["canonical", "seeding", "gt", "gt-literal"]
)" + shared +
         R"(

[arms.canonical]
approach = "canonical"
config = ")" +
         kSmoke +
         R"("

[arms.seeding]
approach = "seeding"
config = ")" +
         kSmoke +
         R"("

[arms.gt]
approach = "gt"
config = ")" +
         kSmoke +
         R"("

[arms.gt-literal]
approach = "gt"
config = ")" +
         kSmoke +
         R"("
set = { "gp.gt_construction" = "literal" }
)" + extra;
}

const std::string kShared = R"(shared_stage1 = ["seeding", "gt", "gt-literal"])";

TEST(ExperimentStage1, SharedArmsSeedStage2FromOneStage1RunPerRunIndex) {
  const ExperimentDesign e =
      read_experiment_design(design_file("stage1_shared", arms(kShared)), "/tmp/out", {});
  ASSERT_EQ(e.tasks.size(), 8u);
  EXPECT_EQ(e.shared_stage1, (std::vector<std::string>{"seeding", "gt", "gt-literal"}));
  ASSERT_EQ(e.stage1_runs.size(), 2u);
  for (int r = 0; r < 2; ++r) {
    const ExperimentTask& s = e.stage1_runs[static_cast<std::size_t>(r)];
    EXPECT_EQ(s.arm, "stage1");
    EXPECT_EQ(s.run, r);
    EXPECT_EQ(s.dir, std::string("/tmp/out/stage1/run-0") + std::to_string(r));
    EXPECT_EQ(s.config.stages, RunStages::Stage1);
    EXPECT_EQ(s.config.approach, Approach::Seeding);
    EXPECT_TRUE(s.config.seed_pool.empty());
    EXPECT_EQ(run_generation_cap(s.config), s.config.stage1_generations);
  }
  EXPECT_NE(e.stage1_runs[0].config.seed, e.stage1_runs[1].config.seed);
  // The canonical arm has no stage 1 to share.
  EXPECT_FALSE(e.tasks[0].stage1.has_value());
  EXPECT_TRUE(e.tasks[0].config.seed_pool.empty());
  for (std::size_t i = 2; i < 8; ++i) {
    const ExperimentTask& t = e.tasks[i];
    ASSERT_TRUE(t.stage1.has_value()) << t.arm;
    EXPECT_EQ(*t.stage1, static_cast<std::size_t>(t.run));
    EXPECT_EQ(t.config.seed_pool, e.stage1_runs[*t.stage1].dir + "/pool.xml");
    EXPECT_EQ(t.config.stages, RunStages::Both);
    // Seeded from a pool file, the run has stage 2 alone.
    EXPECT_EQ(first_stage(t.config), Stage::Sensing);
  }
  EXPECT_EQ(e.tasks[6].config.gp.gt_construction, GtConstruction::Literal);
}

TEST(ExperimentStage1, TheTasksKeepTheSeedsTheyHaveWithoutASharedStage1) {
  const ExperimentDesign own =
      read_experiment_design(design_file("stage1_own", arms("")), "/tmp/out", {});
  const ExperimentDesign shared =
      read_experiment_design(design_file("stage1_shared2", arms(kShared)), "/tmp/out", {});
  ASSERT_EQ(own.tasks.size(), shared.tasks.size());
  EXPECT_TRUE(own.stage1_runs.empty());
  for (std::size_t i = 0; i < own.tasks.size(); ++i) {
    EXPECT_EQ(own.tasks[i].config.seed, shared.tasks[i].config.seed) << i;
    EXPECT_EQ(own.tasks[i].dir, shared.tasks[i].dir) << i;
    EXPECT_EQ(own.tasks[i].index, shared.tasks[i].index) << i;
  }
  // No stage-1 run shares a seed with a task.
  for (const ExperimentTask& s : shared.stage1_runs)
    for (const ExperimentTask& t : shared.tasks)
      EXPECT_NE(s.config.seed, t.config.seed);
}

TEST(ExperimentStage1, TheStage1RunsAreTheirOwnEntryOfTheCost) {
  const ExperimentDesign own =
      read_experiment_design(design_file("stage1_cost1", arms("")), "/tmp/out", {});
  const ExperimentDesign shared =
      read_experiment_design(design_file("stage1_cost2", arms(kShared)), "/tmp/out", {});
  const std::vector<ArmCost> a = design_costs(own);
  const std::vector<ArmCost> b = design_costs(shared);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b.back().arm, "stage1");
  EXPECT_EQ(b.back().runs, 2);
  const RunConfig& c = shared.stage1_runs.front().config;
  const double stage1 = static_cast<double>(c.gp.population_size) * c.stage1_generations;
  const double stage2 = static_cast<double>(c.gp.population_size) * c.stage2_generations;
  EXPECT_DOUBLE_EQ(b.back().evaluations, 2 * stage1);
  EXPECT_DOUBLE_EQ(a[0].evaluations, b[0].evaluations);  // canonical as before
  EXPECT_DOUBLE_EQ(b[1].evaluations, 2 * stage2);        // seeding: stage 2 alone
  EXPECT_DOUBLE_EQ(a[1].evaluations, 2 * (stage1 + stage2));
}

TEST(ExperimentStage1, ArmsMaySpareOnlyStage2Keys) {
  // gt-literal already differs in gp.gt_construction; stage 2's cap may differ too.
  EXPECT_EQ(design_error(design_file("stage1_ok", arms(kShared))), "");
  std::string longer = arms(kShared);
  longer.replace(longer.find("set = { \"gp.gt_construction\" = \"literal\" }"),
                 std::string("set = { \"gp.gt_construction\" = \"literal\" }").size(),
                 "set = { \"gp.gt_construction\" = \"literal\", \"run.stage2_generations\" = 7 }");
  EXPECT_EQ(design_error(design_file("stage1_stage2", longer)), "");

  std::string other = arms(kShared);
  other.replace(other.find("set = { \"gp.gt_construction\" = \"literal\" }"),
                std::string("set = { \"gp.gt_construction\" = \"literal\" }").size(),
                "set = { \"gp.population_size\" = 12, \"run.stage1_generations\" = 2 }");
  const std::string message = design_error(design_file("stage1_stage1", other));
  EXPECT_THAT(message, HasSubstr("arms seeding and gt-literal would not run the same stage 1"));
  EXPECT_THAT(message, HasSubstr("gp.population_size:"));
  EXPECT_THAT(message, HasSubstr("run.stage1_generations:"));
  EXPECT_THAT(message, Not(HasSubstr("gt_construction")));
}

TEST(ExperimentStage1, TheListIsCheckedNameByName) {
  EXPECT_THAT(design_error(design_file("stage1_notlist", arms("shared_stage1 = \"gt\""))),
              HasSubstr("design.toml:5: experiment.shared_stage1 must be a list of arm names"));
  EXPECT_THAT(
      design_error(design_file("stage1_unknown", arms("shared_stage1 = [\"seeding\", \"gtt\"]"))),
      HasSubstr("\"gtt\" is not an arm of the design"));
  EXPECT_THAT(design_error(
                  design_file("stage1_canonical", arms("shared_stage1 = [\"canonical\", \"gt\"]"))),
              HasSubstr("arm \"canonical\" has approach canonical, which has no stage 1"));
  EXPECT_THAT(design_error(design_file("stage1_twice", arms("shared_stage1 = [\"gt\", \"gt\"]"))),
              HasSubstr("experiment.shared_stage1 names \"gt\" twice"));
  EXPECT_THAT(design_error(design_file("stage1_one", arms("shared_stage1 = [\"gt\"]"))),
              HasSubstr("needs two or more arms"));
  EXPECT_THAT(design_error(design_file("stage1_number", arms("shared_stage1 = [\"gt\", 3]"))),
              HasSubstr("experiment.shared_stage1 must be a list of names"));
}

TEST(ExperimentStage1, NoArmIsNamedAfterTheStage1Folder) {
  std::string text = arms("");
  text.replace(text.find("\"gt-literal\"]"), std::string("\"gt-literal\"]").size(), "\"stage1\"]");
  text.replace(text.find("[arms.gt-literal]"), std::string("[arms.gt-literal]").size(),
               "[arms.stage1]");
  EXPECT_THAT(design_error(design_file("stage1_reserved", text)),
              HasSubstr("\"stage1\" names the folder of the shared stage-1 runs"));
}

TEST(ExperimentStage1, ASharedArmMayNotSeedItselfOrStopAfterStage1) {
  std::string pool = arms(kShared);
  pool.replace(pool.find("set = { \"gp.gt_construction\" = \"literal\" }"),
               std::string("set = { \"gp.gt_construction\" = \"literal\" }").size(),
               "set = { \"run.seed_pool\" = \"/tmp/pool.xml\" }");
  EXPECT_THAT(design_error(design_file("stage1_pool", pool)),
              HasSubstr("(arm gt-literal): an arm of experiment.shared_stage1 runs both stages"));
  std::string stages = arms(kShared);
  stages.replace(stages.find("set = { \"gp.gt_construction\" = \"literal\" }"),
                 std::string("set = { \"gp.gt_construction\" = \"literal\" }").size(),
                 "set = { \"run.stages\" = \"stage1\" }");
  EXPECT_THAT(design_error(design_file("stage1_stages", stages)),
              HasSubstr("must not set run.seed_pool or run.stages itself"));
}

TEST(ExperimentStage1, ThePlanReadsTheListToo) {
  const ExperimentDesign plan = read_experiment_plan(design_file("stage1_plan", arms(kShared)));
  EXPECT_EQ(plan.shared_stage1, (std::vector<std::string>{"seeding", "gt", "gt-literal"}));
  EXPECT_TRUE(plan.tasks.empty());
}

}  // namespace
}  // namespace snakebot
