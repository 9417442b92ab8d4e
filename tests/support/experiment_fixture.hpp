// A small experiment folder for the report's tests, written by the real writers: canonical runs
// of best-of-run fitness 20, 40, 60 and 105; gt runs of 90, 110 and 125 after 3 stage-1
// generations each. Needs snakebot_master (the run config).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "report/robustness.hpp"
#include "support/run_folder_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot::testing {

// A run whose stage-2 best fitness climbs linearly from `start` to `final_best` over `gens`
// generations, after `stage1` sensorless generations.
inline void write_linear_run(const std::filesystem::path& exp, const std::string& approach,
                             int index, double final_best, int gens, int stage1,
                             RunStatus status = RunStatus::Finished, double start = 10.0) {
  std::vector<StatsRow> rows;
  std::uint64_t evals = 0;
  for (int g = 0; g < stage1; ++g) {
    evals += 20;
    rows.push_back(StatsRow{Stage::Locomotion, static_cast<std::uint32_t>(g), evals, 20,
                            50.0 + 5.0 * g, 30, 30, 5, 12, Terrain::Smooth, 1, Incidents{}});
  }
  for (int g = 0; g < gens; ++g) {
    evals += 20;
    const double best = gens == 1 ? final_best : start + (final_best - start) * g / (gens - 1);
    rows.push_back(StatsRow{Stage::Sensing, static_cast<std::uint32_t>(g), evals, 20, best, 20, 20,
                            4, 15, best >= 60 ? Terrain::Rough : Terrain::Smooth, 2, Incidents{}});
  }
  RunSummary s = corridor_summary(final_best, static_cast<std::uint32_t>(gens - 1), status);
  s.approach = approach;
  s.seed = static_cast<std::uint64_t>(100 + index);
  s.evaluations = s.simulations = evals;
  s.wall_seconds = 3.5;
  s.reached_target = final_best >= 120;
  write_run_folder(run_folder_path(exp, approach, index), s, rows,
                   {"run.approach=\"" + approach + "\"", "gp.population_size=20"});
}

// Shared stage-1 run `index` of experiment `exp` (DIR/stage1/run-NN, as `snakebot experiment`
// writes it: approach seeding, stages "stage1") with sensorless bests `bests`, one a generation.
inline void write_shared_stage1_run(const std::filesystem::path& exp, int index,
                                    const std::vector<double>& bests,
                                    RunStatus status = RunStatus::Finished) {
  std::vector<StatsRow> rows;
  for (std::size_t g = 0; g < bests.size(); ++g)
    rows.push_back(stats_row(Stage::Locomotion, static_cast<std::uint32_t>(g), bests[g]));
  RunSummary s =
      corridor_summary(bests.back(), static_cast<std::uint32_t>(bests.size() - 1), status);
  s.stage = Stage::Locomotion;
  write_run_folder(run_folder_path(exp, kSharedStage1Folder, index), s, rows,
                   {"run.approach=\"seeding\"", "run.stages=\"stage1\""});
}

// The experiment folder in a fresh temporary folder `dir_`, removed after the test.
class ExperimentFolderTest : public snakebot::testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    // canonical: 20, 40, 60, 105 (the last succeeds at generation 4 of 5).
    write_linear_run(dir_, "canonical", 0, 20, 5, 0);
    write_linear_run(dir_, "canonical", 1, 40, 5, 0);
    write_linear_run(dir_, "canonical", 2, 60, 5, 0);
    write_linear_run(dir_, "canonical", 3, 105, 5, 0);
    // gt: 3 stage-1 generations each; 90, 110, 125 (ends early at generation 2 of 3).
    write_linear_run(dir_, "gt", 0, 90, 4, 3);
    write_linear_run(dir_, "gt", 1, 110, 4, 3);
    write_linear_run(dir_, "gt", 2, 125, 3, 3);
  }
};

// Robust values for the fixture's finished runs (canonical 0..3, gt 0..2), and one for a run that
// is not finished (gt 9: no such run), which must stay out.
inline std::vector<report::RunRobustValue> fixture_robust_values() {
  return {{"canonical", 0, 10, 5.0},  {"canonical", 1, 10, 7.0}, {"canonical", 2, 10, 9.0},
          {"canonical", 3, 10, 30.0}, {"gt", 0, 10, 40.0},       {"gt", 1, 10, 50.0},
          {"gt", 2, 10, 60.0},        {"gt", 9, 10, 1000.0}};
}

}  // namespace snakebot::testing
