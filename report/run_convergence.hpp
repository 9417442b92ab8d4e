// One run's convergence (`snakebot report --run`): a panel per stage it has, with the best
// fitness, the population's mean ± standard deviation and median by generation. PNG and PDF (or
// SVG) through gnuplot.
#pragma once

#include <filesystem>
#include <string>

#include "common/run/run_folder.hpp"
#include "report/gnuplot.hpp"

namespace snakebot::report {

// A panel per stage the run has, with the best fitness, the population's mean ± standard
// deviation and median by generation, where rough terrain switched on, and the line at
// `threshold`. Writes `stem`.gp, `stem`_stage<S>.dat, `stem`.png and `stem`.pdf into `out_dir`.
// InputError naming the folder when its stats.csv has no row.
FigureResult write_run_convergence(const RunFolder& run, const std::filesystem::path& out_dir,
                                   const std::string& stem, Rendering rendering,
                                   double threshold = 100.0);

}  // namespace snakebot::report
