// A run's best genome re-run in the trial(s) that scored it: the check `snakebot eval --run`
// prints, and the recorded trial `snakebot replay --run`, `report --run` and the report's replay
// pages show. The trials go through a BatchEvaluator, each job with the run's own SimDef.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_result.hpp"
#include "report/replay_page.hpp"
#include "report/run_trials.hpp"

namespace snakebot::report {

// Whether the report writes a replay page (replay_<approach>.html) of each approach's best run.
enum class ReplayPages : std::uint8_t { Write, Skip };

// A run's best genome re-run in the trial(s) that scored it (`snakebot eval --run`).
struct BestRerun {
  Genome genome;                     // the run's best.xml
  double recorded = 0.0;             // the fitness the run recorded (summary.json best_fitness)
  EvolutionTrial evolved;            // the trial(s), by evolution_trial()
  SimDef def;                        // the run's simulation settings (run_sim_def)
  std::vector<TrialResult> results;  // one per evolved.trials, in order
  double rerun = 0.0;                // results' fitness combined by evolved.aggregate
};

// Reads the run folder `dir` and re-runs its best genome in evolution_trial()'s trials through
// `evaluator` (in this process without one), each job with the run's simulation settings.
// InputError naming the folder when it is not a run folder, its files are unreadable, it has no
// corridor-stage best genome yet (no summary.json or best.xml, or still in stage 1), or stats.csv
// has no row with the recorded best fitness.
BestRerun rerun_best_genome(const std::filesystem::path& dir, BatchEvaluator& evaluator);
BestRerun rerun_best_genome(const std::filesystem::path& dir);

// `snakebot replay --run DIR --trial K`'s page: rerun_best_genome(), then its trial `trial`
// (0-based) run once more, recorded, with the page's title (DIR/best.xml) and subtitle (the run,
// generation, scene, seed and recorded fitness).
struct RunReplay {
  BestRerun rerun;
  ReplayTrial page;
  std::size_t trial = 0;
  std::string which;        // "the trial", or "trial 1 (0..2) of the 3 trials"
  bool same_trial = false;  // the recorded trial gave the re-run's fitness and final pose
  bool identical = false;   // and the re-run gave the fitness the run recorded
};
// InputError as rerun_best_genome(), or when `trial` is not 0..the run's trials per genome − 1.
RunReplay replay_best_genome(const std::filesystem::path& dir, std::size_t trial,
                             BatchEvaluator& evaluator);
RunReplay replay_best_genome(const std::filesystem::path& dir, std::size_t trial);

}  // namespace snakebot::report
