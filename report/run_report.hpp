// The picture of one run (`snakebot report --run DIR`), for users of single evolutions: its
// convergence, its best bot's trajectory over the corridor map of the trial that scored it, and
// that trial's replay page, with a report.md that says what each shows.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "report/best_rerun.hpp"
#include "report/gnuplot.hpp"
#include "report/progress.hpp"

namespace snakebot::report {

struct RunReportOptions {
  double success_threshold = 100.0;  // the dashed line of the convergence plot
  Rendering rendering = Rendering::Render;
  ReplayPages replay = ReplayPages::Write;
  Feedback feedback;
};

struct RunReportResult {
  std::filesystem::path markdown;  // OUT/report.md
  FigureResult convergence;
  std::optional<FigureResult> trajectory;  // none: no corridor-stage best genome yet (see `why`)
  std::optional<std::filesystem::path> replay;
  std::string why;  // why there is no trajectory or replay ("" if there are both, or asked not)
};

// Writes into `out_dir`: report.md, convergence.{gp,png,pdf} with convergence_stage<S>.dat,
// trajectory.{gp,png,pdf} with trajectory.dat and trajectory_map.dat, and replay.html (the page
// `snakebot replay --run DIR` writes). A run still in stage 1, or without a best genome yet, gets
// its convergence and report.md alone, which say why. InputError naming the folder when it is not
// a run folder, its files cannot be read, or it has no generation yet.
RunReportResult write_run_report(const std::filesystem::path& run_dir,
                                 const std::filesystem::path& out_dir,
                                 const RunReportOptions& options, BatchEvaluator& evaluator);

}  // namespace snakebot::report
