// A stopped run resumed, with a stand-in for the simulation (evolution_fixture.hpp): bit-identical
// to one that never stopped under every policy, the stop named alike by log, summary.json and
// checkpoint, and a checkpoint from before the hall of fame.
#include "master/evolution.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "common/base/text_file.hpp"
#include "common/run/best_files.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "evolution_fixture.hpp"
#include "support/files.hpp"
#include "support/run_folder_fixture.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using testing::config;
using testing::FakeEvaluator;
using ::testing::HasSubstr;
using testing::scratch;
using testing::slurp;
using testing::stats_without_wall;

// Stopped at several points (both stages, across the hand-over) and continued: the run of one
// that never stopped, under every trial-seed and map policy and every stage-1 stop.
TEST(EvolutionPolicies, ResumeIsBitIdenticalUnderEveryPolicy) {
  const char* stops[] = {"first", "pool", "generations"};
  int combination = 0;
  for (const char* seeds : {"stage", "generation"})
    for (const char* map : {"fixed", "run", "generation"}) {
      // Each stage-1 stop with two of the six (seeds, map) pairs (checkpoints are fsynced: the
      // full product would cost seconds for nothing the pairs do not show).
      const char* stop = stops[combination++ % 3];
      const RunConfig c =
          config({std::string("fitness.trial_seeds=\"") + seeds + "\"",
                  std::string("fitness.map=\"") + map + "\"",
                  std::string("run.stage1_stop=\"") + stop + "\"", "run.target_fitness=140",
                  "fitness.curriculum=\"threshold\"", "fitness.rough_threshold=120"});
      const std::string label = std::string(seeds) + "_" + map + "_" + stop;
      const std::string ref = scratch("ref_" + label);
      FakeEvaluator whole;
      ASSERT_EQ(start_run(c, ref, whole), EvolveOutcome::Finished);
      // Stopped in the second generation, in the middle and in the last one.
      const std::size_t n = whole.batches.size();
      ASSERT_GE(n, 3u) << label;
      for (std::size_t stop_at : std::set<std::size_t>{2, n / 2 + 1, n}) {
        const std::string dir = scratch("resumed_" + label);
        FakeEvaluator first(stop_at);
        ASSERT_EQ(start_run(c, dir, first), EvolveOutcome::Stopped);
        FakeEvaluator rest;
        ASSERT_EQ(continue_run(c, dir, rest, CheckpointFallback::Never), EvolveOutcome::Finished);
        EXPECT_EQ(stats_without_wall(dir), stats_without_wall(ref)) << label << " " << stop_at;
        EXPECT_EQ(slurp(dir + "/best.xml"), slurp(ref + "/best.xml")) << label;
        EXPECT_EQ(slurp(dir + "/pool.xml"), slurp(ref + "/pool.xml")) << label;
        EXPECT_EQ(slurp(dir + "/hall_of_fame.xml"), slurp(ref + "/hall_of_fame.xml")) << label;
        EXPECT_EQ(format_summary(testing::summary_without_processes(dir)),
                  format_summary(testing::summary_without_processes(ref)))
            << label;
        fs::remove_all(dir);
      }
      fs::remove_all(ref);
    }
}

// Where a stopped run stands, as the log's stop line, summary.json and checkpoint.xml say it: all
// three name the last checkpoint's stage and generation (the log used to name the generation
// being evaluated, one further, or stage 2 while the checkpoint held stage 1's last).
struct StopPlace {
  std::string log;      // "stage S generation G", or "none" before the first checkpoint
  std::string summary;  // the same from summary.json
  std::string checkpoint;
};

StopPlace stop_place(const std::string& dir) {
  StopPlace p;
  const std::string log = slurp(dir + "/log.txt");
  const auto at = log.rfind("] stopped ");
  EXPECT_NE(at, std::string::npos) << dir << ": no stop line in the log";
  if (at == std::string::npos) return p;
  const std::string line = log.substr(at, log.find('\n', at) - at);
  const auto c = line.find("checkpoint of ");
  p.log = c == std::string::npos ? "none" : line.substr(c + 14, line.find(" is valid") - c - 14);
  const std::optional<RunSummary> s = read_summary(dir);
  if (s && s->status == RunStatus::Stopped)
    p.summary = "stage " + std::to_string(stage_number(s->stage)) + " generation " +
                std::to_string(s->generation);
  p.checkpoint = "none";
  if (fs::exists(dir + "/checkpoint.xml")) {
    const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
    p.checkpoint = "stage " + std::to_string(stage_number(cp.stage)) + " generation " +
                   std::to_string(cp.generation);
    EXPECT_EQ(s->evaluations, cp.evaluations) << dir;
    EXPECT_EQ(s->wall_seconds, round_to_milliseconds(cp.wall_seconds)) << dir;
  }
  return p;
}

