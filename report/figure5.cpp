#include "report/figure5.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/experiment_folder.hpp"
#include "common/run_folder.hpp"
#include "common/stats_csv.hpp"
#include "report/gnuplot.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// One run's curve in one stage: its stats.csv rows in order.
struct RunCurve {
  std::vector<double> x;                  // generation, or cumulative evaluations; ascending
  std::vector<double> best;               // best of generation
  std::vector<double> so_far;             // best so far: the running maximum of `best`
  std::optional<std::size_t> rough_from;  // the first row on rough terrain, if any
};

// The runs of one approach in one stage.
struct Series {
  std::string approach;
  Stage stage = Stage::Sensing;
  std::vector<RunCurve> finished;
  std::vector<RunCurve> unfinished;
  bool empty() const { return finished.empty() && unfinished.empty(); }
  double x_max() const {
    double m = 0.0;
    for (const auto* set : {&finished, &unfinished})
      for (const RunCurve& r : *set)
        m = std::max(m, r.x.back());
    return m;
  }
  // How many runs' best so far exceeds `top` somewhere.
  int runs_above(double top) const {
    int n = 0;
    for (const auto* set : {&finished, &unfinished})
      for (const RunCurve& r : *set)
        n += r.so_far.back() > top ? 1 : 0;
    return n;
  }
};

Series collect(const ArmRuns& a, Stage stage, Figure5X axis) {
  Series s{a.name, stage, {}, {}};
  for (const RunFolder& r : a.runs) {
    RunCurve c;
    for (const StatsRow& row : r.rows) {
      if (row.stage != stage) continue;
      const double x = axis == Figure5X::Generations ? static_cast<double>(row.generation)
                                                     : static_cast<double>(row.evaluations);
      // A generation that used no evaluation (none in practice) replaces the point before it.
      if (!c.x.empty() && x <= c.x.back()) {
        if (x < c.x.back()) continue;
        c.x.pop_back();
        c.best.pop_back();
        c.so_far.pop_back();
      }
      c.x.push_back(x);
      c.best.push_back(row.best);
      c.so_far.push_back(c.so_far.empty() ? row.best : std::max(c.so_far.back(), row.best));
      if (row.terrain == Terrain::Rough && !c.rough_from) c.rough_from = c.x.size() - 1;
    }
    if (c.x.empty()) continue;
    (r.finished() ? s.finished : s.unfinished).push_back(std::move(c));
  }
  return s;
}

// The row of `run` in force at `x`: its last with an x not above it; none before its first.
std::optional<std::size_t> row_at(const RunCurve& run, double x) {
  const auto after = std::upper_bound(run.x.begin(), run.x.end(), x);
  if (after == run.x.begin()) return std::nullopt;
  return static_cast<std::size_t>(after - run.x.begin()) - 1;
}

