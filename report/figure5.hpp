// Figure 5, fitness convergence: the best fitness of every run by generation (or evaluations), per
// approach and stage, with the median and interquartile band over finished runs. PNG and PDF (or
// SVG) through gnuplot. Its data: figure5_data.hpp; the same picture for one run alone:
// run_convergence.hpp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "report/gnuplot.hpp"

namespace snakebot::report {

// Figure 5's x axis: the generation within each stage (from 0), or the cumulative evaluations
// (genome x trial fitness values used, stats.csv's `evaluations`; over both stages, so a corridor
// stage after a stage 1 starts where that stage 1 ended).
enum class Figure5X { Generations, Evaluations };

// The fitness at which a corridor trial ends (the exit: 120 x progress / way): Figure 5's corridor
// panels end their y axis here, and draw higher values of an open exit (`scene.exit = "open"`) at
// it.
inline constexpr double kCorridorFitnessCap = 120.0;

// Figure 5: one panel per one-stage arm's corridor stage (canonical), then one for stage 1 of the
// two-stage arms (all of them in it, by colour), then the two-stage arms' corridor stages:
// lettered (a), (b), ... in that order, the paper's (canonical, stage 1, seeding, GT), other arms
// after; the arms in `shared_stage1` (the design's experiment.shared_stage1) share their stage-1
// runs, ex.stage1, drawn once in a colour of their own (fig5_stage1_shared.dat). Two columns; with
// an odd number of panels (more than one) the legend fills the last cell, so the grid has no empty
// cell. Per arm: the median and interquartile band over finished runs of the best fitness so far
// (running maximum of stats.csv's best of generation), the median best of generation dashed, every
// run's best so far thin and light (dashed: unfinished, outside the medians), a triangle where a
// run's rough terrain switched on, a dashed line at fitness `threshold`. Corridor panels: y from 0
// to kCorridorFitnessCap (or the threshold's range above it); stage 1: 0 to 120 or the highest
// upper quartile (x 1.05, rounded up), higher values drawn at the top, with a note. Writes fig5.gp,
// fig5_stage<S>_<approach>.dat (and fig5_stage<S>_<approach>_rough.dat where a run switched),
// fig5.png and fig5.pdf into `out_dir`.
FigureResult write_figure5(const ExperimentFolder& ex, const std::filesystem::path& out_dir,
                           Rendering rendering, double threshold = 100.0,
                           Figure5X x = Figure5X::Generations,
                           const std::vector<std::string>& shared_stage1 = {});

}  // namespace snakebot::report
