// The experiment folder: its run folders' names, and the run folders found and read in order.
#include "common/run/experiment_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::input_error_of;

class ExperimentFolderFiles : public testing::ScratchDirTest {};

TEST_F(ExperimentFolderFiles, TheExperimentFolderLayout) {
  EXPECT_EQ(run_folder_name(7), "run-07");
  EXPECT_EQ(run_folder_name(123), "run-123");
  EXPECT_EQ(run_folder_path("exp", "gt-literal", 2), fs::path("exp/gt-literal/run-02"));
  EXPECT_EQ(run_folder_index("run-07"), 7);
  for (const char* bad : {"run-", "run-x1", "run--1", "run-+1", "run-1a", "RUN-01", "run_01"})
    EXPECT_EQ(run_folder_index(bad), std::nullopt) << bad;

  EXPECT_FALSE(is_experiment_folder(dir_));
  EXPECT_THAT(input_error_of([&] { read_experiment_folder(dir_); }), HasSubstr("no run folders"));
  RunSummary s;
  s.status = RunStatus::Finished;
  for (const auto& [arm, run] : std::vector<std::pair<std::string, int>>{
           {"zeta", 0}, {"gt", 1}, {"gt", 0}, {"canonical", 10}, {"canonical", 9}}) {
    fs::create_directories(run_folder_path(dir_, arm, run));
    write_summary(run_folder_path(dir_, arm, run), s);
    write_stats(run_folder_path(dir_, arm, run), {});
  }
  fs::create_directories(dir_ / "report" / "run-00");  // the report's folder is not an arm
  fs::create_directories(dir_ / "gt" / "notes");
  EXPECT_TRUE(is_experiment_folder(dir_));
  std::vector<std::string> order;
  for (const RunFolderPlace& p : list_run_folders(dir_))
    order.push_back(p.arm + "/" + std::to_string(p.index));
  EXPECT_EQ(order,
            (std::vector<std::string>{"canonical/9", "canonical/10", "gt/0", "gt/1", "zeta/0"}));
  const ExperimentFolder ex = read_experiment_folder(dir_);
  ASSERT_EQ(ex.arms.size(), 3u);
  EXPECT_EQ(ex.arms[1].name, "gt");
  ASSERT_EQ(ex.arms[1].runs.size(), 2u);
  EXPECT_EQ(ex.arms[1].runs[1].index, 1);
  EXPECT_EQ(ex.arms[1].runs[1].arm, "gt");
  EXPECT_TRUE(ex.arms[1].runs[1].finished());
  ASSERT_NE(find_run(ex, "canonical", 10), nullptr);
  EXPECT_EQ(find_run(ex, "canonical", 10)->dir, run_folder_path(dir_, "canonical", 10));
  EXPECT_EQ(find_run(ex, "canonical", 3), nullptr);
  EXPECT_EQ(find_run(ex, "seeding", 0), nullptr);
}

// A finished run folder of `rows` rows of `stage`, counting `evaluations` per row.
void write_rows(const fs::path& dir, Stage stage, int rows, std::uint64_t evaluations,
                double total_wall) {
  RunSummary s;
  s.status = RunStatus::Finished;
  s.stage = stage;
  std::vector<StatsRow> out;
  for (int g = 0; g < rows; ++g) {
    StatsRow r;
    r.stage = stage;
    r.generation = static_cast<std::uint32_t>(g);
    r.evaluations = evaluations * static_cast<std::uint64_t>(g + 1);
    r.simulations = r.evaluations - 1;
    r.best = 10.0 * (g + 1);
    r.wall_seconds = 2.0 * (g + 1);
    out.push_back(r);
  }
  // The summary counts 3 evaluations more than the last row: a stage-1 pool's re-run.
  s.evaluations = out.back().evaluations + (stage == Stage::Locomotion ? 3 : 0);
  s.simulations = out.back().simulations;
  s.wall_seconds = total_wall;
  fs::create_directories(dir);
  write_summary(dir, s);
  write_stats(dir, out);
}

TEST_F(ExperimentFolderFiles, APairedRunReadsWithItsSharedStage1) {
  write_rows(run_folder_path(dir_, "stage1", 0), Stage::Locomotion, 2, 100, 5.0);
  write_rows(run_folder_path(dir_, "gt", 0), Stage::Sensing, 3, 100, 7.0);
  write_rows(run_folder_path(dir_, "gt", 1), Stage::Sensing, 1, 100, 1.0);
  write_rows(run_folder_path(dir_, "canonical", 0), Stage::Sensing, 1, 100, 1.0);
  ExperimentFolder ex = read_experiment_folder(dir_);
  // The stage-1 runs are not an arm.
  ASSERT_EQ(ex.arms.size(), 2u);
  EXPECT_EQ(ex.arms[0].name, "canonical");
  ASSERT_EQ(ex.stage1.size(), 1u);
  EXPECT_EQ(ex.stage1[0].index, 0);

  attach_shared_stage1(ex, {"seeding", "gt"});
  const RunFolder& whole = ex.arms[1].runs[0];
  ASSERT_TRUE(whole.finished()) << whole.problem;
  ASSERT_EQ(whole.rows.size(), 5u);
  EXPECT_EQ(whole.rows[0].stage, Stage::Locomotion);
  EXPECT_EQ(whole.rows[1].evaluations, 200u);
  EXPECT_EQ(whole.rows[2].stage, Stage::Sensing);
  EXPECT_EQ(whole.rows[2].generation, 0u);
  // Stage 2's counters go on from stage 1's totals, the pool's re-run included.
  EXPECT_EQ(whole.rows[2].evaluations, 203u + 100u);
  EXPECT_EQ(whole.rows[4].evaluations, 203u + 300u);
  EXPECT_EQ(whole.rows[4].simulations, 199u + 299u);
  EXPECT_DOUBLE_EQ(whole.rows[4].wall_seconds, 5.0 + 6.0);
  EXPECT_EQ(whole.summary->evaluations, 203u + 300u);
  EXPECT_DOUBLE_EQ(whole.summary->wall_seconds, 12.0);
  EXPECT_EQ(whole.rows[4].best, 30.0);
  // Run 1 has no stage-1 run: no finished run, and the report says why.
  const RunFolder& orphan = ex.arms[1].runs[1];
  EXPECT_FALSE(orphan.finished());
  EXPECT_THAT(orphan.problem, HasSubstr("its shared stage-1 run stage1/run-01 is missing"));
  // The canonical arm is no paired arm: as it was.
  EXPECT_EQ(ex.arms[0].runs[0].rows.size(), 1u);
}

TEST_F(ExperimentFolderFiles, AnUnfinishedStage1LeavesItsPairedRunUnfinished) {
  write_rows(run_folder_path(dir_, "stage1", 0), Stage::Locomotion, 2, 100, 5.0);
  RunSummary running = read_summary(run_folder_path(dir_, "stage1", 0)).value();
  running.status = RunStatus::Stopped;
  write_summary(run_folder_path(dir_, "stage1", 0), running);
  write_rows(run_folder_path(dir_, "seeding", 0), Stage::Sensing, 1, 100, 1.0);
  ExperimentFolder ex = read_experiment_folder(dir_);
  attach_shared_stage1(ex, {"seeding", "gt"});
  EXPECT_THAT(ex.arms[0].runs[0].problem,
              HasSubstr("its shared stage-1 run stage1/run-00 is not finished (stopped)"));
}

}  // namespace
}  // namespace snakebot
