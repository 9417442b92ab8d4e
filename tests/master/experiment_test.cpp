// Experiment designs: the older form (approaches + [configs]) and named arms (an approach, a run
// config and overrides of its own), the task order, seeds and every refusal.
#include "master/experiment.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/base/errors.hpp"
#include "support/design_file.hpp"
#include "support/files.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using testing::design_error;
using testing::design_file;
using ::testing::HasSubstr;

const std::string kSmoke = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke.toml";

const std::string kArms = R"([experiment]
seed = 3
runs = 2
arms = ["canonical", "seeding", "gt", "gt-literal"]

[arms.canonical]
approach = "canonical"
config = ")" + kSmoke + R"("

[arms.seeding]
approach = "seeding"
config = ")" + kSmoke + R"("

[arms.gt]
approach = "gt"
config = ")" + kSmoke + R"("

[arms.gt-literal]
approach = "gt"
config = ")" + kSmoke + R"("
set = { "gp.gt_construction" = "literal" }
)";

TEST(Experiment, ArmsGiveTasksInArmOrderWithTheirOwnOverrides) {
  const ExperimentDesign e = read_experiment_design(design_file("arms", kArms), "/tmp/out", {});
  ASSERT_EQ(e.arms.size(), 4u);
  ASSERT_EQ(e.tasks.size(), 8u);
  EXPECT_EQ(e.tasks[6].arm, "gt-literal");
  EXPECT_EQ(e.tasks[6].approach, "gt");
  EXPECT_EQ(e.tasks[6].run, 0);
  EXPECT_EQ(e.tasks[6].dir, "/tmp/out/gt-literal/run-00");
  EXPECT_EQ(e.tasks[6].config.approach, Approach::Gt);
  EXPECT_EQ(e.tasks[6].config.gp.gt_construction, GtConstruction::Literal);
  EXPECT_EQ(e.tasks[4].config.gp.gt_construction, GtConstruction::Preserving);
  // Each (arm, run) has its own seed.
  EXPECT_NE(e.tasks[4].config.seed, e.tasks[6].config.seed);
  EXPECT_NE(e.tasks[6].config.seed, e.tasks[7].config.seed);
}

TEST(Experiment, TheOlderFormIsReadAsOneArmPerApproachWithTheSameSeeds) {
  const ExperimentDesign old = read_experiment_design(design_file("old", R"([experiment]
seed = 3
runs = 2
approaches = ["canonical", "seeding", "gt"]
[configs]
canonical = ")" + kSmoke + R"("
seeding = ")" + kSmoke + R"("
gt = ")" + kSmoke + R"("
)"),
                                                      "/tmp/out", {});
  const ExperimentDesign arms = read_experiment_design(design_file("arms2", kArms), "/tmp/out", {});
  ASSERT_EQ(old.tasks.size(), 6u);
  for (std::size_t i = 0; i < old.tasks.size(); ++i) {
    EXPECT_EQ(old.tasks[i].arm, old.tasks[i].approach);
    EXPECT_EQ(old.tasks[i].dir, arms.tasks[i].dir);
    EXPECT_EQ(old.tasks[i].config.seed, arms.tasks[i].config.seed) << i;
  }
}

// The plan alone (what `snakebot report` counts against): arms and runs, every key checked, no
// run config read, so the copy experiment.toml in an experiment folder reads without its configs.
TEST(Experiment, ThePlanNeedsNoRunConfig) {
  const std::string missing = R"([experiment]
seed = 3
runs = 6
arms = ["canonical", "gt-literal"]
[arms.canonical]
approach = "canonical"
config = "no-such.toml"
[arms.gt-literal]
approach = "gt"
config = "no-such.toml"
set = { "gp.gt_construction" = "literal" }
)";
  const ExperimentDesign plan = read_experiment_plan(design_file("plan", missing));
  EXPECT_EQ(plan.runs, 6);
  EXPECT_EQ(plan.seed, 3u);
  ASSERT_EQ(plan.arms.size(), 2u);
  EXPECT_EQ(plan.arms[1].name, "gt-literal");
  EXPECT_EQ(plan.arms[1].approach, "gt");
  EXPECT_TRUE(plan.tasks.empty());
  EXPECT_THROW(read_experiment_design(design_file("plan2", missing), "/tmp/out", {}), InputError)
      << "the design itself loads the run configs";
  // The same as the design's own reading of a design that loads.
  const ExperimentDesign full = read_experiment_design(design_file("plan3", kArms), "/tmp/out", {});
  const ExperimentDesign same = read_experiment_plan(design_file("plan4", kArms));
  ASSERT_EQ(same.arms.size(), full.arms.size());
  for (std::size_t i = 0; i < same.arms.size(); ++i)
    EXPECT_EQ(same.arms[i].name, full.arms[i].name);
  EXPECT_EQ(same.runs, full.runs);
  // And checked alike.
  try {
    read_experiment_plan(design_file("plan5", "[experiment]\nruns = \"two\"\n"));
    ADD_FAILURE() << "runs = \"two\" accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("design.toml"));
    EXPECT_THAT(e.what(), HasSubstr("runs"));
  }
}

