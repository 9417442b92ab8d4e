#include "report/robust_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/base/sample_summary.hpp"
#include "report/convergence_plot.hpp"
#include "report/figure5.hpp"
#include "report/palette.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

constexpr double kBoxHalfWidth = 0.32;  // of a group's interquartile box, x units

// The highest value a panel draws on its fitness axis.
double highest(const std::vector<RobustGroup>& groups, bool best_of_run) {
  double m = 0.0;
  for (const RobustGroup& g : groups)
    for (const double v : best_of_run ? g.best_of_run : g.robust)
      if (std::isfinite(v)) m = std::max(m, v);
  return m;
}

std::string data_file(const std::vector<RobustGroup>& groups) {
  std::string text = "# group x robust best_of_run run\n";
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const RobustGroup& g = groups[gi];
    text += "# " + g.label + "\n";
    for (std::size_t i = 0; i < g.robust.size(); ++i)
      text += std::to_string(gi) + " " +
              fmt("%.4f", static_cast<double>(gi) + robust_jitter(g.runs[i])) + " " +
              fmt("%.4f", g.robust[i]) + " " +
              (std::isfinite(g.best_of_run[i]) ? fmt("%.4f", g.best_of_run[i]) : "NaN") + " " +
              std::to_string(g.runs[i]) + "\n";
    // gnuplot's `index` counts data sets apart by two blank lines.
    text += "\n\n";
  }
  return text;
}

// Panel (a): the groups side by side, each box from its lower to its upper quartile, a bar at
// the median, the runs' points over them.
std::string groups_panel(const std::vector<RobustGroup>& groups, int trials, double top,
                         const PanelGrid& grid) {
  std::string p = grid.margins(0);
  p += "set title '(a) robust value of each run (K = " + std::to_string(trials) +
       ")' noenhanced offset 0,-0.6\n";
  p += "set xrange [-0.6:" + fmt("%g", static_cast<double>(groups.size()) - 0.4) + "]\n";
  p += "set xtics (";
  for (std::size_t gi = 0; gi < groups.size(); ++gi)
    p += (gi ? ", " : "") + gnuplot_quote(groups[gi].label) + " " + std::to_string(gi);
  // Tilted, so that long arm names do not run into each other.
  p += ") rotate by 25 right\nunset xlabel\nset grid noxtics ytics\n" + fitness_axis(top);
  p += "set ylabel 'robust value (fitness)'\n";
  PlotClauses plot;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const RobustGroup& g = groups[gi];
    const double x = static_cast<double>(gi);
    p += "set object " + std::to_string(gi + 1) + " rect from " + fmt("%g", x - kBoxHalfWidth) +
         "," + fmt("%.4f", g.q1) + " to " + fmt("%g", x + kBoxHalfWidth) + "," + fmt("%.4f", g.q3) +
         " behind fc rgb '" + g.colour + "' fs transparent solid 0.15 border lc rgb '" + g.colour +
         "'\n";
    p += "set arrow " + std::to_string(gi + 1) + " from " + fmt("%g", x - kBoxHalfWidth) + "," +
         fmt("%.4f", g.median) + " to " + fmt("%g", x + kBoxHalfWidth) + "," +
         fmt("%.4f", g.median) + " nohead lw 2.5 lc rgb '" + g.colour + "' front\n";
    plot.add("'robust_values.dat' index " + std::to_string(gi) +
             " using 2:3 with points pt 7 ps 0.45 lc rgb '" + g.colour + "' notitle");
  }
  p += plot.plot();
  return p + "unset object\nunset arrow\nset grid xtics ytics\n";
}

