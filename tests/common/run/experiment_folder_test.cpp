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
}

}  // namespace
}  // namespace snakebot
