// The experiment report: Table 2 (best-of-run statistics, Mann–Whitney U tests, computational
// effort), Figure 5 (convergence) and, when the caller supplies them, Figure 6 and the robustness
// table. Writes DIR/report/report.md with a CSV beside every table and PNGs via gnuplot.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/experiment_folder.hpp"
#include "common/run_folder.hpp"
#include "report/figure5.hpp"
#include "report/gnuplot.hpp"
#include "report/robustness.hpp"
#include "report/stats.hpp"

namespace snakebot::report {

// What the experiment's design asks for (DIR/experiment.toml, read by the command that has the
// design's reader): the report counts the run folders against it and names the runs missing.
struct DesignedRuns {
  std::string source;             // the design file, for the text
  std::vector<std::string> arms;  // in the design's order
  int runs_per_arm = 0;
};

struct ReportOptions {
  double success_threshold = 100.0;  // fitness a run must exceed to count as successful
  double effort_z = 0.99;            // wanted probability of success for Koza's effort
  std::optional<int> population;     // M; overrides population_size of the runs' config.toml
  Rendering rendering = Rendering::Render;
  std::optional<DesignedRuns> design;          // none: count against the run folders found
  Figure5X figure5_x = Figure5X::Generations;  // Figure 5 against generations or evaluations
};

// The experiment folder as the report sees it: with a design, its arms in the design's order
// (an arm without any run folder yet included, with no run), then any other arm found on disk.
ExperimentFolder against_design(const ExperimentFolder& ex,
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

// Markdown and CSV forms of the tables (exactly what report.md and the CSV files hold).
std::string table2_markdown(const std::vector<ApproachStatistics>& rows, const ReportOptions& o);
std::string table2_csv(const std::vector<ApproachStatistics>& rows);
std::string pairwise_markdown(const std::vector<PairTest>& tests);
std::string pairwise_csv(const std::vector<PairTest>& tests);
std::string effort_csv(const std::vector<ApproachStatistics>& rows);
// Every run folder, then (status "missing") each run of the design without a folder.
std::string runs_csv(const ExperimentFolder& ex, const ReportOptions& o);
// The design's (arm, run) pairs that have no run folder in `ex`, in the design's order.
std::vector<std::pair<std::string, int>> missing_runs(const ExperimentFolder& ex,
                                                      const std::optional<DesignedRuns>& design);

// What the simulation-backed parts add to a report (filled by the caller that can simulate).
// One approach's Figure 6: the plot and a line saying what it shows (run, map, fitness).
struct Figure6Panel {
  std::string approach;
  FigureResult figure;
  std::string caption;  // with the run, the trial's fitness, map and trial seeds
};

// One approach's replay page, a file beside report.md: its best run's best genome in 3D in the
// trial that scored it, as `snakebot replay --run` writes it.
struct ReplayLink {
  std::string approach;
  int run = 0;
  std::string file;  // e.g. "replay_gt.html"
  std::string text;  // what it shows: the trial, its fitness, the re-run's check
};

struct ReportExtras {
  // The best genomes of finished runs (read from their best.xml), for the Eq. 1 check.
  std::vector<BestOfRun> best_genomes;
  std::optional<std::vector<RobustnessRow>> robustness;  // per approach
  std::string robustness_note;                           // how it was computed (maps, seeds)
  std::vector<BestOfRun> robustness_genomes;             // the genomes re-evaluated ...
  std::vector<std::vector<double>> robustness_fitness;   // ... and their fitness per unseen trial
  std::vector<std::string> simulation_problems;          // best.xml or config.toml not usable
  std::vector<Figure6Panel> figure6;                     // one per approach shown
  std::optional<FigureResult> figure6_stacked;           // all of them in one figure (fig6.png)
  std::string figure6_note;                              // which map and trial they show
  std::vector<ReplayLink> replays;                       // one per approach with a page
};

struct ReportResult {
  std::filesystem::path markdown;
  int finished_runs = 0;
  int unfinished_runs = 0;  // run folders not finished, and the design's runs without a folder
  int missing_runs = 0;     // the design's runs without a run folder
  std::optional<int> design_runs;  // the design's runs, all arms
  FigureResult figure5;
};

// The report's opening: "All N runs finished", or "Partial experiment: k of n runs finished"
// (n from the design when there is one) with a count per arm, every run folder left out of the
// statistics and why, and the design's runs without a folder.
std::string partial_experiment_markdown(const ExperimentFolder& ex,
                                        const std::optional<DesignedRuns>& design,
                                        const std::vector<std::pair<std::string, int>>& missing);

// The "Best genomes" section: per approach the best finished run's best.txt (its simplified
// infix form) and, for the genomes in `genomes`, whether a tree has a part of the Eq. 1 form.
std::string best_genomes_markdown(const ExperimentFolder& ex, const std::vector<BestOfRun>& genomes,
                                  const ReportOptions& options);

// Reads only the runs' best.txt: writes the whole report of `ex` into `out_dir` (created if
// needed).
ReportResult write_report(const ExperimentFolder& ex, const std::filesystem::path& out_dir,
                          const ReportOptions& options, const ReportExtras& extras = {});

}  // namespace snakebot::report
