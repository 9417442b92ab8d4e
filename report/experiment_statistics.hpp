// The statistics of an experiment's Table 2: per approach the best-of-run summary, the successes
// and Koza's computational effort over its finished runs; Mann–Whitney U tests between every pair
// of approaches; the runs counted against the design.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/run/run_folder.hpp"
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
  int successes = 0;           // finished runs whose best-of-run fitness > threshold
  double success_percent = 0;  // 100 · successes / finished_runs
  std::optional<int> population;
  std::string population_source;  // "--population", "config.toml" or why it is unknown
  EffortResult effort;            // over finished runs (empty if the population is unknown)
  // The robust value beside it: each finished run's best genome re-run on K unseen trials, its
  // mean fitness (RunRobustValue), summarised over the runs that have one (n = 0: none).
  SampleSummary robust;
  int robust_trials = 0;  // K, the unseen trials per genome (0 without robust values)
};

// Which per-run value a Mann–Whitney test compares.
enum class PairMetric : std::uint8_t {
  BestOfRun,  // summary.json best_fitness (the paper's metric)
  Robust,     // the best genome's mean fitness over the K unseen trials
};
std::string_view metric_name(PairMetric m);  // "best_of_run", "robust"

struct PairTest {
  PairMetric metric = PairMetric::BestOfRun;
  std::string a;
  std::string b;
  int n_a = 0;
  int n_b = 0;
  MannWhitneyResult test;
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
// Mann–Whitney U between every pair of approaches with at least one finished run each, on
// best-of-run fitness; then, for the pairs with robust values on both sides, on the robust value.
std::vector<PairTest> pairwise_tests(const ExperimentFolder& ex,
                                     const std::vector<RunRobustValue>& robust = {});

}  // namespace snakebot::report
