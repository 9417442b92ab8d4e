#include "report/figure5.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "report/convergence_plot.hpp"
#include "report/figure5_data.hpp"
#include "report/gnuplot.hpp"
#include "report/palette.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// The series name of a shared stage 1 (experiment.shared_stage1): its runs drawn once, in a colour
// of their own, as fig5_stage1_shared.dat.
constexpr const char* kSharedSeries = kSharedStage1Series;

// A column of a Figure 5 data file drawn no higher than the panel's top: values above it (an open
// exit's, or stage 1's best runs) are drawn at the top, and the panel says how many runs are.
std::string clipped(int column) {
  return "(atmost($" + std::to_string(column) + "))";
}

// One panel of Figure 5: a corridor stage of one arm, or stage 1 of all two-stage arms.
struct Panel {
  std::string title;
  bool corridor = true;
  bool two_staged = false;  // a corridor stage after a stage 1
  std::vector<StageSeries> series;
};

// "a", "a and b", "a, b and c".
std::string name_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

// Whether `arm` is one of the design's arms that share a stage 1.
bool shares_stage1(const std::vector<std::string>& shared, const std::string& arm) {
  return std::find(shared.begin(), shared.end(), arm) != shared.end();
}

// Panels in the paper's order: the one-stage arms' corridor (canonical), stage 1 of the
// two-stage arms, then their corridor stages. The arms that share a stage 1 (`shared`) would each
// draw the same stage-1 runs: those are drawn once, from the experiment's stage-1 folder.
std::vector<Panel> arrange_panels(const ExperimentFolder& ex, Figure5X axis,
                                  const std::vector<std::string>& shared) {
  std::vector<Panel> one_stage, two_stage;
  Panel stage1{"", false, false, {}};
  std::vector<std::string> sharing;
  for (const ArmRuns& a : ex.arms) {
    StageSeries s2 = collect_series(a, Stage::Sensing, axis);
    StageSeries s1 = collect_series(a, Stage::Locomotion, axis);
    const bool paired = shares_stage1(shared, a.name) && !ex.stage1.empty();
    // An arm with a stage 1 is two-staged, whatever its name (arms such as "gt-literal").
    const bool two_staged = !s1.empty() || paired;
    if (!s2.empty())
      (two_staged ? two_stage : one_stage)
          .push_back({a.name + (two_staged ? ": stage 2 (corridor)" : " (corridor)"),
                      true,
                      two_staged,
                      {s2}});
    if (paired)
      sharing.push_back(a.name);
    else if (two_staged)
      stage1.series.push_back(std::move(s1));
  }
  if (!sharing.empty()) {
    StageSeries s1 = collect_series(ArmRuns{kSharedSeries, ex.stage1}, Stage::Locomotion, axis);
    if (!s1.empty()) stage1.series.insert(stage1.series.begin(), std::move(s1));
  }
  std::vector<Panel> panels = one_stage;
  if (!stage1.series.empty()) {
    if (stage1.series.size() == 1 && sharing.empty())
      stage1.title = stage1.series[0].approach + ": stage 1 (plain)";
    else if (stage1.series.size() == 1)
      // Short enough for a panel's width: two arms by name, more as "shared".
      stage1.title = sharing.size() <= 2 ? "stage 1 (plain) of " + name_list(sharing)
                                         : "stage 1 (plain, shared)";
    else
      stage1.title = "stage 1 (plain, sensorless)";
    panels.push_back(stage1);
  }
  panels.insert(panels.end(), two_stage.begin(), two_stage.end());
  return panels;
}

