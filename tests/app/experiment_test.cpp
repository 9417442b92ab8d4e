// `snakebot experiment` on configs/smoke-experiment.toml: every (approach, run) pair in its own
// folder, seeds derived from the experiment seed, skip-finished on a second invocation, one task
// alone (the Slurm array's way), all tasks at once in one folder, and a changed design refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>

#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSmokeExperiment =
    std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke-experiment.toml";

TEST(Experiment, RunsEveryPairThenSkipsThemWhenRunAgain) {
  const std::string out = scratch_dir("experiment") + "/exp";
  const std::string cmd = "experiment --config " + kSmokeExperiment + " --out " + out;
  const CommandResult first = run_command(snakebot_command(cmd, 3));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  for (const char* approach : {"canonical", "seeding", "gt"})
    for (const char* run : {"run-00", "run-01"}) {
      const std::string dir = out + "/" + approach + "/" + run;
      EXPECT_THAT(slurp(dir + "/summary.json"), HasSubstr("\"status\": \"finished\"")) << dir;
      EXPECT_THAT(slurp(dir + "/config.toml"), HasSubstr(std::string("approach = '") + approach));
    }
  EXPECT_TRUE(fs::exists(out + "/experiment.toml"));
  // Different runs got different seeds, hence different results.
  EXPECT_NE(slurp(out + "/gt/run-00/stats.csv"), slurp(out + "/gt/run-01/stats.csv"));
  // The workers serve every run in turn; each run's summary counts their CPU during that run
  // alone. A worker is one thread, so that is at most the run's wall time (0.3 s of slack for
  // the moments between two runs); counted from the workers' start, the later runs would exceed it.
  for (const char* run :
       {"canonical/run-01", "seeding/run-00", "seeding/run-01", "gt/run-00", "gt/run-01"}) {
    const auto summary = nlohmann::json::parse(slurp(out + "/" + run + "/summary.json"));
    const double wall = summary.at("wall_seconds").get<double>();
    ASSERT_EQ(summary.at("worker_cpu_seconds").size(), 2u) << run;
    for (const auto& cpu : summary.at("worker_cpu_seconds"))
      EXPECT_LE(cpu.get<double>(), wall + 0.3) << run;
  }
  const CommandResult again = run_command(snakebot_command(cmd));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_THAT(again.output, HasSubstr("gt/run-01 finished already, skipped"));
  EXPECT_THAT(again.output, ::testing::Not(HasSubstr("task ")));
}

