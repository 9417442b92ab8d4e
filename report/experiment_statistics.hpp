// The statistics of an experiment's Table 2: per approach the best-of-run summary, the successes
// and Koza's computational effort over its finished runs; a test between every pair of approaches
// (Wilcoxon signed-rank for arms that share stage 1, else Mann–Whitney U) with Holm's adjustment,
// A12 and the Hodges–Lehmann shift; the runs counted against the design.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "report/effect_size.hpp"
#include "report/paired_stats.hpp"
#include "report/report_options.hpp"
#include "report/robustness.hpp"
#include "report/stats.hpp"

namespace snakebot::report {

// The experiment folder as the report sees it: with a design, its arms in the design's order
// (an arm without any run folder yet included, with no run), then any other arm found on disk.
ExperimentFolder against_design(const ExperimentFolder& ex,
                                const std::optional<DesignedRuns>& design);

// The design's (arm, run) pairs that have no run folder in `ex`, in the design's order.
std::vector<std::pair<std::string, int>> missing_runs(const ExperimentFolder& ex,
                                                      const std::optional<DesignedRuns>& design);

// One approach's column of Table 2 (finished runs only).
struct ApproachStatistics {
  std::string approach;
  int total_runs = 0;              // run folders found
  std::optional<int> design_runs;  // runs the design has for this arm (none without a design)
  int finished_runs = 0;           // summary.json status "finished" (the sample)
  SampleSummary best_of_run;
  int successes = 0;  // finished runs whose best-of-run fitness > threshold
  int at_exit = 0;    // finished runs whose best-of-run reached kExitFitness (the cap)
  // Finished runs whose best genome scored its best-of-run on smooth terrain (the curriculum's
  // rough terrain was not yet on, or never came), and those whose summary does not say.
  int best_on_smooth = 0;
  int best_terrain_unknown = 0;
  double success_percent = 0;  // 100 · successes / finished_runs
  std::optional<int> population;
  std::string population_source;  // "--population", "config.toml" or why it is unknown
  EffortResult effort;            // over finished runs (empty if the population is unknown)
  // The robust value beside it: each finished run's best genome re-run on K unseen trials, its
  // mean fitness (RunRobustValue), summarised over the runs that have one (n = 0: none).
  SampleSummary robust;
  int robust_trials = 0;  // K, the unseen trials per genome (0 without robust values)
};

// Which per-run value a pairwise test compares.
enum class PairMetric : std::uint8_t {
  BestOfRun,  // summary.json best_fitness (the paper's metric)
  Robust,     // the best genome's mean fitness over the K unseen trials
  // The robust value of run r of an arm in shared_stage1 against that of shared stage-1 run r's
  // seed (the first genome of its pool, sensorless, copied into the run's generation 0), on the
  // same unseen trials: what the corridor stage added to the seed.
  RobustAgainstSeed,
};
std::string_view metric_name(PairMetric m);  // "best_of_run", "robust", "robust_vs_seed"

// The test a pair of approaches gets.
enum class PairTestKind : std::uint8_t {
  MannWhitney,         // two independent samples: the arms' finished runs
  WilcoxonSignedRank,  // paired: both arms share stage 1, run i of one against run i of the other
};
std::string_view test_name(PairTestKind k);  // "mann_whitney", "wilcoxon_signed_rank"

// The confidence level of the Hodges–Lehmann intervals in the report.
inline constexpr double kShiftConfidence = 0.95;

struct PairTest {
  PairMetric metric = PairMetric::BestOfRun;
  std::string a;
  std::string b;
  int n_a = 0;  // the values of a compared (paired: the pairs, n_a = n_b)
  int n_b = 0;
  PairTestKind test = PairTestKind::MannWhitney;
  std::optional<MannWhitneyResult> mann_whitney;  // set when test is MannWhitney
  std::optional<WilcoxonResult> wilcoxon;         // set when test is WilcoxonSignedRank
  double p_value = 1.0;                           // two-sided, of the test used
  double p_holm = 1.0;  // Holm-adjusted over the pairs of the same metric (one family per metric)
  double a12 = 0.5;     // Vargha–Delaney A12 of a over b: P(a > b) + ½ P(a = b)
  ShiftEstimate shift;  // Hodges–Lehmann shift of a − b (paired: of the run differences)
};

// The number of stage-1 generations in a run's stats.csv.
int stage1_generations(const RunFolder& run);
// The first stage-2 generation whose best exceeds `threshold`, counted cumulatively over both
// stages (stage-1 generations + stage-2 generation): a run's success generation i for the
// computational effort. Empty if none.
std::optional<int> success_generation(const RunFolder& run, double threshold);

// The statistics of Table 2 for every approach present; `robust` (robust_values() of the
// report's re-evaluation) fills the robust rows of the finished runs it covers.
std::vector<ApproachStatistics> table2(const ExperimentFolder& ex, const ReportOptions& options,
                                       const std::vector<RunRobustValue>& robust = {});
// A test between every pair of approaches with values on both sides, on best-of-run fitness; then,
// for the pairs with robust values on both sides, on the robust value. Two arms both in the
// design's shared_stage1 are paired: Wilcoxon signed-rank over the runs (matched by index) that
// have the value in both; any other pair: Mann–Whitney U over each arm's finished runs. Then, for
// each arm in shared_stage1, its robust values against those of the shared stage-1 runs' seeds
// (`robust` entries of approach kSharedStage1Folder), paired by run: RobustAgainstSeed,
// b = "stage1". Each test has its p Holm-adjusted within its metric, A12 and the Hodges–Lehmann
// shift at kShiftConfidence.
std::vector<PairTest> pairwise_tests(const ExperimentFolder& ex,
                                     const std::vector<RunRobustValue>& robust = {},
                                     const std::optional<DesignedRuns>& design = std::nullopt);

}  // namespace snakebot::report