// The legend: each arm's colour, then what the lines are, then what some panel draws.
std::vector<LegendEntry> figure5_legend(const ExperimentFolder& ex,
                                        const std::vector<Panel>& panels, const ArmPalette& palette,
                                        double threshold) {
  std::vector<LegendEntry> legend;
  bool any_unfinished = false, any_rough = false;
  for (const Panel& p : panels)
    for (const StageSeries& s : p.series) {
      any_unfinished = any_unfinished || !s.unfinished.empty();
      for (const auto* set : {&s.finished, &s.unfinished})
        for (const RunCurve& r : *set)
          any_rough = any_rough || r.rough_from.has_value();
    }
  const auto add_arm = [&](const std::string& name, const std::string& label,
                           const std::vector<RunFolder>& runs) {
    int finished = 0;
    for (const RunFolder& r : runs)
      finished += r.finished() && !r.rows.empty() ? 1 : 0;
    if (finished > 0)
      legend.push_back(
          {LegendSample::Line, "lw 2.5", palette.of(name),
           label + ": " + std::to_string(finished) + " finished run" + (finished == 1 ? "" : "s")});
  };
  for (const ArmRuns& a : ex.arms)
    add_arm(a.name, a.name, a.runs);
  const bool shared_drawn = std::any_of(panels.begin(), panels.end(), [](const Panel& p) {
    return std::any_of(p.series.begin(), p.series.end(),
                       [](const StageSeries& s) { return s.approach == kSharedSeries; });
  });
  if (shared_drawn) add_arm(kSharedSeries, "stage 1", ex.stage1);
  legend.push_back({LegendSample::Line, "lw 2.5", "#606060", "median of best so far"});
  legend.push_back({LegendSample::Box, "", "#cfcfcf", "interquartile band"});
  legend.push_back({LegendSample::Line, "lw 1.2 dt 2", "#606060", "median best of generation"});
  legend.push_back({LegendSample::Line, "lw 0.5", "#a0a0a0", "single runs: best so far"});
  if (any_unfinished)
    legend.push_back({LegendSample::Line, "lw 0.5 dt 2", "#a0a0a0", "unfinished runs"});
  if (any_rough) legend.push_back(rough_entry());
  legend.push_back(threshold_entry(threshold));
  return legend;
}

// What drawing a panel needs besides the panel itself.
struct Drawing {
  const fs::path& out_dir;
  const ArmPalette& palette;
  Figure5X axis;
  double threshold;
  double corridor_x;  // the corridor panels' shared x range (against evaluations)
};

// The y axis: a corridor trial ends at the exit, at 120; stage 1, on the plain, may go beyond,
// and is drawn up to its highest upper quartile, so that the bands show whole.
double panel_top(const Panel& p, const std::vector<SeriesQuartiles>& quartiles, double threshold) {
  double top = threshold < kCorridorFitnessCap ? kCorridorFitnessCap : fitness_top(0.0, threshold);
  if (!p.corridor) {
    double q3 = 0.0;
    for (const SeriesQuartiles& s : quartiles)
      for (const double v : s.q3)
        if (!std::isnan(v)) q3 = std::max(q3, v);
    top = std::max(top, axis_top(q3 * 1.05));
  }
  return top;
}

// The x axis's commands of a panel, and in `xcol` the using-column of x.
std::string panel_x_axis(const Panel& p, const Drawing& d, std::string& xcol) {
  xcol = "1";
  if (d.axis == Figure5X::Generations) {
    std::size_t length = 0;
    for (const StageSeries& s : p.series)
      length = std::max(length, static_cast<std::size_t>(s.x_max()) + 1);
    return generation_axis(length);
  }
  // The corridor panels share one range, so that the two-stage arms pay for their stage 1.
  double last = d.corridor_x;
  if (!p.corridor) {
    last = 0.0;
    for (const StageSeries& s : p.series)
      last = std::max(last, s.x_max());
  }
  const EvaluationAxis x = evaluation_axis(last);
  xcol = x.xcol();
  return x.commands(p.two_staged ? "evaluations, both stages" : "evaluations");
}

// The label that says how many runs are drawn at the top, above it; none if no run is.
std::string above_label(const Panel& p, double top) {
  int above = 0;
  for (const StageSeries& s : p.series)
    above += s.runs_above(top);
  std::string body = "unset label\n";
  if (above > 0)
    body += "set label " +
            gnuplot_quote(std::to_string(above) + " run" + (above == 1 ? "" : "s") + " above " +
                          fmt("%g", top) + (p.corridor ? " (open exit)" : "") + ", drawn at " +
                          fmt("%g", top)) +
            " at graph 0.98, graph 0.05 right front font ',6' tc rgb '#404040'\n";
  return body;
}

