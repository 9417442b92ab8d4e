// The figure of the robust value: every finished run's best genome re-run on the unseen maps,
// one point per run, per arm and for the shared stage-1 seeds (panel a), and against the run's
// best-of-run fitness (panel b), so that a reader sees the metric the reading rests on and how
// little the capped best-of-run says about it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/run/experiment_folder.hpp"
#include "report/gnuplot.hpp"
#include "report/robustness.hpp"

namespace snakebot::report {

// One group of panel (a): an arm's runs, or the shared stage-1 seeds.
struct RobustGroup {
  std::string name;                   // the arm, or kSharedStage1Folder for the seeds
  std::string label;                  // its x tick: the arm, or "stage-1 seeds"
  std::string colour;                 // "#rrggbb", the arm's colour in every figure
  std::vector<double> robust;         // robust value of each run, fitness, in `runs`' order
  std::vector<double> best_of_run;    // each run's best_fitness (NaN for a seed: no corridor best)
  std::vector<int> runs;              // run indices
  double q1 = 0, median = 0, q3 = 0;  // quartiles of `robust` (R's type 7)
};

// The groups of `values` (robust_values()'s result): the arms in the experiment folder's order,
// then the seeds; groups without a value are left out. Each run's best-of-run is its summary's
// best_fitness; an arm's value whose run folder `ex` does not hold (with a summary) is left out.
std::vector<RobustGroup> robust_groups(const ExperimentFolder& ex,
                                       const std::vector<RunRobustValue>& values);

// Where run `run`'s point sits in its group's column: an offset in [−0.25, 0.25) from the run
// index alone (a golden-ratio sequence), so that tied values stay apart and the figure is the
// same every time.
double robust_jitter(int run);

// Writes robust_values.dat (group, x, robust value, best-of-run, run, one row per run; two blank
// lines between groups, gnuplot's data sets), robust_values.gp and, rendered, robust_values.png and
// its PDF (or SVG) into `out_dir`. Panel (a): each group's points with its interquartile box and
// median bar; panel (b): robust value against best-of-run for the arms' runs, with the line where
// they are equal. `trials` is K, the unseen trials each robust value is the mean of (for the
// titles).
FigureResult write_robust_figure(const std::vector<RobustGroup>& groups, int trials,
                                 const std::filesystem::path& out_dir, Rendering rendering);

}  // namespace snakebot::report
