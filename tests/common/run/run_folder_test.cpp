// A run folder as a whole: read at once (a damaged one recorded, not thrown), and where a new run
// may go.
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/run/best_files.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/run_lock.hpp"
#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::input_error_of;

class RunFolderFiles : public testing::ScratchDirTest {};

TEST_F(RunFolderFiles, EveryFileIsRead) {
  RunSummary s;
  s.status = RunStatus::Stopped;
  s.approach = "gt";
  s.best_fitness = 0.1 + 0.2;
  write_summary(dir_, s);
  const std::vector<StatsRow> rows = {
      StatsRow{Stage::Locomotion, 0, 50, 50, 23.2, 2.1, 0, 4.6, 9.03, Terrain::Smooth, 4.666,
               Incidents{0, 0, 0, 0}, GenerationFigures{50, 50, 0, 48, 3.79}},
      StatsRow{Stage::Sensing, 8, 450, 440, 120, 60, 50, 10, 30, Terrain::Rough, 12.5,
               std::nullopt}};
  write_stats(dir_, rows);
  write_config_toml(dir_, "# effective\n[gp]\npopulation_size = 7\n");
  const RunFolder run = read_run_folder(dir_, "gt", 3);
  EXPECT_EQ(run.summary, s);
  EXPECT_EQ(run.rows, rows);
  EXPECT_EQ(run.population, 7);
  EXPECT_EQ(run.problem, "");
  EXPECT_EQ(run.status_label(), "stopped");
  EXPECT_FALSE(run.finished());
  EXPECT_TRUE(is_run_folder(dir_));
}

TEST_F(RunFolderFiles, ADamagedFolderIsRecordedNotThrown) {
  EXPECT_FALSE(is_run_folder(dir_));
  EXPECT_EQ(read_run_folder(dir_).status_label(), "no summary");
  testing::spit(dir_ / kSummaryFile, "{\"status\": ");
  const RunFolder broken = read_run_folder(dir_);
  EXPECT_EQ(broken.status_label(), "unreadable");
  EXPECT_THAT(broken.problem, HasSubstr("summary.json:1: not valid JSON"));
  RunSummary finished;
  finished.status = RunStatus::Finished;
  write_summary(dir_, finished);
  const RunFolder no_stats = read_run_folder(dir_);
  EXPECT_FALSE(no_stats.finished());
  EXPECT_THAT(no_stats.problem, HasSubstr("stats.csv: missing"));
  write_stats(dir_, {});
  testing::spit(dir_ / kConfigFile, "[gp]\npopulation_size = \"many\"\n");
  EXPECT_THAT(read_run_folder(dir_).problem,
              HasSubstr("config.toml:2: gp.population_size must be an integer >= 1"));
  testing::spit(dir_ / kConfigFile, "[gp]\n");
  const RunFolder fine = read_run_folder(dir_);
  EXPECT_TRUE(fine.finished());
  EXPECT_EQ(fine.population, std::nullopt);
}

TEST_F(RunFolderFiles, ANewRunGoesOnlyWhereItOverwritesNothingOfTheUsers) {
  const std::string out = "--out " + dir_.string();
  EXPECT_EQ(input_error_of([&] { check_new_run_folder(dir_ / "new"); }), "");
  EXPECT_EQ(input_error_of([&] { check_new_run_folder(dir_); }), "");  // empty
  // A run that never wrote a checkpoint (killed in its first generation) may start again, with
  // the temporary files of its killed writes.
  testing::spit(dir_ / kConfigFile, std::string(kConfigHeader) + "\n[run]\n");
  testing::spit(dir_ / kLogFile, "log\n");
  testing::spit(dir_ / kHallOfFameFile, "<hall_of_fame/>\n");
  testing::spit(dir_ / kLockFile, "");
  testing::spit(dir_ / "stats.csv.tmp.123.4", "partial");
  EXPECT_EQ(input_error_of([&] { check_new_run_folder(dir_); }), "");
  // A user's file beside it.
  testing::spit(dir_ / "notes.txt", "mine\n");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr(out + ": exists and is not a run folder (it holds notes.txt)"));
  fs::remove(dir_ / "notes.txt");
  // A config.toml snakebot did not write.
  testing::spit(dir_ / kConfigFile, "[run]\napproach = \"gt\"\n");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr("a config.toml snakebot did not write"));
  // Run files without snakebot's config.toml.
  fs::remove(dir_ / kConfigFile);
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr("not a run folder (it holds hall_of_fame.xml, log.txt but no config.toml "
                        "snakebot wrote)"));
  fs::remove(dir_ / kLogFile);
  fs::remove(dir_ / kHallOfFameFile);
  EXPECT_EQ(input_error_of([&] { check_new_run_folder(dir_); }), "");  // lock and temporaries
  // A run to resume.
  testing::spit(dir_ / kPreviousCheckpointFile, "x");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr("already holds a run (checkpoint.prev.xml); resume it with snakebot "
                        "evolve --resume " +
                        dir_.string() + " --fallback-previous"));
  testing::spit(dir_ / kCheckpointFile, "x");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_); }),
              HasSubstr("already holds a run (checkpoint.xml)"));
  // Many files are listed by the first three.
  for (int i = 0; i < 5; ++i)
    testing::spit(dir_ / "sub" / ("f" + std::to_string(i)), "");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_ / "sub"); }),
              HasSubstr("(it holds f0, f1, f2 and 2 more)"));
  testing::spit(dir_ / "file", "");
  EXPECT_THAT(input_error_of([&] { check_new_run_folder(dir_ / "file"); }),
              HasSubstr("exists and is not a folder"));
}

}  // namespace
}  // namespace snakebot