TEST(Experiment, ArmsAreCheckedOneByOne) {
  const std::string head = "[experiment]\nruns = 1\n";
  const std::string gt = "approach = \"gt\"\nconfig = \"" + kSmoke + "\"\n";
  EXPECT_THAT(design_error(design_file("name", head + "arms = [\"gt/x\"]\n[arms.\"gt/x\"]\n" + gt)),
              HasSubstr("is not an arm name"));
  EXPECT_THAT(design_error(design_file("twice", head + "arms = [\"a\", \"a\"]\n[arms.a]\n" + gt)),
              HasSubstr("names \"a\" twice"));
  EXPECT_THAT(design_error(design_file("missing", head + "arms = [\"a\", \"b\"]\n[arms.a]\n" + gt)),
              HasSubstr("\"arms.b\" is missing"));
  EXPECT_THAT(design_error(design_file(
                  "spare", head + "arms = [\"a\"]\n[arms.a]\n" + gt + "[arms.b]\n" + gt)),
              HasSubstr("arms.b"));
  EXPECT_THAT(
      design_error(design_file("approach", head +
                                               "arms = [\"a\"]\n[arms.a]\napproach = \"typical\"\n"
                                               "config = \"" +
                                               kSmoke + "\"\n")),
      HasSubstr("arms.a.approach"));
  EXPECT_THAT(
      design_error(design_file("config", head + "arms = [\"a\"]\n[arms.a]\napproach = \"gt\"\n")),
      HasSubstr("arms.a.config"));
  EXPECT_THAT(
      design_error(design_file("set", head + "arms = [\"a\"]\n[arms.a]\n" + gt + "set = 3\n")),
      HasSubstr("must be a table of overrides"));
  EXPECT_THAT(
      design_error(design_file("key", head + "arms = [\"a\"]\n[arms.a]\n" + gt + "colour = 1\n")),
      HasSubstr("arms.a.colour"));
  EXPECT_THAT(design_error(design_file("badset", head + "arms = [\"a\"]\n[arms.a]\n" + gt +
                                                     "set = { \"gp.population_siz\" = 3 }\n")),
              HasSubstr("population_siz"));
  EXPECT_THAT(design_error(design_file(
                  "both", head + "arms = [\"a\"]\napproaches = [\"gt\"]\n[arms.a]\n" + gt)),
              HasSubstr("not both"));
  EXPECT_THAT(design_error(design_file("none", head)), HasSubstr("the design has no arms"));
  EXPECT_THAT(design_error(design_file(
                  "configs", head + "arms = [\"a\"]\n[arms.a]\n" + gt + "[configs]\ngt = \"x\"\n")),
              HasSubstr("[configs] belongs to experiment.approaches"));
}

// Run config keys reach the arms only through [set] or an arm's set, whole and quoted: the other
// forms are refused with the form that works, on the command line or in the file.
TEST(Experiment, RunConfigKeysGivenToTheDesignShowTheFormThatWorks) {
  const std::string path = design_file("forms", kArms);
  EXPECT_EQ(design_error(path, {"gp.population_size=20"}),
            "--set gp.population_size=20: [gp] is a table of a run config, not of an experiment "
            "design; to set gp.population_size in the arms' run configs: for every arm, --set "
            "'set.\"gp.population_size\"=20'; for one arm, --set "
            "'arms.canonical.set.\"gp.population_size\"=20'");
  EXPECT_EQ(design_error(path, {"set.gp.population_size=20"}),
            "--set set.gp.population_size=20: [set] takes a run config's keys whole, in quotes: "
            "--set 'set.\"gp.population_size\"=20' overrides gp.population_size of every arm's "
            "run config");
  EXPECT_EQ(design_error(path, {"arms.gt.set.gp.gt_construction=literal"}),
            "--set arms.gt.set.gp.gt_construction=literal: [arms.gt.set] takes a run config's "
            "keys whole, in quotes: --set 'arms.gt.set.\"gp.gt_construction\"=literal' overrides "
            "gp.gt_construction of the arm's run config");
  // The forms shown work.
  EXPECT_EQ(design_error(path, {"set.\"gp.population_size\"=20",
                                "arms.gt.set.\"gp.gt_construction\"=literal"}),
            "");
  // In the file: its line, and the TOML to write.
  const std::string table = design_file("file-gp", kArms + "\n[gp]\npopulation_size = 20\n");
  EXPECT_EQ(design_error(table),
            table +
                ":23: [gp] is a table of a run config, not of an experiment design; to set "
                "gp.population_size in the arms' run configs: for every arm, "
                "\"gp.population_size\" = 20 in [set]; for one arm, set = { "
                "\"gp.population_size\" = 20 } in its [arms.NAME]");
  const std::string nested = design_file("file-set", kArms + "\n[set.gp]\npopulation_size = 20\n");
  EXPECT_EQ(design_error(nested), nested +
                                      ":23: [set] takes a run config's keys whole, in quotes: "
                                      "\"gp.population_size\" = 20 in [set] overrides "
                                      "gp.population_size of every arm's run config");
  // Neither the design's nor a run config's: the nearest design table.
  EXPECT_EQ(design_error(path, {"experimnt.runs=3"}),
            "--set experimnt.runs=3: unknown table \"experimnt\"; did you mean [experiment]?");
}