// The q-quantile of sorted values, linear between order statistics (R's type 7, NumPy's default).
double quantile(const std::vector<double>& sorted, double q) {
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

// A series on the union of its runs' x: the quartiles of the finished runs' best so far and the
// median of their best of generation, where a finished run that ended early (it reached the
// target) keeps its last values; NaN where no finished run has begun.
struct Summary {
  std::vector<double> x, q1, median, q3, generation_median;
  std::vector<int> runs;  // the finished runs counted at x
};

Summary summarise(const Series& s) {
  Summary out;
  for (const auto* set : {&s.finished, &s.unfinished})
    for (const RunCurve& r : *set)
      out.x.insert(out.x.end(), r.x.begin(), r.x.end());
  std::sort(out.x.begin(), out.x.end());
  out.x.erase(std::unique(out.x.begin(), out.x.end()), out.x.end());
  const double nan = std::nan("");
  for (const double x : out.x) {
    std::vector<double> so_far, best;
    for (const RunCurve& r : s.finished)
      if (const std::optional<std::size_t> k = row_at(r, x)) {
        so_far.push_back(r.so_far[*k]);
        best.push_back(r.best[*k]);
      }
    std::sort(so_far.begin(), so_far.end());
    std::sort(best.begin(), best.end());
    const bool any = !so_far.empty();
    out.q1.push_back(any ? quantile(so_far, 0.25) : nan);
    out.median.push_back(any ? quantile(so_far, 0.5) : nan);
    out.q3.push_back(any ? quantile(so_far, 0.75) : nan);
    out.generation_median.push_back(any ? quantile(best, 0.5) : nan);
    out.runs.push_back(static_cast<int>(so_far.size()));
  }
  return out;
}

std::size_t valid_points(const std::vector<double>& v) {
  return static_cast<std::size_t>(
      std::count_if(v.begin(), v.end(), [](double x) { return !std::isnan(x); }));
}

// Each arm's colour: the paper's three approaches keep theirs; other arms (ablations such as
// gt-literal) take the next of a few more, in their order.
class Palette {
 public:
  explicit Palette(const ExperimentFolder& ex) {
    for (const ArmRuns& a : ex.arms)
      if (a.name != "canonical" && a.name != "seeding" && a.name != "gt") others_.push_back(a.name);
  }
  std::string of(const std::string& arm) const {
    if (arm == "canonical") return "#303030";
    if (arm == "seeding") return "#0040c0";
    if (arm == "gt") return "#c02020";
    static constexpr const char* kMore[] = {"#208020", "#7030a0", "#d07000", "#008080", "#806020"};
    const auto at = std::find(others_.begin(), others_.end(), arm);
    return kMore[static_cast<std::size_t>(at - others_.begin()) % std::size(kMore)];
  }
  // The same, mostly transparent (gnuplot's #AARRGGBB, AA = 0 opaque): a single run's line, faint
  // alone and darker where many runs pass; more transparent in a panel of more than 25 runs, so
  // that one of 40 or 80 runs still reads.
  std::string faint(const std::string& arm, std::size_t runs_in_panel) const {
    std::string c = of(arm);
    c.insert(1, runs_in_panel > 25 ? "d0" : "b0");
    return c;
  }

 private:
  std::vector<std::string> others_;
};

// A tick step of 1, 2 or 5 × 10^k, at most 8 intervals up to `last`.
double tick_step(double last) {
  for (double scale = 1;; scale *= 10)
    for (const double s : {1.0, 2.0, 5.0})
      if (last / (s * scale) <= 8.0) return s * scale;
}

// Ticks every 1, 2 or 5 × 10^k generations, at most 8 intervals: integers only.
int generation_step(std::size_t last) {
  return static_cast<int>(tick_step(static_cast<double>(last)));
}

// The generation axis of a stage with `length` generations: 0 .. last, integer ticks; a stage of
// one generation has its point in the middle, not on the frame.
std::string generation_axis(std::size_t length) {
  if (length <= 1) return "set xrange [-0.5:0.5]\nset xtics 0,1\nset format x '%.0f'\n";
  const std::size_t last = length - 1;
  return "set xrange [0:" + std::to_string(last) + "]\nset xtics 0," +
         std::to_string(generation_step(last)) + "\nset format x '%.0f'\n";
}

// The evaluations axis, 0 .. `last` (in thousands from 20000 on, so that tick labels stay short).
struct EvaluationAxis {
  double last = 0;
  double scale = 1;  // evaluations per axis unit
  std::string xcol() const { return scale == 1 ? "1" : "($1/" + fmt("%g", scale) + ")"; }
  std::string commands(const std::string& what) const {
    const double top = last / scale;
    return "set xrange [0:" + fmt("%g", top > 0 ? top : 1) + "]\nset xtics 0," +
           fmt("%g", tick_step(top > 0 ? top : 1)) + "\nset format x '%.0f'\nset xlabel '" + what +
           (scale == 1 ? "" : " (thousands)") + "' offset 0,0.5\n";
  }
};

EvaluationAxis evaluation_axis(double last) {
  return {last, last >= 20000 ? 1000.0 : 1.0};
}

// The top of a fitness axis: above the data and 1.2 × the threshold (fitness 120 is the whole
// corridor), rounded up to the tick step.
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

// The line at the threshold (its legend entry: threshold_entry()).
std::string threshold_clause(double threshold) {
  return fmt("%g", threshold) + " with lines dt 2 lw 1 lc rgb '#404040' notitle";
}

constexpr const char* kRoughPoint = "pt 9 ps 0.8";  // a filled triangle

// A plot command's clauses, joined.
class Clauses {
 public:
  void add(const std::string& clause) { clauses_.push_back(clause); }
  std::string plot() const {
    std::string s = "plot ";
    for (std::size_t i = 0; i < clauses_.size(); ++i)
      s += (i == 0 ? "" : ", \\\n     ") + clauses_[i];
    return s + "\n";
  }
  bool empty() const { return clauses_.empty(); }

 private:
  std::vector<std::string> clauses_;
};

// A run's line, or its point when it has a single generation (a line of one point draws nothing).
std::string curve_style(std::size_t points, const std::string& line, const std::string& point) {
  return points >= 2 ? "with lines " + line : "with points " + point;
}

// Panels in a grid, a legend under them or in the grid's last cell. Sizes, inches: each panel's
// room left of its plot (the y label and tic labels), right of it, above (its title), the plot's
// height, below (tic labels and x label); the legend's rows.
constexpr double kPanelLeftIn = 0.7, kPanelRightIn = 0.22, kPanelTitleIn = 0.26,
                 kPanelPlotIn = 1.55, kPanelBottomIn = 0.55, kLegendRowIn = 0.2;

enum class LegendPlace { Below, InLastCell };

// Two columns (one for a single panel); an odd number of panels leaves the last row's second
// cell to the legend, so that no cell is empty.
struct Grid {
  std::size_t columns = 1, rows = 1;
  double width_in = 0, height_in = 0, legend_in = 0;
  LegendPlace legend = LegendPlace::Below;
  std::size_t per_row = 1;  // legend entries per row

  Grid(std::size_t panels, std::size_t legend_entries, std::size_t per_row_below) {
    columns = panels <= 1 ? 1 : 2;
    rows = std::max<std::size_t>(1, (panels + columns - 1) / columns);
    legend = panels > 1 && panels % 2 == 1 ? LegendPlace::InLastCell : LegendPlace::Below;
    per_row = legend == LegendPlace::InLastCell ? 1 : per_row_below;
    width_in = columns == 1 ? 4.0 : 3.5 * static_cast<double>(columns);
    legend_in =
        legend == LegendPlace::InLastCell
            ? 0.0
            : kLegendRowIn * static_cast<double>((legend_entries + per_row - 1) / per_row) + 0.1;
    height_in = static_cast<double>(rows) * kCellIn + legend_in;
  }
  Canvas canvas() const { return Canvas{width_in, height_in, 8.0}; }
  // The margins of panel i (row by row).
  std::string margins(std::size_t i) const {
    const double top = plot_top(i / columns);
    return screen_margins(cell_left(i % columns) + kPanelLeftIn,
                          cell_left(i % columns + 1) - kPanelRightIn, top, top - kPanelPlotIn);
  }
  // The legend's margins: across the figure under the panels, or the last cell's plot area.
  std::string legend_margins() const {
    if (legend == LegendPlace::InLastCell) {
      const double top = plot_top(rows - 1);
      return screen_margins(cell_left(columns - 1) + 0.25, width_in - kPanelRightIn, top + 0.1,
                            top - kPanelPlotIn - 0.2);
    }
    return screen_margins(kPanelLeftIn * 0.5, width_in - kPanelRightIn, legend_in - 0.05, 0.0);
  }

 private:
  static constexpr double kCellIn = kPanelTitleIn + kPanelPlotIn + kPanelBottomIn;
  double cell_left(std::size_t column) const {
    return width_in / static_cast<double>(columns) * static_cast<double>(column);
  }
  double plot_top(std::size_t row) const {
    return height_in - static_cast<double>(row) * kCellIn - kPanelTitleIn;
  }
  std::string screen_margins(double l, double r, double t, double b) const {
    return "set lmargin at screen " + fmt("%.5f", l / width_in) + "\nset rmargin at screen " +
           fmt("%.5f", r / width_in) + "\nset tmargin at screen " + fmt("%.5f", t / height_in) +
           "\nset bmargin at screen " + fmt("%.5f", b / height_in) + "\n";
  }
};

// The look shared by the panels of both figures.
constexpr const char* kPanelSetup =
    "set grid lc rgb '#e4e4e4'\nunset key\nset xtics out nomirror\nset ytics out nomirror\n"
    "set xlabel 'generation' offset 0,0.5\nset ylabel offset 1.5,0\n";

LegendEntry threshold_entry(double threshold) {
  return {LegendSample::Line, "lw 1 dt 2", "#404040", "fitness " + fmt("%g", threshold)};
}
LegendEntry rough_entry() {
  return {LegendSample::Point, kRoughPoint, "#404040", "rough terrain switched on"};
}

// A column of a Figure 5 data file drawn no higher than the panel's top: values above it (an open
// exit's, or stage 1's best runs) are drawn at the top, and the panel says how many runs are.
std::string clipped(int column) {
  return "(atmost($" + std::to_string(column) + "))";
}

// Columns of fig5_stage<S>_<approach>.dat: x, the quartiles of best so far, the median best of
// generation, the finished runs counted, then every run's best so far (finished, then unfinished).
constexpr int kQ1Column = 2, kMedianColumn = 3, kQ3Column = 4, kGenerationMedianColumn = 5,
              kFirstRunColumn = 7;

// Writes the series' data file (and its rough-terrain file); returns whether it has the latter.
bool write_series_data(const fs::path& out_dir, const std::string& stem, const Series& s,
                       const Summary& sum, Figure5X axis) {
  const auto number = [](double v) { return std::isnan(v) ? std::string("NaN") : fmt("%.6g", v); };
  std::string data = axis == Figure5X::Generations ? "# generation" : "# evaluations";
  data += " best_so_far_q1 best_so_far_median best_so_far_q3 best_of_generation_median runs";
  data += " then best_so_far of each run: finished:" + std::to_string(s.finished.size());
  data += " unfinished:" + std::to_string(s.unfinished.size()) + "\n";
  for (std::size_t i = 0; i < sum.x.size(); ++i) {
    const double x = sum.x[i];
    data += fmt("%.0f", x) + " " + number(sum.q1[i]) + " " + number(sum.median[i]) + " " +
            number(sum.q3[i]) + " " + number(sum.generation_median[i]) + " " +
            std::to_string(sum.runs[i]);
    for (const auto* set : {&s.finished, &s.unfinished})
      for (const RunCurve& r : *set) {
        // A run's own line: from its first row to its last.
        const std::optional<std::size_t> k = row_at(r, x);
        data += ' ';
        data += k && x <= r.x.back() ? number(r.so_far[*k]) : std::string("NaN");
      }
    data += "\n";
  }
  write_text_file(out_dir / (stem + ".dat"), data);

  // Where each run's rough terrain switched on: its best so far there.
  std::string rough = axis == Figure5X::Generations ? "# generation" : "# evaluations";
  rough += " best_so_far run_column: rough terrain switched on\n";
  bool any = false;
  int column = kFirstRunColumn;
  for (const auto* set : {&s.finished, &s.unfinished})
    for (const RunCurve& r : *set) {
      if (r.rough_from) {
        rough += fmt("%.0f", r.x[*r.rough_from]) + " " + fmt("%.6g", r.so_far[*r.rough_from]) +
                 " " + std::to_string(column) + "\n";
        any = true;
      }
      ++column;
    }
  if (any) write_text_file(out_dir / (stem + "_rough.dat"), rough);
  return any;
}

}  // namespace

