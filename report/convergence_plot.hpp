// The gnuplot pieces both convergence figures share (Figure 5 and one run's convergence): panels
// in a grid with a legend, their look, the generation, evaluation and fitness axes, the line at
// the threshold and the mark where rough terrain switched on.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "report/gnuplot.hpp"

namespace snakebot::report {

// The look shared by the panels of both figures.
inline constexpr const char* kPanelSetup =
    "set grid lc rgb '#e4e4e4'\nunset key\nset xtics out nomirror\nset ytics out nomirror\n"
    "set xlabel 'generation' offset 0,0.5\nset ylabel offset 1.5,0\n";
// The point style of the rough-terrain mark: a filled triangle.
inline constexpr const char* kRoughPoint = "pt 9 ps 0.8";

// The legend entries of the threshold line and of the rough-terrain mark.
LegendEntry threshold_entry(double threshold);
LegendEntry rough_entry();
// The plot clause of the line at the threshold (dashed, grey, no title).
std::string threshold_clause(double threshold);

// A tick step of 1, 2 or 5 × 10^k, at most 8 intervals up to `last`.
double tick_step(double last);
// The generation axis of a stage with `length` generations: 0 .. last, integer ticks; a stage of
// one generation has its point in the middle, not on the frame.
std::string generation_axis(std::size_t length);

// The evaluations axis, 0 .. `last` (in thousands from 20000 on, so that tick labels stay short).
struct EvaluationAxis {
  double last = 0;
  double scale = 1;  // evaluations per axis unit
  // The using-column of x: "1", or "($1/1000)" in thousands.
  std::string xcol() const;
  // The commands that set the axis, labelled `what`.
  std::string commands(const std::string& what) const;
};
EvaluationAxis evaluation_axis(double last);

// The top of a fitness axis for `want`, rounded up to its tick step (20, 50 or 100).
double axis_top(double want);
// The top of a fitness axis: above the data and 1.2 × the threshold (fitness 120 is the whole
// corridor), rounded up to the tick step.
double fitness_top(double data_max, double threshold);
// The commands of a fitness axis from 0 to `top`.
std::string fitness_axis(double top);

// A plot command's clauses, joined.
class PlotClauses {
 public:
  void add(const std::string& clause) { clauses_.push_back(clause); }
  std::string plot() const;
  bool empty() const { return clauses_.empty(); }

 private:
  std::vector<std::string> clauses_;
};

// A run's line, or its point when it has a single generation (a line of one point draws nothing).
std::string curve_style(std::size_t points, const std::string& line, const std::string& point);

enum class LegendPlace { Below, InLastCell };

// Panels in a grid, two columns (one for a single panel); an odd number of panels leaves the last
// row's second cell to the legend, so that no cell is empty, else the legend goes under them.
struct PanelGrid {
  std::size_t columns = 1, rows = 1;
  double width_in = 0, height_in = 0, legend_in = 0;
  LegendPlace legend = LegendPlace::Below;
  std::size_t per_row = 1;  // legend entries per row

  // `per_row_below`: the legend's entries per row when it goes under the panels.
  PanelGrid(std::size_t panels, std::size_t legend_entries, std::size_t per_row_below);
  Canvas canvas() const { return Canvas{width_in, height_in, 8.0}; }
  // The margins of panel i (row by row).
  std::string margins(std::size_t i) const;
  // The legend's margins: across the figure under the panels, or the last cell's plot area.
  std::string legend_margins() const;

 private:
  double cell_left(std::size_t column) const;
  double plot_top(std::size_t row) const;
  std::string screen_margins(double l, double r, double t, double b) const;
};

}  // namespace snakebot::report
