// The experiment report's page, report.md: its tables as Markdown and each of its sections, with
// the text that says what a table or figure shows and how its values are computed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/run/run_folder.hpp"
#include "report/experiment_statistics.hpp"
#include "report/gnuplot.hpp"
#include "report/report_extras.hpp"
#include "report/report_options.hpp"
#include "report/robustness.hpp"

namespace snakebot::report {

// Table 2 as Markdown: a column per approach, the paper's values below where it has them.
std::string table2_markdown(const std::vector<ApproachStatistics>& rows, const ReportOptions& o);
// The pairwise tests as Markdown: a table per metric, best-of-run first; each row with the test,
// its p, Holm's p, A12 and the Hodges–Lehmann shift with its interval.
std::string pairwise_markdown(const std::vector<PairTest>& tests);

// The sections of report.md in their order, each from its "#" or "##" heading on.
// The title and the experiment folder.
std::string report_heading(const ExperimentFolder& ex);
// Table 2, its CSV files and how its values are computed; `re_evaluated`: whether the report's
// re-evaluation gave robust values (then `robustness_note` says how they were computed).
std::string table2_section(const std::vector<ApproachStatistics>& stats,
                           const ReportOptions& options, bool re_evaluated,
                           const std::string& robustness_note);
// The pairwise tests, what each column is and how p and the intervals are computed.
std::string pairwise_section(const std::vector<PairTest>& tests);
// The ordering (highest arm first; the paper's GT > seeding > canonical by default) read off the
// pairwise tests on best-of-run and the robust value (read_ordering()): a table of its steps with
// their shifts, intervals and verdicts, the verdict per metric and the rule; or why it is not read.
std::string paper_question_section(const std::vector<PairTest>& tests,
                                   const std::vector<std::string>& ordering);
// "![what](<png>)" and a link to the vector file beside it, or why the figure was not rendered
// ("`<script>` not rendered: <message>"); a paragraph of report.md.
std::string figure_markdown(const FigureResult& f, const std::string& what);
// Figure 5 (or why it was not rendered) and what it shows.
std::string figure5_section(const FigureResult& figure5, const ReportOptions& options);
// The best genomes and the Eq. 1 check (best_genomes_markdown()).
std::string best_genomes_section(const ExperimentFolder& ex, const std::vector<BestOfRun>& genomes,
                                 const ReportOptions& options);
// Figure 6, stacked and per approach, or why it is not in the report.
std::string figure6_section(const ReportExtras& extras);
// A link per replay page, or why there is none.
std::string replays_section(const std::vector<ReplayLink>& replays);
// The robustness table on unseen maps and the figure of every run's robust value (if it was
// drawn: `robust_figure`), or why they are not in the report.
std::string robustness_section(const ReportExtras& extras, double threshold,
                               const std::optional<FigureResult>& robust_figure);
// The best genomes the simulation-backed parts could not use, and why; "" if none.
std::string simulation_problems_markdown(const std::vector<std::string>& problems);

}  // namespace snakebot::report
