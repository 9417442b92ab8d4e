// Everything the simulation adds to an experiment's report (report/report.hpp's ReportExtras):
// the best genomes (for the Eq. 1 check), for the best finished run of each approach its replay
// page and Figure 6 panel, and the robustness table. The trials run through one BatchEvaluator
// (report/served_evaluator.hpp), each genome with the SimDef of the run that evolved it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "common/run/experiment_folder.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "report/best_rerun.hpp"
#include "report/figure6_panels.hpp"
#include "report/gnuplot.hpp"
#include "report/progress.hpp"
#include "report/report.hpp"

namespace snakebot::report {

struct SimulationOptions {
  int robustness_trials = 10;  // N unseen maps (one trial each) per genome; 0 skips robustness
  // How many of the N have their tall boxes rearranged (report/robustness.hpp arrangement_of());
  // none given: default_rearranged(N), half. Outside 0..N is an InputError.
  std::optional<int> rearranged_trials;
  std::uint64_t report_seed = 1;  // the unseen maps and trial seeds derive from it
  bool figure6 = true;            // draw the best run of each approach
  Figure6Map figure6_map = Figure6Map::Evolution;
  ReplayPages replays = ReplayPages::Write;
  double success_threshold = 100.0;  // "still above" in the robustness table
  Feedback feedback;                 // what goes to stderr while the trials run
};

// Best genomes (for the Eq. 1 check); for the best finished run of each approach its replay page
// (replay_best_genome(), trial 0) and Figure 6 (that trial, or the unseen map
// `options.figure6_map` says; each approach's panel and all of them stacked, fig6.png, on one x
// range); and the robustness table (its N trials per finished run, some with the tall boxes
// rearranged). Trials through `evaluator`, in this process without one. Progress goes to stderr.
// InputError if `options.rearranged_trials` is outside 0..N.
ReportExtras simulate_report_extras(const ExperimentFolder& ex,
                                    const std::filesystem::path& out_dir,
                                    const SimulationOptions& options, Rendering rendering,
                                    BatchEvaluator& evaluator);
ReportExtras simulate_report_extras(const ExperimentFolder& ex,
                                    const std::filesystem::path& out_dir,
                                    const SimulationOptions& options, Rendering rendering);

}  // namespace snakebot::report