TEST(Experiment, OneTaskAloneMatchesTheSameTaskInTheWholeExperiment) {
  const std::string base = scratch_dir("experiment_task");
  const std::string list = run_command(snakebot_command("experiment --config " + kSmokeExperiment +
                                                        " --out " + base + "/a --list-tasks"))
                               .output;
  EXPECT_THAT(list, HasSubstr("4 gt 0 "));
  EXPECT_THAT(list, HasSubstr(base + "/a/gt/run-00"));
  const CommandResult one = run_command(snakebot_command("experiment --config " + kSmokeExperiment +
                                                         " --out " + base + "/a --task 4"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_TRUE(fs::exists(base + "/a/gt/run-00/summary.json"));
  EXPECT_FALSE(fs::exists(base + "/a/gt/run-01"));
  // The same task run by `snakebot evolve` with the seed the list gives is the same run.
  const std::string seed =
      list.substr(list.find("4 gt 0 ") + 7,
                  list.find(' ', list.find("4 gt 0 ") + 7) - list.find("4 gt 0 ") - 7);
  const CommandResult evolve = run_command(snakebot_command(
      "evolve --config " + std::string(SNAKEBOT_SOURCE_DIR) +
      "/configs/smoke.toml --set run.approach=gt --seed " + seed + " --out " + base + "/b"));
  ASSERT_EQ(evolve.exit_code, 0) << evolve.output;
  EXPECT_EQ(stats_without_wall(base + "/a/gt/run-00"), stats_without_wall(base + "/b"));
  const CommandResult bad = run_command(snakebot_command("experiment --config " + kSmokeExperiment +
                                                         " --out " + base + "/a --task 99"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--task 99 is out of range"));
}

TEST(Experiment, AnotherDesignInTheSameFolderIsRefusedNamingTheChangedKey) {
  const std::string out = scratch_dir("experiment_design") + "/exp";
  const std::string cmd = "experiment --config " + kSmokeExperiment + " --out " + out + " --task 0";
  ASSERT_EQ(run_command(snakebot_command(cmd)).exit_code, 0);
  const CommandResult seed = run_command(snakebot_command(cmd + " --set experiment.seed=4"));
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_THAT(seed.output, HasSubstr("holds an experiment with another design"));
  EXPECT_THAT(seed.output, HasSubstr("experiment.seed: 3 -> 4"));
  const CommandResult arm =
      run_command(snakebot_command(cmd + " --set 'set.\"gp.population_size\"=12'"));
  EXPECT_EQ(arm.exit_code, 2);
  EXPECT_THAT(arm.output, HasSubstr("set.gp.population_size: (absent) -> 12"));
}

// More runs per arm grow the folder: finished runs stay, every run keeps its seed, and the grown
// design is the one recorded (fewer runs than recorded is then refused, naming the key).
TEST(Experiment, MoreRunsGrowTheFolderAndKeepEverySeed) {
  const std::string out = scratch_dir("experiment_grow") + "/exp";
  const std::string cmd = "experiment --config " + kSmokeExperiment + " --out " + out;
  const std::string before = run_command(snakebot_command(cmd + " --list-tasks")).output;
  ASSERT_EQ(run_command(snakebot_command(cmd + " --task 0")).exit_code, 0);
  const std::string stats = slurp(out + "/canonical/run-00/stats.csv");
  const CommandResult grown =
      run_command(snakebot_command(cmd + " --set experiment.runs=3 --task 0"));
  ASSERT_EQ(grown.exit_code, 0) << grown.output;
  EXPECT_THAT(grown.output, HasSubstr("grows to 3 runs per arm"));
  EXPECT_THAT(grown.output, HasSubstr("canonical/run-00 finished already, skipped"));
  EXPECT_EQ(slurp(out + "/canonical/run-00/stats.csv"), stats);
  const std::string after =
      run_command(snakebot_command(cmd + " --set experiment.runs=3 --list-tasks")).output;
  // Task lines are "INDEX ARM RUN SEED DIR": each (arm, run, seed, dir) of the 2-run design is
  // also in the 3-run one.
  std::istringstream lines(before);
  std::string line;
  int checked = 0;
  while (std::getline(lines, line)) {
    EXPECT_THAT(after, HasSubstr(line.substr(line.find(' ')))) << line;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
  EXPECT_THAT(slurp(out + "/experiment.toml"), HasSubstr("runs = 3"));
  const CommandResult shrunk = run_command(snakebot_command(cmd + " --task 0"));
  EXPECT_EQ(shrunk.exit_code, 2);
  EXPECT_THAT(shrunk.output, HasSubstr("experiment.runs: 3 -> 2"));
}

// The design recorded in the folder names its run configs by absolute paths: it is a design file
// that works from any working directory, and the same design as the original.
TEST(Experiment, TheRecordedDesignWorksFromAnywhere) {
  const std::string out = scratch_dir("experiment_record") + "/exp";
  ASSERT_EQ(run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " +
                                         out + " --task 0"))
                .exit_code,
            0);
  const CommandResult list =
      run_command("cd / && " + snakebot_command("experiment --config " + out +
                                                "/experiment.toml --out " + out + " --list-tasks"));
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_THAT(list.output, HasSubstr("0 canonical 0 "));
  const CommandResult again =
      run_command("cd / && " + snakebot_command("experiment --config " + out +
                                                "/experiment.toml --out " + out + " --task 0"));
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("finished already, skipped"));
}

// Negative task numbers are a mistake, not "every task".
TEST(Experiment, ANegativeTaskIsRefused) {
  const CommandResult r = run_command(snakebot_command(
      "experiment --config " + kSmokeExperiment + " --out " + scratch_dir("neg") + " --task -1"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--task: must be a task index, 0 or more, not -1"));
  EXPECT_THAT(r.output, Not(HasSubstr("0.000000"))) << "no range of doubles";
}

// A Slurm array starts its tasks at the same moment, all in one experiment folder: every task
// must succeed, whichever of them records the design.
TEST(Experiment, AllTasksStartedAtOnceInOneFolderSucceed) {
  const std::string out = scratch_dir("experiment_concurrent") + "/exp";
  std::string cmd;
  for (int task = 0; task < 6; ++task)
    cmd += "( " +
           snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out +
                            " --task " + std::to_string(task)) +
           " > " + out + "-" + std::to_string(task) + ".log 2>&1; echo \"task " +
           std::to_string(task) + " exit $?\" ) & ";
  const CommandResult r = run_command(cmd + "wait");
  for (int task = 0; task < 6; ++task)
    EXPECT_THAT(r.output, HasSubstr("task " + std::to_string(task) + " exit 0"))
        << slurp(out + "-" + std::to_string(task) + ".log");
  for (const char* approach : {"canonical", "seeding", "gt"})
    for (const char* run : {"run-00", "run-01"})
      EXPECT_THAT(slurp(out + "/" + approach + "/" + run + "/summary.json"),
                  HasSubstr("\"status\": \"finished\""));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr(".tmp")));
}

// A run-config key for every run, from the command line: the [set] table's quoted dotted key.
TEST(Experiment, CommandLineSetReachesRunConfigKeysThroughTheSetTable) {
  const std::string out = scratch_dir("experiment_set") + "/exp";
  const CommandResult r =
      run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out +
                                   " --task 0 --set 'set.\"gp.population_size\"=12'"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(slurp(out + "/canonical/run-00/config.toml"), HasSubstr("population_size = 12"));
  EXPECT_THAT(slurp(out + "/experiment.toml"), HasSubstr("'gp.population_size' = 12"));
  const CommandResult bad =
      run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out +
                                   "-bad --task 0 --set 'set.\"gp.population_sise\"=12'"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("unknown key \"gp.population_sise\""));
}

