// Figure 5's data: each run's curve per stage (best of generation, best so far, where its rough
// terrain switched on), the quartiles over an approach's finished runs, and the data files
// fig5_stage<S>_<approach>.dat (and _rough.dat) the script draws.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/run/run_folder.hpp"
#include "report/figure5.hpp"

namespace snakebot::report {

// One run's curve in one stage: its stats.csv rows in order.
struct RunCurve {
  std::vector<double> x;                  // generation, or cumulative evaluations; ascending
  std::vector<double> best;               // best of generation
  std::vector<double> so_far;             // best so far: the running maximum of `best`
  std::optional<std::size_t> rough_from;  // the first row on rough terrain, if any
};

// The runs of one approach in one stage.
struct StageSeries {
  std::string approach;
  Stage stage = Stage::Sensing;
  std::vector<RunCurve> finished;
  std::vector<RunCurve> unfinished;
  bool empty() const { return finished.empty() && unfinished.empty(); }
  // The largest x of any run (0 without runs).
  double x_max() const;
  // How many runs' best so far exceeds `top` somewhere.
  int runs_above(double top) const;
};

// The curves of the arm's runs in `stage` against `axis` (runs without a row there left out).
StageSeries collect_series(const ArmRuns& a, Stage stage, Figure5X axis);

// A series on the union of its runs' x: the quartiles of the finished runs' best so far and the
// median of their best of generation, where a finished run that ended early (it reached the
// target) keeps its last values; NaN where no finished run has begun.
struct SeriesQuartiles {
  std::vector<double> x, q1, median, q3, generation_median;
  std::vector<int> runs;  // the finished runs counted at x
};
SeriesQuartiles summarise_series(const StageSeries& s);

// The number of values that are not NaN.
std::size_t valid_points(const std::vector<double>& v);

// Columns of fig5_stage<S>_<approach>.dat: x, the quartiles of best so far, the median best of
// generation, the finished runs counted, then every run's best so far (finished, then unfinished).
inline constexpr int kQ1Column = 2, kMedianColumn = 3, kQ3Column = 4, kGenerationMedianColumn = 5,
                     kFirstRunColumn = 7;

// Writes the series' data file `stem`.dat (and its rough-terrain file `stem`_rough.dat, x, best
// so far and the run's column where each run's rough terrain switched on) into `out_dir`;
// returns whether it wrote the latter.
bool write_series_data(const std::filesystem::path& out_dir, const std::string& stem,
                       const StageSeries& s, const SeriesQuartiles& sum, Figure5X axis);

}  // namespace snakebot::report