// Panel (b): each arm run's robust value against its best-of-run, and the line y = x.
std::string scatter_panel(const std::vector<RobustGroup>& groups, double top_y,
                          const PanelGrid& grid) {
  const double top_x = axis_top(std::max(kCorridorFitnessCap, highest(groups, true)));
  std::string p = grid.margins(1);
  p += "set title '(b) against best-of-run' noenhanced offset 0,-0.6\n";
  // A little room past the last tick: the runs at the cap are not drawn on the frame.
  p += "set xrange [0:" + fmt("%g", top_x * 1.04) + "]\nset xtics norotate 0," +
       fmt("%g", tick_step(top_x)) +
       "\nset format x '%.0f'\nset xlabel 'best-of-run fitness' offset 0,0.5\n" +
       fitness_axis(top_y) + "set ylabel 'robust value (fitness)'\n";
  PlotClauses plot;
  plot.add("x with lines dt 2 lw 1 lc rgb '#404040' notitle");
  for (std::size_t gi = 0; gi < groups.size(); ++gi)
    if (std::any_of(groups[gi].best_of_run.begin(), groups[gi].best_of_run.end(),
                    [](double v) { return std::isfinite(v); }))
      plot.add("'robust_values.dat' index " + std::to_string(gi) +
               " using 4:3 with points pt 7 ps 0.45 lc rgb '" + groups[gi].colour + "' notitle");
  return p + plot.plot();
}

}  // namespace

double robust_jitter(int run) {
  constexpr double kGolden = 0.6180339887498949;
  const double f = std::fmod(static_cast<double>(run) * kGolden, 1.0);
  return (f - 0.5) * 0.5;
}

std::vector<RobustGroup> robust_groups(const ExperimentFolder& ex,
                                       const std::vector<RunRobustValue>& values) {
  const ArmPalette palette(ex);
  std::vector<std::string> order;
  for (const ArmRuns& a : ex.arms)
    order.push_back(a.name);
  order.push_back(kSharedStage1Folder);
  std::vector<RobustGroup> groups;
  for (const std::string& name : order) {
    RobustGroup g;
    g.name = name;
    const bool seeds = name == kSharedStage1Folder;
    g.label = seeds ? "stage-1 seeds" : name;
    g.colour = palette.of(seeds ? std::string(kSharedStage1Series) : name);
    for (const RunRobustValue& v : values) {
      if (v.approach != name) continue;
      const RunFolder* run = seeds ? nullptr : find_run(ex, name, v.run);
      // An arm's value without its run folder's summary has no best-of-run to stand beside.
      if (!seeds && (!run || !run->summary)) continue;
      g.robust.push_back(v.mean);
      g.best_of_run.push_back(seeds ? std::numeric_limits<double>::quiet_NaN()
                                    : run->summary->best_fitness);
      g.runs.push_back(v.run);
    }
    if (g.robust.empty()) continue;
    std::vector<double> sorted = g.robust;
    std::sort(sorted.begin(), sorted.end());
    g.q1 = quantile_of_sorted(sorted, 0.25);
    g.median = quantile_of_sorted(sorted, 0.5);
    g.q3 = quantile_of_sorted(sorted, 0.75);
    groups.push_back(std::move(g));
  }
  return groups;
}

FigureResult write_robust_figure(const std::vector<RobustGroup>& groups, int trials,
                                 const fs::path& out_dir, Rendering rendering) {
  fs::create_directories(out_dir);
  write_text_file(out_dir / "robust_values.dat", data_file(groups));
  std::vector<LegendEntry> legend;
  for (const RobustGroup& g : groups)
    legend.push_back({LegendSample::Point, "pt 7 ps 0.6", g.colour,
                      g.label + ": " + std::to_string(g.robust.size()) + " run" +
                          (g.robust.size() == 1 ? "" : "s")});
  // The long entry last, where its row leaves it room.
  legend.push_back({LegendSample::Line, "lw 1 dt 2", "#404040", "robust = best-of-run"});
  legend.push_back({LegendSample::Box, "", "#cfcfcf", "box: quartiles, bar: median"});
  const PanelGrid grid(2, legend.size(), 3);
  const double top = axis_top(std::max(20.0, highest(groups, false) * 1.05));
  std::string body = "set datafile missing 'NaN'\n";
  body += kPanelSetup;
  body += "set multiplot\n";
  body += groups_panel(groups, trials, top, grid);
  body += scatter_panel(groups, top, grid);
  body += "unset label\n" + grid.legend_margins() + legend_plot(legend, grid.per_row);
  body += "unset multiplot\n";
  const fs::path script = out_dir / "robust_values.gp";
  write_text_file(script, two_format_script("robust_values", grid.canvas(), body));
  return render_gnuplot(script, "robust_values", rendering);
}

}  // namespace snakebot::report
