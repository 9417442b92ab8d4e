// `snakebot experiment` with a shared stage 1 (experiment.shared_stage1): the stage-1 run made
// once per run index and both paired arms seeded from its pool, a task alone running the stage 1
// it needs, and a task that finds the stage-1 folder in use waiting for it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSharedSmoke = "experiment --config " + std::string(SNAKEBOT_SOURCE_DIR) +
                                 "/configs/smoke-experiment.toml --set "
                                 "'experiment.shared_stage1=[\"seeding\", \"gt\"]'";

// How many times `needle` occurs in `text`.
std::size_t occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size()))
    ++n;
  return n;
}

TEST(ExperimentStage1, PairedArmsStartStage2FromOneStage1RunEach) {
  const std::string out = scratch_dir("experiment_stage1") + "/exp";
  const CommandResult r = run_command(snakebot_command(kSharedSmoke + " --out " + out, 3));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* run : {"run-00", "run-01"}) {
    const std::string stage1 = out + "/stage1/" + run;
    EXPECT_THAT(slurp(stage1 + "/summary.json"), HasSubstr("\"status\": \"finished\""));
    EXPECT_THAT(slurp(stage1 + "/config.toml"), HasSubstr("stages = 'stage1'"));
    // Run once: one start in its log.
    EXPECT_EQ(occurrences(slurp(stage1 + "/log.txt"), "stage 1: sensorless on the plain"), 1u);
    for (const char* arm : {"seeding", "gt"}) {
      const std::string dir = out + "/" + arm + "/" + run;
      EXPECT_THAT(slurp(dir + "/summary.json"), HasSubstr("\"status\": \"finished\"")) << dir;
      // The stage-1 pool, each genome labelled with the file it came from.
      const std::string pool = slurp(dir + "/pool.xml");
      EXPECT_EQ(occurrences(pool, "<genome "),
                occurrences(slurp(stage1 + "/pool.xml"), "<genome "));
      EXPECT_EQ(occurrences(pool, "label=\"from " + stage1 + "/pool.xml: stage 1 generation "),
                occurrences(pool, "<genome "))
          << dir;
      EXPECT_THAT(slurp(dir + "/config.toml"), HasSubstr("seed_pool = '" + stage1 + "/pool.xml'"));
      EXPECT_THAT(slurp(dir + "/log.txt"), HasSubstr("stage 2 seeded from pool file " + stage1));
      EXPECT_THAT(slurp(dir + "/stats.csv"), Not(HasSubstr("\n1,")));  // no stage-1 row
    }
  }
  EXPECT_NE(slurp(out + "/stage1/run-00/pool.xml"), slurp(out + "/stage1/run-01/pool.xml"));
  EXPECT_FALSE(fs::exists(out + "/canonical/run-00/pool.xml"));
  EXPECT_THAT(r.output, HasSubstr("experiment: shared stage 1 run 0"));
  EXPECT_THAT(r.output, HasSubstr("experiment: gt run 1 seeds stage 2 from " + out +
                                  "/stage1/run-01/pool.xml"));
  // Run again: everything is finished, stage 1 included.
  const CommandResult again = run_command(snakebot_command(kSharedSmoke + " --out " + out));
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, Not(HasSubstr("shared stage 1 run")));
  // The estimate counts the stage-1 runs once, on a line of their own.
  const CommandResult estimate =
      run_command(snakebot_command(kSharedSmoke + " --out " + out + " --estimate"));
  EXPECT_THAT(estimate.output, HasSubstr("stage1               2"));

  // The report: stage1 is no arm; a paired run counts its stage 1 (rows and evaluations), and
  // seeding and gt are compared run by run.
  const CommandResult report = run_command(snakebot_command(
      "report " + out + " --no-render --no-figure6 --no-replay --robustness 2 --quiet", 3));
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const std::string runs = slurp(out + "/report/runs.csv");
  EXPECT_THAT(runs, Not(HasSubstr("stage1,")));
  const std::string stage1_summary = slurp(out + "/stage1/run-00/summary.json");
  const std::string seeding_summary = slurp(out + "/seeding/run-00/summary.json");
  const auto evaluations = [](const std::string& json) {
    const std::size_t at = json.find("\"evaluations\": ") + 15;
    return std::stoull(json.substr(at, json.find(',', at) - at));
  };
  EXPECT_THAT(runs, HasSubstr(",evaluations,"));
  EXPECT_THAT(
      runs,
      HasSubstr(std::string(",") +
                std::to_string(evaluations(stage1_summary) + evaluations(seeding_summary)) + ","));
  const std::string pairs = slurp(out + "/report/pairwise_tests.csv");
  EXPECT_THAT(pairs, HasSubstr("seeding,gt,wilcoxon_signed_rank"));
  EXPECT_THAT(pairs, HasSubstr("mann_whitney"));
  // Figure 5 draws the shared stage 1 once.
  EXPECT_TRUE(fs::exists(out + "/report/fig5_stage1_shared.dat"));
  EXPECT_FALSE(fs::exists(out + "/report/fig5_stage1_gt.dat"));
  EXPECT_THAT(slurp(out + "/report/fig5.gp"), HasSubstr("stage 1 (plain) of seeding and gt"));
}