// The panel's plot command: every series' single runs first, under every band and median, then
// the line at the threshold. Writes each series' data files.
std::string panel_plot(const Panel& p, const std::vector<SeriesQuartiles>& quartiles,
                       const std::string& xcol, const Drawing& d) {
  PlotClauses plot;
  std::size_t runs_in_panel = 0;
  for (const StageSeries& s : p.series)
    runs_in_panel += s.finished.size() + s.unfinished.size();
  std::vector<std::string> bands, medians;
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const StageSeries& s = p.series[k];
    const SeriesQuartiles& sum = quartiles[k];
    const std::string stem =
        "fig5_stage" + std::to_string(stage_number(s.stage)) + "_" + s.approach;
    const std::string file = "'" + stem + ".dat'";
    const bool has_rough = write_series_data(d.out_dir, stem, s, sum, d.axis);
    const std::string light = d.palette.faint(s.approach, runs_in_panel);
    const std::string thick = d.palette.of(s.approach);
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
  plot.add(threshold_clause(d.threshold));
  return plot.plot();
}

// Panel i's commands: margins, its lettered title, axes, the label of runs above, its plot.
std::string panel_commands(const Panel& p, std::size_t i,
                           const std::vector<SeriesQuartiles>& quartiles, const PanelGrid& grid,
                           const Drawing& d) {
  const double top = panel_top(p, quartiles, d.threshold);
  std::string title = p.title;
  title.insert(0, {'(', static_cast<char>('a' + i), ')', ' '});
  std::string body = grid.margins(i);
  body += "set title " + gnuplot_quote(title) + " noenhanced offset 0,-0.6\n";
  std::string xcol;
  body += panel_x_axis(p, d, xcol);
  body += fitness_axis(top);
  body += "atmost(y) = y > " + fmt("%g", top) + " ? " + fmt("%g", top) + " : y\n";
  body += above_label(p, top);
  body += panel_plot(p, quartiles, xcol, d);
  return body;
}

}  // namespace

FigureResult write_figure5(const ExperimentFolder& ex, const fs::path& out_dir, Rendering rendering,
                           double threshold, Figure5X axis,
                           const std::vector<std::string>& shared_stage1) {
  fs::create_directories(out_dir);
  const ArmPalette palette(ex);
  const std::vector<Panel> panels = arrange_panels(ex, axis, shared_stage1);
  // The quartiles, and the corridor panels' x range.
  std::vector<std::vector<SeriesQuartiles>> quartiles;
  double corridor_x = 0.0;
  for (const Panel& p : panels) {
    quartiles.emplace_back();
    for (const StageSeries& s : p.series) {
      quartiles.back().push_back(summarise_series(s));
      if (p.corridor) corridor_x = std::max(corridor_x, s.x_max());
    }
  }
  const std::vector<LegendEntry> legend = figure5_legend(ex, panels, palette, threshold);
  const PanelGrid grid(panels.size(), legend.size(), 3);
  const Drawing drawing{out_dir, palette, axis, threshold, corridor_x};

  std::string body = "set datafile missing 'NaN'\n";
  body += kPanelSetup;
  body += "set ylabel 'best fitness'\nset multiplot\n";
  if (panels.empty())
    body += grid.margins(0) + "set title 'no stats.csv rows yet'\nplot NaN notitle\n";
  for (std::size_t i = 0; i < panels.size(); ++i)
    body += panel_commands(panels[i], i, quartiles[i], grid, drawing);
  body += "unset label\n";
  body += grid.legend_margins() + legend_plot(legend, grid.per_row);
  body += "unset multiplot\n";
  const fs::path script = out_dir / "fig5.gp";
  write_text_file(script, two_format_script("fig5", grid.canvas(), body));
  return render_gnuplot(script, "fig5", rendering);
}

}  // namespace snakebot::report
