#include "report/convergence_plot.hpp"

#include <algorithm>
#include <cmath>

namespace snakebot::report {

namespace {

// Ticks every 1, 2 or 5 × 10^k generations, at most 8 intervals: integers only.
int generation_step(std::size_t last) {
  return static_cast<int>(tick_step(static_cast<double>(last)));
}

// Sizes, inches: each panel's room left of its plot (the y label and tic labels), right of it,
// above (its title), the plot's height, below (tic labels and x label); the legend's rows.
constexpr double kPanelLeftIn = 0.7, kPanelRightIn = 0.22, kPanelTitleIn = 0.26,
                 kPanelPlotIn = 1.55, kPanelBottomIn = 0.55, kLegendRowIn = 0.2;
constexpr double kCellIn = kPanelTitleIn + kPanelPlotIn + kPanelBottomIn;

}  // namespace

LegendEntry threshold_entry(double threshold) {
  return {LegendSample::Line, "lw 1 dt 2", "#404040", "fitness " + fmt("%g", threshold)};
}

LegendEntry rough_entry() {
  return {LegendSample::Point, kRoughPoint, "#404040", "rough terrain switched on"};
}

std::string threshold_clause(double threshold) {
  return fmt("%g", threshold) + " with lines dt 2 lw 1 lc rgb '#404040' notitle";
}

double tick_step(double last) {
  for (double scale = 1;; scale *= 10)
    for (const double s : {1.0, 2.0, 5.0})
      if (last / (s * scale) <= 8.0) return s * scale;
}

std::string generation_axis(std::size_t length) {
  if (length <= 1) return "set xrange [-0.5:0.5]\nset xtics 0,1\nset format x '%.0f'\n";
  const std::size_t last = length - 1;
  return "set xrange [0:" + std::to_string(last) + "]\nset xtics 0," +
         std::to_string(generation_step(last)) + "\nset format x '%.0f'\n";
}

std::string EvaluationAxis::xcol() const {
  return scale == 1 ? "1" : "($1/" + fmt("%g", scale) + ")";
}

std::string EvaluationAxis::commands(const std::string& what) const {
  const double top = last / scale;
  return "set xrange [0:" + fmt("%g", top > 0 ? top : 1) + "]\nset xtics 0," +
         fmt("%g", tick_step(top > 0 ? top : 1)) + "\nset format x '%.0f'\nset xlabel '" + what +
         (scale == 1 ? "" : " (thousands)") + "' offset 0,0.5\n";
}

EvaluationAxis evaluation_axis(double last) {
  return {last, last >= 20000 ? 1000.0 : 1.0};
}

double axis_top(double want) {
  const double step = want <= 200 ? 20.0 : want <= 500 ? 50.0 : 100.0;
  return std::ceil(want / step - 1e-9) * step;
}

double fitness_top(double data_max, double threshold) {
  return axis_top(std::max(data_max * 1.04, threshold * 1.2));
}

std::string fitness_axis(double top) {
  const double step = top <= 200 ? 20.0 : top <= 500 ? 50.0 : 100.0;
  return "set yrange [0:" + fmt("%g", top) + "]\nset ytics 0," + fmt("%g", step) + "\n";
}

std::string PlotClauses::plot() const {
  std::string s = "plot ";
  for (std::size_t i = 0; i < clauses_.size(); ++i)
    s += (i == 0 ? "" : ", \\\n     ") + clauses_[i];
  return s + "\n";
}

std::string curve_style(std::size_t points, const std::string& line, const std::string& point) {
  return points >= 2 ? "with lines " + line : "with points " + point;
}

PanelGrid::PanelGrid(std::size_t panels, std::size_t legend_entries, std::size_t per_row_below) {
  columns = panels <= 1 ? 1 : 2;
  rows = std::max<std::size_t>(1, (panels + columns - 1) / columns);
  legend = panels > 1 && panels % 2 == 1 ? LegendPlace::InLastCell : LegendPlace::Below;
  // One panel is 4 in wide: room for one entry a row (three overlapped, "interquartile range of
  // best so far" alone takes half the width).
  per_row = legend == LegendPlace::InLastCell || columns == 1 ? 1 : per_row_below;
  width_in = columns == 1 ? 4.0 : 3.5 * static_cast<double>(columns);
  legend_in =
      legend == LegendPlace::InLastCell
          ? 0.0
          : kLegendRowIn * static_cast<double>((legend_entries + per_row - 1) / per_row) + 0.1;
  height_in = static_cast<double>(rows) * kCellIn + legend_in;
}

std::string PanelGrid::margins(std::size_t i) const {
  const double top = plot_top(i / columns);
  return screen_margins(cell_left(i % columns) + kPanelLeftIn,
                        cell_left(i % columns + 1) - kPanelRightIn, top, top - kPanelPlotIn);
}

std::string PanelGrid::legend_margins() const {
  if (legend == LegendPlace::InLastCell) {
    const double top = plot_top(rows - 1);
    return screen_margins(cell_left(columns - 1) + 0.25, width_in - kPanelRightIn, top + 0.1,
                          top - kPanelPlotIn - 0.2);
  }
  return screen_margins(kPanelLeftIn * 0.5, width_in - kPanelRightIn, legend_in - 0.05, 0.0);
}

double PanelGrid::cell_left(std::size_t column) const {
  return width_in / static_cast<double>(columns) * static_cast<double>(column);
}

double PanelGrid::plot_top(std::size_t row) const {
  return height_in - static_cast<double>(row) * kCellIn - kPanelTitleIn;
}

std::string PanelGrid::screen_margins(double l, double r, double t, double b) const {
  return "set lmargin at screen " + fmt("%.5f", l / width_in) + "\nset rmargin at screen " +
         fmt("%.5f", r / width_in) + "\nset tmargin at screen " + fmt("%.5f", t / height_in) +
         "\nset bmargin at screen " + fmt("%.5f", b / height_in) + "\n";
}

}  // namespace snakebot::report