TEST(ExperimentStage1, ATaskAloneRunsItsStage1AndTheOtherArmReusesIt) {
  const std::string out = scratch_dir("experiment_stage1_task") + "/exp";
  // Task 4: gt run 0 (approaches canonical, seeding, gt; two runs each).
  const CommandResult gt =
      run_command(snakebot_command(kSharedSmoke + " --out " + out + " --task 4"));
  ASSERT_EQ(gt.exit_code, 0) << gt.output;
  EXPECT_THAT(gt.output, HasSubstr("shared stage 1 run 0"));
  EXPECT_FALSE(fs::exists(out + "/stage1/run-01"));
  const CommandResult seeding =
      run_command(snakebot_command(kSharedSmoke + " --out " + out + " --task 2"));
  ASSERT_EQ(seeding.exit_code, 0) << seeding.output;
  EXPECT_THAT(seeding.output, Not(HasSubstr("shared stage 1 run")));
  EXPECT_EQ(slurp(out + "/seeding/run-00/pool.xml"), slurp(out + "/gt/run-00/pool.xml"));
  EXPECT_EQ(occurrences(slurp(out + "/stage1/run-00/log.txt"), "stage 1: sensorless"), 1u);
}

TEST(ExperimentStage1, ATaskWaitsWhileAnotherProcessHoldsTheStage1Folder) {
  const std::string out = scratch_dir("experiment_stage1_wait") + "/exp";
  const std::string stage1 = out + "/stage1/run-00";
  fs::create_directories(stage1);
  // Another process holds the stage-1 folder (flock(1), as a snakebot would) until the task has
  // said it waits: events, not wall-clock time, order the two, on a fast machine or a loaded one.
  // The loops are bounded (60 s) so that a failure ends rather than hangs.
  const std::string lock = stage1 + "/run.lock";
  const std::string go = out + "/release";
  const std::string log = out + "/task.log";
  const std::string script =
      std::string("(flock ") + lock + " sh -c 'i=0; while [ ! -e " + go +
      " ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done' &) ; "
      "i=0; while flock -n " +
      lock + " true && [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done; " +
      snakebot_command(kSharedSmoke + " --out " + out + " --task 2") + " > " + log +
      " 2>&1 & task=$!; i=0; while ! grep -q 'waiting for that process' " + log +
      " 2>/dev/null && [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done; touch " + go +
      "; wait $task; status=$?; cat " + log + "; exit $status";
  const CommandResult r = run_command(script);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("in use by another snakebot process"));
  EXPECT_THAT(r.output, HasSubstr("waiting for that process to finish it"));
  EXPECT_EQ(occurrences(r.output, "waiting for that process"), 1u);
  // Released unfinished, the waiting task ran stage 1 itself, then its own stage 2.
  EXPECT_THAT(slurp(stage1 + "/summary.json"), HasSubstr("\"status\": \"finished\""));
  EXPECT_THAT(slurp(out + "/seeding/run-00/summary.json"), HasSubstr("\"status\": \"finished\""));
}

TEST(ExperimentStage1, AMisnamedArmInTheListIsBadInput) {
  const std::string out = scratch_dir("experiment_stage1_bad") + "/exp";
  const CommandResult r = run_command(snakebot_command(
      "experiment --config " + std::string(SNAKEBOT_SOURCE_DIR) +
      "/configs/smoke-experiment.toml --set 'experiment.shared_stage1=[\"seeding\", \"gtt\"]' "
      "--out " +
      out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("\"gtt\" is not an arm of the design"));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace snakebot::testing