// A dry run of the cost: runs × population × generation caps per arm, nothing written.
TEST(Experiment, EstimatePrintsEachArmsEvaluationsAndWritesNothing) {
  const std::string out = scratch_dir("experiment_estimate") + "/exp";
  const CommandResult r =
      run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out +
                                   " --estimate --seconds-per-evaluation 36"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // smoke.toml: population 10, canonical 4 generations, 3 + 3 for the two-stage approaches;
  // 2 runs each; 36 s per evaluation = 0.01 h.
  EXPECT_THAT(r.output, ::testing::ContainsRegex("canonical +2 +80 +0.80"));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("gt +2 +120 +1.20"));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("total +6 +320 +3.20 +0 +0 +3.20 +3.20"))
      << "with no run finished, what is likely left is the caps";
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("done:")));
  EXPECT_FALSE(fs::exists(out));

  // Beside the caps, what the folder holds: canonical run 0 finished (its evaluations counted,
  // its cap no longer left).
  const std::string ran = scratch_dir("experiment_estimate_ran") + "/exp";
  ASSERT_EQ(run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " +
                                         ran + " --task 0"))
                .exit_code,
            0);
  const CommandResult progress =
      run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " + ran +
                                   " --estimate --seconds-per-evaluation 36"));
  ASSERT_EQ(progress.exit_code, 0) << progress.output;
  EXPECT_THAT(progress.output, ::testing::ContainsRegex("canonical +2 +80 +0.80 +1 +[0-9]+ +0.40"))
      << progress.output;
  EXPECT_THAT(progress.output, ::testing::ContainsRegex("total +6 +320 +3.20 +1 +[0-9]+ +2.80"));
  EXPECT_THAT(progress.output, HasSubstr("done: 1 of 6 runs finished, "));
  // Likely left: canonical's other run at run 0's evaluations (36 s each: 0.01 h), the other
  // arms, with none finished, at their caps.
  const std::size_t row = progress.output.find("\ncanonical ");
  ASSERT_NE(row, std::string::npos) << progress.output;
  std::istringstream canonical(progress.output.substr(row + 1));
  std::string arm;
  double runs = 0, caps = 0, caps_hours = 0, finished = 0, used = 0, left = 0, likely = 0;
  canonical >> arm >> runs >> caps >> caps_hours >> finished >> used >> left >> likely;
  EXPECT_GT(used, 0);
  EXPECT_NEAR(likely, used * 0.01, 0.005) << progress.output;
  const std::size_t total = progress.output.find("\ntotal ");
  ASSERT_NE(total, std::string::npos);
  std::istringstream totals(progress.output.substr(total + 1));
  double total_likely = 0;
  totals >> arm >> runs >> caps >> caps_hours >> finished >> used >> left >> total_likely;
  EXPECT_NEAR(total_likely, likely + 2.40, 0.006) << "seeding, gt and stage 1 at their caps";
  EXPECT_THAT(progress.output, HasSubstr(", likely "));
  // A damaged summary is named, not taken for an unfinished run.
  spit(ran + "/canonical/run-00/summary.json", "{\"status\": ");
  const CommandResult damaged = run_command(snakebot_command(
      "experiment --config " + kSmokeExperiment + " --out " + ran + " --estimate"));
  EXPECT_EQ(damaged.exit_code, 2) << damaged.output;
  EXPECT_THAT(damaged.output, HasSubstr("canonical/run-00/summary.json"));
  const CommandResult bad =
      run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out +
                                   " --estimate --seconds-per-evaluation 0"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

