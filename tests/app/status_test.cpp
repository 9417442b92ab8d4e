// `snakebot status`: the line (and JSON) a script reads for a run folder and an experiment folder,
// and exit code 2 for what is neither or cannot be read.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/run/effective_config.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kMid = std::string(SNAKEBOT_SOURCE_DIR) + "/results/mid";

TEST(Status, ARunFolderIsOneLine) {
  const CommandResult r = run_command(snakebot_command("status " + kMid + "/gt/run-00"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "finished 2 19 56.06703108854081 " + kMid + "/gt/run-00\n");
  const CommandResult j = run_command(snakebot_command("status --json " + kMid + "/gt/run-00"));
  EXPECT_EQ(j.exit_code, 0) << j.output;
  EXPECT_THAT(j.output, HasSubstr("\"status\": \"finished\",\n  \"stage\": 2,\n"));
}

TEST(Status, AnExperimentFolderIsALinePerRun) {
  const CommandResult r = run_command(snakebot_command("status " + kMid));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("finished 2 11 127.78827743179949 " + kMid + "/canonical/run-00\n"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'),
            static_cast<long>(list_run_folders(kMid).size()));
  const CommandResult j = run_command(snakebot_command("status --json " + kMid));
  EXPECT_THAT(j.output, HasSubstr("\"arm\": \"canonical\",\n      \"run\": 0,"));
  EXPECT_THAT(j.output, HasSubstr("\"counts\": {\n    \"finished\": "));
}

TEST(Status, NewRunsUnreadableSummariesAndOtherFolders) {
  const std::string base = scratch_dir("status");
  // An empty folder is a run about to start; a run folder with only its config has no summary yet.
  EXPECT_EQ(run_command(snakebot_command("status " + base)).output, "new - - - " + base + "\n");
  fs::create_directories(base + "/exp/gt/run-00");
  write_config_toml(base + "/exp/gt/run-00", "[gp]\n");
  const CommandResult fresh = run_command(snakebot_command("status " + base + "/exp/gt/run-00"));
  EXPECT_EQ(fresh.exit_code, 0) << fresh.output;
  EXPECT_EQ(fresh.output, "new - - - " + base + "/exp/gt/run-00\n");
  RunSummary s;
  s.status = RunStatus::Stopped;
  s.stage = Stage::Locomotion;
  s.generation = 4;
  s.best_fitness = 0;
  fs::create_directories(base + "/exp/gt/run-01");
  write_summary(base + "/exp/gt/run-01", s);
  const CommandResult ex = run_command(snakebot_command("status " + base + "/exp"));
  EXPECT_EQ(ex.exit_code, 0) << ex.output;
  EXPECT_EQ(ex.output,
            "new - - - " + base + "/exp/gt/run-00\nstopped 1 4 0 " + base + "/exp/gt/run-01\n");
  // An unreadable summary: the run is listed, the error named, exit 2.
  spit(base + "/exp/gt/run-01/summary.json", "{\"status\": \"stopped\"");
  const CommandResult bad = run_command(snakebot_command("status " + base + "/exp"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("unreadable - - - " + base + "/exp/gt/run-01"));
  EXPECT_THAT(bad.output, HasSubstr("run-01/summary.json:1: not valid JSON"));
  const CommandResult bad_run = run_command(snakebot_command("status " + base + "/exp/gt/run-01"));
  EXPECT_EQ(bad_run.exit_code, 2);
  EXPECT_THAT(bad_run.output,
              HasSubstr("snakebot: error: " + base + "/exp/gt/run-01/summary.json:1:"));
  // Neither kind of folder, or no folder at all.
  fs::create_directories(base + "/other/notes");
  const CommandResult other = run_command(snakebot_command("status " + base + "/other"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("neither a run folder"));
  const CommandResult missing = run_command(snakebot_command("status " + base + "/missing"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("missing: not a folder"));
  fs::remove_all(base);
}

}  // namespace
}  // namespace snakebot::testing
