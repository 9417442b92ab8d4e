#include "report/run_convergence.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

#include "common/base/errors.hpp"
#include "report/convergence_plot.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// The stages the run has, in their order.
std::vector<Stage> run_stages(const RunFolder& run) {
  std::vector<Stage> stages;
  for (const StatsRow& r : run.rows)
    if (std::find(stages.begin(), stages.end(), r.stage) == stages.end()) stages.push_back(r.stage);
  std::sort(stages.begin(), stages.end(),
            [](Stage a, Stage b) { return stage_number(a) < stage_number(b); });
  return stages;
}

// What the figure draws, and the mark and line it has.
std::vector<LegendEntry> run_legend(const RunFolder& run, double threshold) {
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
  return legend;
}

// One stage's rows: the data file's text and what the axes and the rough mark need of them.
struct StageData {
  std::string text;
  std::size_t length = 0, points = 0;
  double top = 0.0;                                       // the highest best or mean + sd
  std::optional<std::pair<std::uint32_t, double>> rough;  // generation and best where it switched
};

StageData stage_data(const RunFolder& run, Stage stage) {
  StageData d;
  d.text = "# generation best mean median std rough\n";
  for (const StatsRow& r : run.rows) {
    if (r.stage != stage) continue;
    char line[256];
    std::snprintf(line, sizeof line, "%u %.6g %.6g %.6g %.6g %d\n", r.generation, r.best, r.mean,
                  r.median, r.std_dev, r.terrain == Terrain::Rough ? 1 : 0);
    d.text += line;
    d.length = std::max<std::size_t>(d.length, r.generation + 1u);
    ++d.points;
    d.top = std::max({d.top, r.best, r.mean + r.std_dev});
    if (r.terrain == Terrain::Rough && !d.rough) d.rough = std::pair(r.generation, r.best);
  }
  return d;
}

// The plot of one stage from its data file `file`; the rough mark from datablock $rough<S>.
std::string stage_plot(const StageData& d, const std::string& file, Stage stage, double threshold) {
  PlotClauses plot;
  if (d.points >= 2)
    plot.add("'" + file +
             "' using 1:($3-$5):($3+$5) with filledcurves fc rgb '#c8d4ec' fs solid noborder "
             "notitle");
  plot.add("'" + file + "' using 1:3 " +
           curve_style(d.points, "lw 1 lc rgb '#4060a0'", "pt 7 ps 0.6 lc rgb '#4060a0'") +
           " notitle");
  plot.add("'" + file + "' using 1:4 " +
           curve_style(d.points, "lw 1 dt 2 lc rgb '#4060a0'", "pt 6 ps 0.6 lc rgb '#4060a0'") +
           " notitle");
  plot.add("'" + file + "' using 1:2 " +
           curve_style(d.points, "lw 2.5 lc rgb '#c02020'", "pt 7 ps 1 lc rgb '#c02020'") +
           " notitle");
  if (d.rough)
    plot.add("$rough" + std::to_string(stage_number(stage)) + " using 1:2 with points " +
             kRoughPoint + " lc rgb '#404040' notitle");
  plot.add(threshold_clause(threshold));
  return plot.plot();
}

// A datablock: one point, where the corridor's rough terrain switched on; "" if it did not.
std::string rough_datablock(const StageData& d, Stage stage) {
  if (!d.rough) return "";
  return "$rough" + std::to_string(stage_number(stage)) + " << EOD\n" +
         std::to_string(d.rough->first) + " " + fmt("%.6g", d.rough->second) + "\nEOD\n";
}

// The panel's title: the stage, lettered when there are several.
std::string stage_title(Stage stage, std::size_t i, std::size_t stages) {
  std::string title = stage == Stage::Locomotion
                          ? "stage 1 (sensorless, plain)"
                          : (stages == 1 ? "corridor" : "stage 2 (corridor)");
  if (stages > 1) title.insert(0, {'(', static_cast<char>('a' + i), ')', ' '});
  return title;
}

}  // namespace

FigureResult write_run_convergence(const RunFolder& run, const fs::path& out_dir,
                                   const std::string& stem, Rendering rendering, double threshold) {
  if (run.rows.empty())
    throw InputError((run.dir / kStatsFile).string() +
                     ": no generation yet; run the evolution for one generation first");
  fs::create_directories(out_dir);
  const std::vector<Stage> stages = run_stages(run);
  const std::vector<LegendEntry> legend = run_legend(run, threshold);
  const std::size_t per_row = stages.size() == 1 ? 2 : 3;
  const PanelGrid grid(stages.size(), legend.size(), per_row);
  std::string body = kPanelSetup, datablocks;
  body += "set ylabel 'fitness'\nset multiplot\n";
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Stage stage = stages[i];
    const std::string file = stem + "_stage" + std::to_string(stage_number(stage)) + ".dat";
    const StageData d = stage_data(run, stage);
    write_text_file(out_dir / file, d.text);
    body += grid.margins(i);
    body += "set title " + gnuplot_quote(stage_title(stage, i, stages.size())) +
            " noenhanced offset 0,-0.6\n";
    body += generation_axis(d.length);
    body += fitness_axis(fitness_top(d.top, threshold));
    datablocks += rough_datablock(d, stage);
    body += stage_plot(d, file, stage, threshold);
  }
  body += grid.legend_margins() + legend_plot(legend, grid.per_row);
  body += "unset multiplot\n";
  const fs::path script = out_dir / (stem + ".gp");
  write_text_file(script, two_format_script(stem, grid.canvas(), body, datablocks));
  return render_gnuplot(script, stem, rendering);
}

}  // namespace snakebot::report
