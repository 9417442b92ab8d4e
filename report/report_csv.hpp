// The CSV files beside the experiment report's tables, as text: Table 2, the pairwise tests,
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
// pairwise_tests.csv (mann_whitney.csv before the paired tests): a row per pair and metric,
// best-of-run first; empty cells for the other test's statistics and a missing interval.
std::string pairwise_csv(const std::vector<PairTest>& tests);
// effort.csv: per approach and generation, P(M, i) and I(M, i, z).
std::string effort_csv(const std::vector<ApproachStatistics>& rows);
// runs.csv: every run folder, then (status "missing") each run of the design without a folder.
std::string runs_csv(const ExperimentFolder& ex, const ReportOptions& o);
// robustness_trials.csv: each re-run genome's fitness on each of its unseen `trials`, with the
// trial's arrangement of the tall boxes.
std::string robustness_trials_csv(const std::vector<BestOfRun>& genomes,
                                  const std::vector<UnseenTrial>& trials,
                                  const std::vector<std::vector<double>>& fitness);

}  // namespace snakebot::report