// build.txt lists the builds (commits) that ran the folder; another build is refused unless
// --other-build, which adds it.
TEST(Experiment, TheFolderRecordsItsBuildAndRefusesAnotherUnlessTold) {
  const std::string out = scratch_dir("experiment_build") + "/exp";
  const std::string cmd = "experiment --config " + kSmokeExperiment + " --out " + out + " --task 0";
  ASSERT_EQ(run_command(snakebot_command(cmd)).exit_code, 0);
  const std::string version = run_command(snakebot_command("version")).output;
  const std::size_t at = version.find("commit: ");
  ASSERT_NE(at, std::string::npos) << version;
  const std::string commit = version.substr(at + 8, version.find('\n', at) - at - 8);
  EXPECT_EQ(slurp(out + "/build.txt"), "commit " + commit + "\n");
  spit(out + "/build.txt", "commit 0123abc\n");
  const CommandResult other = run_command(snakebot_command(cmd));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("build.txt: this experiment was run by a build of another "
                                      "commit (commit 0123abc; this is commit " +
                                      commit));
  EXPECT_THAT(other.output, HasSubstr("pass --other-build"));
  EXPECT_EQ(slurp(out + "/build.txt"), "commit 0123abc\n");
  const CommandResult told = run_command(snakebot_command(cmd + " --other-build"));
  EXPECT_EQ(told.exit_code, 0) << told.output;
  EXPECT_EQ(slurp(out + "/build.txt"), "commit 0123abc\ncommit " + commit + "\n");
  EXPECT_EQ(run_command(snakebot_command(cmd)).exit_code, 0);
}

// The shipped designs read, and list the tasks a cluster submission would queue (a dry run).
TEST(Experiment, TheShippedDesignsListTheirTasks) {
  const std::string out = scratch_dir("experiment_designs");
  for (const auto& [design, tasks] : {std::pair{"paper.toml", 114}, std::pair{"mid.toml", 100}}) {
    const CommandResult r =
        run_command(snakebot_command("experiment --config " + std::string(SNAKEBOT_SOURCE_DIR) +
                                     "/configs/" + design + " --out " + out + "/x --list-tasks"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    int lines = 0;
    for (char c : r.output)
      lines += c == '\n';
    EXPECT_EQ(lines, tasks) << design;
    EXPECT_THAT(r.output, HasSubstr(" gt 0 ")) << design;
  }
  EXPECT_FALSE(fs::exists(out + "/x"));
}

}  // namespace
}  // namespace snakebot::testing
