// The experiment report: Table 2 (best-of-run statistics, pairwise tests with effect sizes,
// computational effort), Figure 5 (convergence) and, when the caller supplies them, Figure 6 and
// the robustness table. Writes DIR/report/report.md with a CSV beside every table and PNGs via
// gnuplot.
//
// Its parts: the options (report_options.hpp), what simulation adds (report_extras.hpp), the
// statistics (experiment_statistics.hpp), the CSV files (report_csv.hpp), the page's sections
// (report_markdown.hpp, partial_experiment.hpp, best_genomes.hpp) and Figure 5 (figure5.hpp);
// this header brings them all, for the commands that write a report.
#pragma once

#include <filesystem>
#include <optional>

#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "report/best_genomes.hpp"
#include "report/experiment_statistics.hpp"
#include "report/figure5.hpp"
#include "report/gnuplot.hpp"
#include "report/partial_experiment.hpp"
#include "report/report_csv.hpp"
#include "report/report_extras.hpp"
#include "report/report_markdown.hpp"
#include "report/report_options.hpp"
#include "report/robustness.hpp"
#include "report/stats.hpp"

namespace snakebot::report {

struct ReportResult {
  std::filesystem::path markdown;
  int finished_runs = 0;
  int unfinished_runs = 0;  // run folders not finished, and the design's runs without a folder
  int missing_runs = 0;     // the design's runs without a run folder
  std::optional<int> design_runs;  // the design's runs, all arms
  FigureResult figure5;
};

// Reads only the runs' best.txt: writes the whole report of `ex` into `out_dir` (created if
// needed).
ReportResult write_report(const ExperimentFolder& ex, const std::filesystem::path& out_dir,
                          const ReportOptions& options, const ReportExtras& extras = {});

}  // namespace snakebot::report