TEST(Experiment, ARunConfigGivenAsADesignGetsTheEvolveCommand) {
  EXPECT_EQ(design_error(kSmoke),
            kSmoke +
                " is a run config ([fitness], [gp], [physics], [run]), not an experiment design: "
                "run it with `snakebot evolve --config " +
                kSmoke +
                " --out DIR`; a design has [experiment] and a table [arms.NAME] per arm, e.g. "
                "configs/mid.toml");
}

// A folder written by an older version records run configs as paths relative to the design file:
// the same design as today's absolute form. More runs grow it; fewer runs, or any other change,
// are refused naming the key.
TEST(Experiment, DesignsAreComparedKeyByKeyWithConfigPathsResolved) {
  const std::string relative = design_file("relative", R"([experiment]
seed = 3
runs = 2
approaches = ["gt"]

[configs]
gt = "smoke.toml"
)");
  fs::copy_file(kSmoke, fs::path(relative).parent_path() / "smoke.toml");
  const ExperimentDesign e = read_experiment_design(relative, "/tmp/out", {});
  EXPECT_THAT(e.effective_text,
              HasSubstr("gt = '" + (fs::path(relative).parent_path() / "smoke.toml").string()));
  const std::string old_text = testing::slurp(relative);
  EXPECT_EQ(compare_designs(old_text, "rec.toml", e.effective_text, relative), DesignMatch::Same);
  const ExperimentDesign more = read_experiment_design(relative, "/tmp/out", {"experiment.runs=5"});
  EXPECT_EQ(compare_designs(old_text, "rec.toml", more.effective_text, relative),
            DesignMatch::Grown);
  const auto refusal = [&](const std::vector<std::string>& sets) {
    const ExperimentDesign other = read_experiment_design(relative, "/tmp/out", sets);
    try {
      compare_designs(more.effective_text, "rec.toml", other.effective_text, relative);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_THAT(refusal({}),
              HasSubstr("rec.toml: this folder holds an experiment with another design"));
  EXPECT_THAT(refusal({}), HasSubstr("experiment.runs: 5 -> 2"));
  EXPECT_THAT(refusal({"experiment.runs=5", "experiment.seed=9"}),
              HasSubstr("experiment.seed: 3 -> 9"));
  EXPECT_THAT(refusal({"experiment.runs=5", "set.\"gp.elitism\"=2"}),
              HasSubstr("set.gp.elitism: (absent) -> 2"));
}

// run.seed_pool is relative to the working directory, as in a run config: the design written into
// the experiment folder holds it absolute, and compares equal to the file it came from.
TEST(Experiment, ASeedPoolIsRecordedAbsoluteAndComparesEqual) {
  const std::string path = design_file("seed_pool", R"([experiment]
seed = 3
runs = 1
arms = ["gt", "seeding"]

[arms.gt]
approach = "gt"
config = ")" + kSmoke + R"("
set = { "run.seed_pool" = "pools/b.xml" }

[arms.seeding]
approach = "seeding"
config = ")" + kSmoke + R"("

[set]
"run.seed_pool" = "pools/a.xml"
)");
  const ExperimentDesign e = read_experiment_design(path, "/tmp/out", {});
  const std::string cwd = fs::current_path().string();
  EXPECT_THAT(e.effective_text, HasSubstr("'run.seed_pool' = '" + cwd + "/pools/a.xml'"));
  EXPECT_THAT(e.effective_text, HasSubstr("'run.seed_pool' = '" + cwd + "/pools/b.xml'"));
  ASSERT_EQ(e.tasks.size(), 2u);
  EXPECT_EQ(e.tasks[0].config.seed_pool, cwd + "/pools/b.xml");  // the arm's own wins
  EXPECT_EQ(e.tasks[1].config.seed_pool, cwd + "/pools/a.xml");
  EXPECT_EQ(compare_designs(testing::slurp(path), "rec.toml", e.effective_text, path),
            DesignMatch::Same);
}

}  // namespace
}  // namespace snakebot
