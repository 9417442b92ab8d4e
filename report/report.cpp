#include "report/report.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/robust_figure.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// The runs counted: finished run folders, the others, and the design's runs without a folder.
ReportResult count_runs(const ExperimentFolder& ex, const std::optional<DesignedRuns>& design,
                        const std::vector<std::pair<std::string, int>>& missing) {
  ReportResult result;
  for (const auto& a : ex.arms)
    for (const auto& r : a.runs)
      (r.finished() ? result.finished_runs : result.unfinished_runs)++;
  result.missing_runs = static_cast<int>(missing.size());
  result.unfinished_runs += result.missing_runs;
  if (design) result.design_runs = design->runs_per_arm * static_cast<int>(design->arms.size());
  return result;
}

// table2.csv, pairwise_tests.csv, effort.csv and runs.csv.
void write_statistics_csvs(const fs::path& out_dir, const ExperimentFolder& ex,
                           const ReportOptions& options,
                           const std::vector<ApproachStatistics>& stats,
                           const std::vector<PairTest>& tests) {
  write_text_file(out_dir / "table2.csv", table2_csv(stats));
  write_text_file(out_dir / "pairwise_tests.csv", pairwise_csv(tests));
  // The name of this file before it held the paired tests: a stale copy would contradict it.
  fs::remove(out_dir / "mann_whitney.csv");
  write_text_file(out_dir / "effort.csv", effort_csv(stats));
  write_text_file(out_dir / "runs.csv", runs_csv(ex, options));
}

// robustness.csv and robustness_trials.csv, when the report has a robustness table.
void write_robustness_csvs(const fs::path& out_dir, const ReportExtras& extras) {
  if (!extras.robustness) return;
  write_text_file(out_dir / "robustness.csv", robustness_csv(*extras.robustness));
  write_text_file(out_dir / "robustness_trials.csv",
                  robustness_trials_csv(extras.robustness_genomes, extras.robustness_trials,
                                        extras.robustness_fitness));
}

// report.md: its sections in order.
std::string report_page(const ExperimentFolder& ex, const ReportOptions& options,
                        const ReportExtras& extras, const std::vector<ApproachStatistics>& stats,
                        const std::vector<PairTest>& tests,
                        const std::vector<std::pair<std::string, int>>& missing, bool re_evaluated,
                        const FigureResult& figure5,
                        const std::optional<FigureResult>& robust_figure) {
  std::string md = report_heading(ex);
  md += partial_experiment_markdown(ex, options.design, missing);
  md += table2_section(stats, options, re_evaluated, extras.robustness_note);
  md += pairwise_section(tests);
  md += paper_question_section(tests, options.ordering);
  md += figure5_section(figure5, options);
  md += best_genomes_section(ex, extras.best_genomes, options);
  md += figure6_section(extras);
  md += replays_section(extras.replays);
  md += robustness_section(extras, options.success_threshold, robust_figure);
  md += simulation_problems_markdown(extras.simulation_problems);
  return md;
}

}  // namespace

ReportResult write_report(const ExperimentFolder& found, const fs::path& out_dir,
                          const ReportOptions& options, const ReportExtras& extras) {
  fs::create_directories(out_dir);
  // Every arm of the design has its column, with or without run folders.
  const ExperimentFolder ex = against_design(found, options.design);
  const std::vector<RunRobustValue> robust =
      robust_values(extras.robustness_genomes, extras.robustness_fitness);
  const std::vector<ApproachStatistics> stats = table2(ex, options, robust);
  const std::vector<PairTest> tests = pairwise_tests(ex, robust, options.design);
  const std::vector<std::pair<std::string, int>> missing = missing_runs(ex, options.design);

  ReportResult result = count_runs(ex, options.design, missing);
  result.markdown = out_dir / "report.md";
  write_statistics_csvs(out_dir, ex, options, stats, tests);
  result.figure5 =
      write_figure5(ex, out_dir, options.rendering, options.success_threshold, options.figure5_x,
                    options.design ? options.design->shared_stage1 : std::vector<std::string>{});
  write_robustness_csvs(out_dir, extras);
  std::optional<FigureResult> robust_figure;
  if (!robust.empty())
    robust_figure = write_robust_figure(robust_groups(ex, robust), robust.front().trials, out_dir,
                                        options.rendering);
  write_text_file(result.markdown, report_page(ex, options, extras, stats, tests, missing,
                                               !robust.empty(), result.figure5, robust_figure));
  return result;
}

}  // namespace snakebot::report