TEST(EvolutionStop, LogSummaryAndCheckpointNameTheSameGeneration) {
  const RunConfig c =
      config({"fitness.trial_seeds=\"generation\"", "run.stage1_stop=\"generations\""});
  FakeEvaluator whole;
  ASSERT_EQ(start_run(c, scratch("stop_whole"), whole), EvolveOutcome::Finished);
  // Every batch of the run, the first (nothing on disk yet) and the first of stage 2 included.
  for (std::size_t stop_at = 1; stop_at <= whole.batches.size(); ++stop_at) {
    const std::string dir = scratch("stop_at");
    FakeEvaluator stopping(stop_at);
    ASSERT_EQ(start_run(c, dir, stopping), EvolveOutcome::Stopped);
    const StopPlace p = stop_place(dir);
    EXPECT_EQ(p.log, p.checkpoint) << "batch " << stop_at;
    if (stop_at > 1) {
      EXPECT_EQ(p.summary, p.checkpoint) << "batch " << stop_at;
    }
    // Stopped again before this session completes a generation: the checkpoint resumed from.
    if (stop_at == 5) {
      FakeEvaluator at_once(1);
      ASSERT_EQ(continue_run(c, dir, at_once, CheckpointFallback::Never), EvolveOutcome::Stopped);
      const StopPlace again = stop_place(dir);
      EXPECT_EQ(again.log, p.checkpoint);
      EXPECT_EQ(again.summary, p.checkpoint);
    }
  }
}

// A checkpoint of a snakebot before the hall of fame (no <hall_of_fame>), resumed at every
// generation: the run goes on bit-identically, and its hall begins at the checkpoint's
// generation, says so, and holds every entry of the uninterrupted run's hall scored there or
// later (the rest are not known to it).
TEST(EvolutionHallOfFame, ACheckpointWithoutOneResumesWithAHallThatBeginsThere) {
  const RunConfig c = config({"fitness.curriculum=\"threshold\"", "fitness.rough_threshold=120",
                              "fitness.trial_seeds=\"generation\"", "run.hall_of_fame=4"});
  const std::string ref = scratch("hall_old_ref");
  FakeEvaluator whole;
  ASSERT_EQ(start_run(c, ref, whole), EvolveOutcome::Finished);
  const HallOfFame full = read_hall_of_fame_file(ref + "/" + kHallOfFameFile);
  // Not vacuous: rough terrain comes in the middle of stage 2, so some checkpoint's terrain is
  // the next generation's, not the one that scored its population.
  std::set<Terrain> stage2_terrains;
  for (const StatsRow& row : read_stats(ref))
    if (row.stage == Stage::Sensing) stage2_terrains.insert(row.terrain);
  EXPECT_EQ(stage2_terrains.size(), 2u);
  for (std::size_t stop_at = 2; stop_at <= whole.batches.size(); ++stop_at) {
    const std::string label = "stopped at batch " + std::to_string(stop_at);
    const std::string dir = scratch("hall_old");
    FakeEvaluator first(stop_at);
    ASSERT_EQ(start_run(c, dir, first), EvolveOutcome::Stopped);
    CheckpointState old = read_checkpoint(dir + "/checkpoint.xml");
    const GenerationPlace at{old.stage, old.generation};
    old.hall_of_fame.reset();
    write_file_atomically(dir + "/checkpoint.xml", checkpoint_to_text(old));
    fs::remove(dir + "/" + kHallOfFameFile);
    FakeEvaluator rest;
    ASSERT_EQ(continue_run(c, dir, rest, CheckpointFallback::Never), EvolveOutcome::Finished);
    EXPECT_EQ(stats_without_wall(dir), stats_without_wall(ref)) << label;
    EXPECT_EQ(slurp(dir + "/best.xml"), slurp(ref + "/best.xml")) << label;
    EXPECT_EQ(slurp(dir + "/pool.xml"), slurp(ref + "/pool.xml")) << label;
    EXPECT_THAT(slurp(dir + "/log.txt"), HasSubstr("the checkpoint has no hall of fame"));
    const HallOfFame hall = read_hall_of_fame_file(dir + "/" + kHallOfFameFile);
    EXPECT_EQ(hall.begins, at) << label;
    const auto place = [](Stage s, std::uint32_t g) { return std::pair(stage_number(s), g); };
    for (const HallOfFameEntry& e : hall.entries)
      EXPECT_GE(place(e.stage, e.generation), place(at.stage, at.generation)) << label;
    for (const HallOfFameEntry& e : full.entries) {
      if (place(e.stage, e.generation) < place(at.stage, at.generation)) continue;
      EXPECT_NE(std::find(hall.entries.begin(), hall.entries.end(), e), hall.entries.end())
          << label << ": stage " << stage_number(e.stage) << " generation " << e.generation;
    }
    // Begun at generation 0 of a stage, the hall has all of that stage.
    if (at.generation == 0) {
      EXPECT_EQ(hall.of_stage(at.stage), full.of_stage(at.stage)) << label;
    }
    // The final checkpoint holds that hall, and passes the checks of a resume.
    EXPECT_EQ(read_checkpoint(dir + "/checkpoint.xml").hall_of_fame, hall) << label;
    FakeEvaluator none;
    EXPECT_EQ(continue_run(c, dir, none, CheckpointFallback::Never), EvolveOutcome::Finished);
    fs::remove_all(dir);
  }
  fs::remove_all(ref);
}

}  // namespace
}  // namespace snakebot