FigureResult write_figure5(const ExperimentFolder& ex, const fs::path& out_dir, Rendering rendering,
                           double threshold, Figure5X axis) {
  fs::create_directories(out_dir);
  const Palette palette(ex);
  // Panels in the paper's order: the one-stage arms' corridor (canonical), stage 1 of the
  // two-stage arms, then their corridor stages.
  struct Panel {
    std::string title;
    bool corridor = true;
    bool two_staged = false;  // a corridor stage after a stage 1
    std::vector<Series> series;
  };
  std::vector<Panel> one_stage, two_stage;
  Panel stage1{"", false, false, {}};
  for (const ArmRuns& a : ex.arms) {
    Series s2 = collect(a, Stage::Sensing, axis);
    Series s1 = collect(a, Stage::Locomotion, axis);
    // An arm with a stage 1 is two-staged, whatever its name (arms such as "gt-literal").
    const bool two_staged = !s1.empty();
    if (!s2.empty())
      (two_staged ? two_stage : one_stage)
          .push_back({a.name + (two_staged ? ": stage 2 (corridor)" : " (corridor)"),
                      true,
                      two_staged,
                      {s2}});
    if (two_staged) stage1.series.push_back(std::move(s1));
  }
  std::vector<Panel> panels = one_stage;
  if (!stage1.series.empty()) {
    stage1.title = stage1.series.size() == 1 ? stage1.series[0].approach + ": stage 1 (plain)"
                                             : "stage 1 (plain, sensorless)";
    panels.push_back(stage1);
  }
  panels.insert(panels.end(), two_stage.begin(), two_stage.end());

  // The summaries, and what the axes need of them.
  std::vector<std::vector<Summary>> summaries;
  double corridor_x = 0.0;
  for (const Panel& p : panels) {
    summaries.emplace_back();
    for (const Series& s : p.series) {
      summaries.back().push_back(summarise(s));
      if (p.corridor) corridor_x = std::max(corridor_x, s.x_max());
    }
  }

  // The legend: each arm's colour, then what the lines are, then what some panel draws.
  std::vector<LegendEntry> legend;
  bool any_unfinished = false, any_rough = false;
  for (const Panel& p : panels)
    for (const Series& s : p.series) {
      any_unfinished = any_unfinished || !s.unfinished.empty();
      for (const auto* set : {&s.finished, &s.unfinished})
        for (const RunCurve& r : *set)
          any_rough = any_rough || r.rough_from.has_value();
    }
  for (const ArmRuns& a : ex.arms) {
    int finished = 0;
    for (const RunFolder& r : a.runs)
      finished += r.finished() && !r.rows.empty() ? 1 : 0;
    if (finished > 0)
      legend.push_back({LegendSample::Line, "lw 2.5", palette.of(a.name),
                        a.name + ": " + std::to_string(finished) + " finished run" +
                            (finished == 1 ? "" : "s")});
  }
  legend.push_back({LegendSample::Line, "lw 2.5", "#606060", "median of best so far"});
  legend.push_back({LegendSample::Box, "", "#cfcfcf", "interquartile range of best so far"});
  legend.push_back({LegendSample::Line, "lw 1.2 dt 2", "#606060", "median best of generation"});
  legend.push_back({LegendSample::Line, "lw 0.5", "#a0a0a0", "single runs: best so far"});
  if (any_unfinished)
    legend.push_back({LegendSample::Line, "lw 0.5 dt 2", "#a0a0a0", "unfinished runs"});
  if (any_rough) legend.push_back(rough_entry());
  legend.push_back(threshold_entry(threshold));
  const Grid grid(panels.size(), legend.size(), 3);

  std::string body = "set datafile missing 'NaN'\n";
  body += kPanelSetup;
  body += "set ylabel 'best fitness'\nset multiplot\n";
  if (panels.empty())
    body += grid.margins(0) + "set title 'no stats.csv rows yet'\nplot NaN notitle\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    // The y axis: a corridor trial ends at the exit, at 120; stage 1, on the plain, may go
    // beyond, and is drawn up to its highest upper quartile, so that the bands show whole.
    double top =
        threshold < kCorridorFitnessCap ? kCorridorFitnessCap : fitness_top(0.0, threshold);
    if (!p.corridor) {
      double q3 = 0.0;
      for (const Summary& s : summaries[i])
        for (const double v : s.q3)
          if (!std::isnan(v)) q3 = std::max(q3, v);
      top = std::max(top, axis_top(q3 * 1.05));
    }
    std::string title = p.title;
    title.insert(0, {'(', static_cast<char>('a' + i), ')', ' '});
    body += grid.margins(i);
    body += "set title " + gnuplot_quote(title) + " noenhanced offset 0,-0.6\n";
    std::string xcol = "1";
    if (axis == Figure5X::Generations) {
      std::size_t length = 0;
      for (const Series& s : p.series)
        length = std::max(length, static_cast<std::size_t>(s.x_max()) + 1);
      body += generation_axis(length);
    } else {
      // The corridor panels share one range, so that the two-stage arms pay for their stage 1.
      double last = corridor_x;
      if (!p.corridor) {
        last = 0.0;
        for (const Series& s : p.series)
          last = std::max(last, s.x_max());
      }
      const EvaluationAxis x = evaluation_axis(last);
      xcol = x.xcol();
      body += x.commands(p.two_staged ? "evaluations, both stages" : "evaluations");
    }
    body += fitness_axis(top);
    body += "atmost(y) = y > " + fmt("%g", top) + " ? " + fmt("%g", top) + " : y\n";
    int above = 0;
    for (const Series& s : p.series)
      above += s.runs_above(top);
    body += "unset label\n";
    if (above > 0)
      body += "set label " +
              gnuplot_quote(std::to_string(above) + " run" + (above == 1 ? "" : "s") + " above " +
                            fmt("%g", top) + (p.corridor ? " (open exit)" : "") + ", drawn at " +
                            fmt("%g", top)) +
              " at graph 0.98, graph 0.05 right front font ',6' tc rgb '#404040'\n";
    Clauses plot;
    std::size_t runs_in_panel = 0;
    for (const Series& s : p.series)
      runs_in_panel += s.finished.size() + s.unfinished.size();
    // Every series' single runs first, under every band and median.
    std::vector<std::string> bands, medians;
    for (std::size_t k = 0; k < p.series.size(); ++k) {
      const Series& s = p.series[k];
      const Summary& sum = summaries[i][k];
      const std::string stem =
          "fig5_stage" + std::to_string(stage_number(s.stage)) + "_" + s.approach;
      const std::string file = "'" + stem + ".dat'";
      const bool has_rough = write_series_data(out_dir, stem, s, sum, axis);
      const std::string light = palette.faint(s.approach, runs_in_panel);
      const std::string thick = palette.of(s.approach);
      int column = kFirstRunColumn;
      for (const auto* set : {&s.finished, &s.unfinished})
        for (const RunCurve& r : *set) {
          const bool finished = set == &s.finished;
          plot.add(file + " using " + xcol + ":" + clipped(column) + " " +
                   curve_style(r.x.size(),
                               "lw 0.5 lc rgb '" + light + "'" + (finished ? "" : " dt 2"),
                               "pt 7 ps 0.4 lc rgb '" + light + "'") +
                   " notitle");
          ++column;
        }
      if (s.finished.empty()) continue;
      const std::size_t points = valid_points(sum.median);
      bands.push_back(points >= 2
                          ? file + " using " + xcol + ":" + clipped(kQ1Column) + ":" +
                                clipped(kQ3Column) + " with filledcurves fc rgb '" + thick +
                                "' fs transparent solid 0.22 noborder notitle"
                          : file + " using " + xcol + ":" + clipped(kMedianColumn) + ":" +
                                clipped(kQ1Column) + ":" + clipped(kQ3Column) +
                                " with yerrorbars lw 1.2 pt 7 ps 0 lc rgb '" + thick + "' notitle");
      medians.push_back(file + " using " + xcol + ":" + clipped(kGenerationMedianColumn) + " " +
                        curve_style(points, "lw 1.2 dt 2 lc rgb '" + thick + "'",
                                    "pt 6 ps 0.8 lc rgb '" + thick + "'") +
                        " notitle");
      medians.push_back(
          file + " using " + xcol + ":" + clipped(kMedianColumn) + " " +
          curve_style(points, "lw 2.5 lc rgb '" + thick + "'", "pt 7 ps 1 lc rgb '" + thick + "'") +
          " notitle");
      if (has_rough)
        medians.push_back("'" + stem + "_rough.dat' using " + xcol + ":(atmost($2)) with points " +
                          kRoughPoint + " lc rgb '" + thick + "' notitle");
    }
    for (const std::string& c : bands)
      plot.add(c);
    for (const std::string& c : medians)
      plot.add(c);
    plot.add(threshold_clause(threshold));
    body += plot.plot();
  }
  body += "unset label\n";
  body += grid.legend_margins() + legend_plot(legend, grid.per_row);
  body += "unset multiplot\n";
  const Canvas canvas = grid.canvas();
  const fs::path script = out_dir / "fig5.gp";
  write_text_file(script, two_format_script("fig5", canvas, body));
  return render_gnuplot(script, "fig5", rendering);
}

