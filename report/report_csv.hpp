// The CSV files beside the experiment report's tables, as text: Table 2, the Mann–Whitney tests,
// the effort curves, every run, and the robustness re-runs' trials.
#pragma once

#include <string>
#include <vector>

#include "common/run/run_folder.hpp"
#include "report/experiment_statistics.hpp"
#include "report/report_options.hpp"
#include "report/robustness.hpp"

namespace snakebot::report {

// table2.csv: a row per approach, full precision (%.17g); empty cells where a value is unknown.
std::string table2_csv(const std::vector<ApproachStatistics>& rows);
// mann_whitney.csv: a row per test, best-of-run tests first.
std::string pairwise_csv(const std::vector<PairTest>& tests);
// effort.csv: per approach and generation, P(M, i) and I(M, i, z).
std::string effort_csv(const std::vector<ApproachStatistics>& rows);
// runs.csv: every run folder, then (status "missing") each run of the design without a folder.
std::string runs_csv(const ExperimentFolder& ex, const ReportOptions& o);
// robustness_trials.csv: each re-run genome's fitness on each of its unseen trials.
std::string robustness_trials_csv(const std::vector<BestOfRun>& genomes,
                                  const std::vector<std::vector<double>>& fitness);

}  // namespace snakebot::report