FigureResult write_run_convergence(const RunFolder& run, const fs::path& out_dir,
                                   const std::string& stem, Rendering rendering, double threshold) {
  if (run.rows.empty())
    throw InputError((run.dir / kStatsFile).string() +
                     ": no generation yet; run the evolution for one generation first");
  fs::create_directories(out_dir);
  std::vector<Stage> stages;
  for (const StatsRow& r : run.rows)
    if (std::find(stages.begin(), stages.end(), r.stage) == stages.end()) stages.push_back(r.stage);
  std::sort(stages.begin(), stages.end(),
            [](Stage a, Stage b) { return stage_number(a) < stage_number(b); });

  std::vector<LegendEntry> legend = {
      {LegendSample::Line, "lw 2.5", "#c02020", "best"},
      {LegendSample::Box, "", "#c8d4ec", "population mean ± sd"},
      {LegendSample::Line, "lw 1", "#4060a0", "population mean"},
      {LegendSample::Line, "lw 1 dt 2", "#4060a0", "population median"}};
  bool any_rough = false;
  for (const StatsRow& r : run.rows)
    any_rough = any_rough || r.terrain == Terrain::Rough;
  if (any_rough) legend.push_back(rough_entry());
  legend.push_back(threshold_entry(threshold));
  const std::size_t per_row = stages.size() == 1 ? 2 : 3;
  const Grid grid(stages.size(), legend.size(), per_row);
  std::string body = kPanelSetup, datablocks;
  body += "set ylabel 'fitness'\nset multiplot\n";
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Stage stage = stages[i];
    const std::string file = stem + "_stage" + std::to_string(stage_number(stage)) + ".dat";
    std::string data = "# generation best mean median std rough\n";
    std::size_t length = 0, points = 0;
    double top = 0.0;
    std::optional<std::pair<std::uint32_t, double>> rough;
    for (const StatsRow& r : run.rows) {
      if (r.stage != stage) continue;
      char line[256];
      std::snprintf(line, sizeof line, "%u %.6g %.6g %.6g %.6g %d\n", r.generation, r.best, r.mean,
                    r.median, r.std_dev, r.terrain == Terrain::Rough ? 1 : 0);
      data += line;
      length = std::max<std::size_t>(length, r.generation + 1u);
      ++points;
      top = std::max({top, r.best, r.mean + r.std_dev});
      if (r.terrain == Terrain::Rough && !rough) rough = std::pair(r.generation, r.best);
    }
    write_text_file(out_dir / file, data);
    std::string title = stage == Stage::Locomotion
                            ? "stage 1 (sensorless, plain)"
                            : (stages.size() == 1 ? "corridor" : "stage 2 (corridor)");
    if (stages.size() > 1) title.insert(0, {'(', static_cast<char>('a' + i), ')', ' '});
    body += grid.margins(i);
    body += "set title " + gnuplot_quote(title) + " noenhanced offset 0,-0.6\n";
    body += generation_axis(length);
    body += fitness_axis(fitness_top(top, threshold));
    Clauses plot;
    if (points >= 2)
      plot.add("'" + file +
               "' using 1:($3-$5):($3+$5) with filledcurves fc rgb '#c8d4ec' fs solid noborder "
               "notitle");
    plot.add("'" + file + "' using 1:3 " +
             curve_style(points, "lw 1 lc rgb '#4060a0'", "pt 7 ps 0.6 lc rgb '#4060a0'") +
             " notitle");
    plot.add("'" + file + "' using 1:4 " +
             curve_style(points, "lw 1 dt 2 lc rgb '#4060a0'", "pt 6 ps 0.6 lc rgb '#4060a0'") +
             " notitle");
    plot.add("'" + file + "' using 1:2 " +
             curve_style(points, "lw 2.5 lc rgb '#c02020'", "pt 7 ps 1 lc rgb '#c02020'") +
             " notitle");
    if (rough) {
      // A datablock: one point, where the corridor's rough terrain switched on.
      datablocks += "$rough" + std::to_string(stage_number(stage)) + " << EOD\n" +
                    std::to_string(rough->first) + " " + fmt("%.6g", rough->second) + "\nEOD\n";
      plot.add("$rough" + std::to_string(stage_number(stage)) + " using 1:2 with points " +
               kRoughPoint + " lc rgb '#404040' notitle");
    }
    plot.add(threshold_clause(threshold));
    body += plot.plot();
  }
  body += grid.legend_margins() + legend_plot(legend, grid.per_row);
  body += "unset multiplot\n";
  const Canvas canvas = grid.canvas();
  const fs::path script = out_dir / (stem + ".gp");
  write_text_file(script, two_format_script(stem, canvas, body, datablocks));
  return render_gnuplot(script, stem, rendering);
}

}  // namespace snakebot::report
