#include "report/figure6.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "common/base/errors.hpp"
#include "report/gnuplot.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// The kinds in the order the map file lists them, and their look.
struct KindStyle {
  ObstacleKind kind;
  const char* title;
  const char* colour;
};
// The replay page's colours (report/replay/viewer.js: wall, tall_box, rough), so that the figure
// and the 3D view read alike.
constexpr std::array<KindStyle, 3> kKinds = {{{ObstacleKind::Wall, "walls", "#9aa0a8"},
                                              {ObstacleKind::TallBox, "tall boxes", "#4a78c8"},
                                              {ObstacleKind::SmallBox, "small boxes", "#8a6a45"}}};
// Drawn in this order (indices into kKinds): small boxes first, so that where the rough terrain's
// boxes lie under a tall box or a wall, the tall box or the wall is what shows.
constexpr std::array<std::size_t, 3> kDrawOrder = {2, 1, 0};

// The paths in black and in the replay's snake colour, clear of the blue boxes; start, end and
// where a path leaves the picture in the replay's head colour; the replay's floor lines.
constexpr const char* kComColour = "#000000";
constexpr const char* kCentralColour = "#2ab0a0";
constexpr const char* kEndsColour = "#e07010";
constexpr const char* kLabelColour = "#303030";
constexpr const char* kExitColour = "#d04040";
constexpr const char* kFitness100Colour = "#3cc060";
constexpr double kLabelFontPt = 6.0;  // the time marks' labels

using KindsPresent = std::array<bool, 3>;

KindsPresent kinds_present(const TrajectoryPanel& p) {
  KindsPresent present{};
  for (const Footprint& o : p.map.obstacles)
    for (std::size_t k = 0; k < kKinds.size(); ++k)
      present[k] = present[k] || o.kind == kKinds[k].kind;
  return present;
}

// The x range every panel is drawn on: the union of theirs.
struct XRange {
  double min = 0, max = 0;
};

XRange union_x(const std::vector<TrajectoryPanel>& panels) {
  XRange x{panels.front().map.x_min, panels.front().map.x_max};
  for (const TrajectoryPanel& p : panels) {
    x.min = std::min(x.min, p.map.x_min);
    x.max = std::max(x.max, p.map.x_max);
  }
  return x;
}

// Writes <name>.dat and <name>_map.dat; returns the map file's index of each kind (-1: absent).
std::array<int, 3> write_panel_data(const fs::path& out_dir, const TrajectoryPanel& p) {
  if (p.trajectory.empty()) throw InputError("figure 6 (" + p.name + "): the trajectory is empty");
  char buf[256];
  std::string data = "# time_s com_x com_y central_x central_y (metres)\n";
  for (const auto& s : p.trajectory) {
    std::snprintf(buf, sizeof buf, "%.4f %.6f %.6f %.6f %.6f\n", s.time_s, s.com_x, s.com_y,
                  s.central_x, s.central_y);
    data += buf;
  }
  write_text_file(out_dir / (p.name + ".dat"), data);

  // Each obstacle as a closed polygon (five corners, blank line between), one gnuplot `index`
  // per kind present, so that each kind is filled with its own colour.
  const KindsPresent present = kinds_present(p);
  std::array<int, 3> index{-1, -1, -1};
  std::string header = "# obstacle footprints x y (metres); index";
  std::string boxes;
  int next = 0;
  for (std::size_t k = 0; k < kKinds.size(); ++k) {
    if (!present[k]) continue;
    index[k] = next;
    header += std::string(next == 0 ? " " : ", ") + std::to_string(next) + " " + kKinds[k].title;
    ++next;
    for (const auto& o : p.map.obstacles) {
      if (o.kind != kKinds[k].kind) continue;
      // The corners in order, the first repeated to close the polygon.
      const double c = std::cos(o.yaw_rad), sn = std::sin(o.yaw_rad);
      const double hx[] = {-0.5, 0.5, 0.5, -0.5, -0.5}, hy[] = {-0.5, -0.5, 0.5, 0.5, -0.5};
      for (int i = 0; i < 5; ++i) {
        const double dx = hx[i] * o.size_x, dy = hy[i] * o.size_y;
        std::snprintf(buf, sizeof buf, "%.6f %.6f\n", o.centre_x + c * dx - sn * dy,
                      o.centre_y + sn * dx + c * dy);
        boxes += buf;
      }
      boxes += "\n";
    }
    boxes += "\n";
  }
  if (next == 0) header += ": none (no obstacle)";
  write_text_file(out_dir / (p.name + "_map.dat"), header + "\n" + boxes);
  return index;
}

// Whether a sample's both points lie in the area drawn.
bool inside(const MapDrawing& m, const TrajectorySample& s) {
  const auto in = [&](double x, double y) {
    return x >= m.x_min && x <= m.x_max && y >= m.y_min && y <= m.y_max;
  };
  return in(s.com_x, s.com_y) && in(s.central_x, s.central_y);
}

// The first sample outside the area drawn, if the path leaves it.
std::optional<std::size_t> leaves_at(const TrajectoryPanel& p, const MapDrawing& area) {
  for (std::size_t i = 0; i < p.trajectory.size(); ++i)
    if (!inside(area, p.trajectory[i])) return i;
  return std::nullopt;
}

// One time mark: its time and its sample.
struct Mark {
  double time_s;
  std::size_t sample;
};

// The samples nearest each mark's time, every time_mark_interval() seconds strictly between the
// start and the end, while the path is in the area drawn.
std::vector<Mark> marks(const TrajectoryPanel& p, const MapDrawing& area) {
  std::vector<Mark> out;
  const double end = p.trajectory.back().time_s;
  const double step = time_mark_interval(end);
  const std::size_t stop = leaves_at(p, area).value_or(p.trajectory.size());
  std::size_t i = 0;
  for (int k = 1; k * step < end - 1e-9; ++k) {
    const double t = k * step;
    while (i + 1 < p.trajectory.size() &&
           std::abs(p.trajectory[i + 1].time_s - t) <= std::abs(p.trajectory[i].time_s - t))
      ++i;
    if (i >= stop) break;
    out.push_back({t, i});
  }
  return out;
}

// The datablocks of a panel: $<id>_ends (start, and the end if in the area), $<id>_marks (time,
// x, y of the centre of mass at each mark), $<id>_labels (x, y, text of the labels kept),
// $<id>_leaves (the last sample in the area, if the path leaves it).
std::string marks_datablocks(const TrajectoryPanel& p, const MapDrawing& area,
                             const std::string& id, double inches_per_metre, double font_pt) {
  const auto xy = [](double x, double y) { return fmt("%.6f", x) + " " + fmt("%.6f", y) + "\n"; };
  const TrajectorySample& first = p.trajectory.front();
  const TrajectorySample& last = p.trajectory.back();
  const std::optional<std::size_t> leaves = leaves_at(p, area);
  std::string s = "$" + id + "_ends << EOD\n" + xy(first.com_x, first.com_y);
  if (!leaves) s += xy(last.com_x, last.com_y);
  s += "EOD\n$" + id + "_marks << EOD\n";
  std::vector<double> times, xs, ys;
  for (const Mark& m : marks(p, area)) {
    const TrajectorySample& at = p.trajectory[m.sample];
    s += fmt("%g", m.time_s) + " " + xy(at.com_x, at.com_y);
    times.push_back(m.time_s);
    xs.push_back(at.com_x);
    ys.push_back(at.com_y);
  }
  s += "EOD\n$" + id + "_labels << EOD\n";
  for (const TimeLabel& l : thin_time_labels(times, xs, ys, inches_per_metre, font_pt))
    s += fmt("%.6f", l.x) + " " + fmt("%.6f", l.y) + " \"" + l.text + "\"\n";
  s += "EOD\n";
  if (leaves && *leaves > 0) {
    const TrajectorySample& at = p.trajectory[*leaves - 1];
    s += "$" + id + "_leaves << EOD\n" + xy(at.com_x, at.com_y) + "EOD\n";
  }
  return s;
}

// What the title adds for a path that leaves the picture: when, and where it ends.
std::string leaving_note(const TrajectoryPanel& p, const MapDrawing& area) {
  const std::optional<std::size_t> leaves = leaves_at(p, area);
  if (!leaves) return "";
  const TrajectorySample& last = p.trajectory.back();
  return "; leaves the picture at " + fmt("%.1f", p.trajectory[*leaves].time_s) + " s, ends at (" +
         fmt("%.1f", last.com_x) + ", " + fmt("%.1f", last.com_y) + ") m";
}

// The plot command of one panel: the exit's and fitness 100's lines, obstacles (small boxes
// first, so that a tall box or a wall over one is what shows), both paths, the marks.
std::string panel_plot(const TrajectoryPanel& p, const MapDrawing& area,
                       const std::array<int, 3>& index, const std::string& id) {
  std::string lines = "unset arrow\n";
  const auto vertical = [&](std::optional<double> x, const char* style, const char* colour) {
    if (x && *x >= area.x_min && *x <= area.x_max)
      lines += "set arrow from first " + fmt("%.6f", *x) + ", graph 0 to first " + fmt("%.6f", *x) +
               ", graph 1 nohead front " + style + " lc rgb '" + colour + "'\n";
  };
  vertical(p.map.fitness100_x, "lw 1.2 dt 2", kFitness100Colour);
  vertical(p.map.exit_x, "lw 1.5", kExitColour);
  std::vector<std::string> clauses;
  const std::string map = "'" + p.name + "_map.dat'";
  for (const std::size_t k : kDrawOrder)
    if (index[k] >= 0)
      clauses.push_back(map + " index " + std::to_string(index[k]) +
                        " with filledcurves closed fc rgb '" + kKinds[k].colour +
                        "' fs solid noborder notitle");
  const std::string data = "'" + p.name + ".dat'";
  clauses.push_back(data + " using 4:5 with lines lw 0.6 lc rgb '" + kCentralColour + "' notitle");
  clauses.push_back(data + " using 2:3 with lines lw 1.6 lc rgb '" + kComColour + "' notitle");
  if (!marks(p, area).empty()) {
    clauses.push_back("$" + id + "_marks using 2:3 with points pt 7 ps 0.45 lc rgb '" + kComColour +
                      "' notitle");
    clauses.push_back("$" + id + "_labels using 1:2:3 with labels boxed offset 0,0.7 font '," +
                      fmt("%g", kLabelFontPt) + "' tc rgb '" + kLabelColour + "' notitle");
  }
  clauses.push_back("$" + id + "_ends every ::0::0 using 1:2 with points pt 6 ps 1.2 lw 1.5 " +
                    "lc rgb '" + kEndsColour + "' notitle");
  if (leaves_at(p, area))
    clauses.push_back("$" + id + "_leaves using 1:2 with points pt 8 ps 1.2 lw 1.5 lc rgb '" +
                      kEndsColour + "' notitle");
  else
    clauses.push_back("$" + id + "_ends every ::1::1 using 1:2 with points pt 5 ps 1.0 " +
                      "lc rgb '" + kEndsColour + "' notitle");
  std::string s = lines + "plot ";
  for (std::size_t i = 0; i < clauses.size(); ++i)
    s += (i == 0 ? "" : ", \\\n     ") + clauses[i];
  return s + "\n";
}

constexpr std::size_t kLegendPerRow = 4;

// What some panel draws, for the legend.
struct Drawn {
  KindsPresent kinds{};
  bool marks = false, exit = false, fitness100 = false, leaves = false, ends = false;
};

// The legend: only what some panel draws.
std::string legend_plot(const Drawn& d, double mark_interval) {
  std::vector<LegendEntry> entries;
  for (std::size_t k = 0; k < kKinds.size(); ++k)
    if (d.kinds[k]) entries.push_back({LegendSample::Box, "", kKinds[k].colour, kKinds[k].title});
  if (d.fitness100)
    entries.push_back({LegendSample::Line, "lw 1.2 dt 2", kFitness100Colour, "fitness 100"});
  if (d.exit) entries.push_back({LegendSample::Line, "lw 1.5", kExitColour, "exit (fitness 120)"});
  entries.push_back({LegendSample::Line, "lw 1.6", kComColour, "centre of mass"});
  entries.push_back({LegendSample::Line, "lw 0.6", kCentralColour, "central segment"});
  entries.push_back({LegendSample::Point, "pt 6 ps 1.2 lw 1.5", kEndsColour, "start"});
  if (d.ends) entries.push_back({LegendSample::Point, "pt 5 ps 1.0", kEndsColour, "end"});
  if (d.leaves)
    entries.push_back(
        {LegendSample::Point, "pt 8 ps 1.2 lw 1.5", kEndsColour, "leaves the picture"});
  if (d.marks)
    entries.push_back({LegendSample::Point, "pt 7 ps 0.45", kComColour,
                       "every " + fmt("%g", mark_interval) + " s (time, s)"});
  return legend_plot(entries, kLegendPerRow);
}

// The legend's rows: as legend_plot(const Drawn&, double) lays them out.
std::size_t legend_rows(const Drawn& d) {
  std::size_t n = 3;  // centre of mass, central segment, start
  for (const bool k : d.kinds)
    n += k ? 1 : 0;
  for (const bool b : {d.fitness100, d.exit, d.ends, d.leaves, d.marks})
    n += b ? 1 : 0;
  return (n + kLegendPerRow - 1) / kLegendPerRow;
}

// The datablock prefix of panel i: "p0", "p1", ...
std::string panel_id(std::size_t i) {
  std::string id = std::to_string(i);
  id.insert(id.begin(), 'p');
  return id;
}

// Sizes, inches: the figure's width, the margins left and right of the plots, above each plot
// (its title), below it (the tic labels, under the last plot only; the tic marks under the
// others), the x label, and the legend at the bottom.
constexpr double kWidthIn = 7.0, kLeftIn = 0.7, kRightIn = 0.12, kTitleIn = 0.3, kTicsIn = 0.26,
                 kTicMarksIn = 0.1, kXLabelIn = 0.2, kLegendRowIn = 0.17;
constexpr double kFontPt = 8.0;

// A figure of `panels` stacked on one x range, `x_min`..`x_max`, with no room wasted: each plot's
// height is its width times its own area's aspect, so that a metre is as long across as along.
// Fills `canvas` and `datablocks` (the marks, defined before the script's loop).
std::string stacked_body(const std::vector<TrajectoryPanel>& panels,
                         const std::vector<std::array<int, 3>>& indices, double x_min, double x_max,
                         bool letters, Canvas& canvas, std::string& datablocks) {
  const double plot_w = kWidthIn - kLeftIn - kRightIn;
  const double inches_per_metre = plot_w / (x_max - x_min);
  std::vector<double> plot_h;
  double height = kXLabelIn;
  Drawn drawn;
  double duration = 0.0;
  std::vector<MapDrawing> areas;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const TrajectoryPanel& p = panels[i];
    MapDrawing area = p.map;
    area.x_min = x_min;
    area.x_max = x_max;
    areas.push_back(area);
    plot_h.push_back(plot_w * (p.map.y_max - p.map.y_min) / (x_max - x_min));
    height += kTitleIn + plot_h.back() + (i + 1 == panels.size() ? kTicsIn : kTicMarksIn);
    const KindsPresent k = kinds_present(p);
    for (std::size_t n = 0; n < drawn.kinds.size(); ++n)
      drawn.kinds[n] = drawn.kinds[n] || k[n];
    drawn.marks = drawn.marks || !marks(p, area).empty();
    drawn.exit = drawn.exit || (p.map.exit_x && *p.map.exit_x >= x_min && *p.map.exit_x <= x_max);
    drawn.fitness100 = drawn.fitness100 || (p.map.fitness100_x && *p.map.fitness100_x >= x_min &&
                                            *p.map.fitness100_x <= x_max);
    const bool leaves = leaves_at(p, area).has_value();
    drawn.leaves = drawn.leaves || leaves;
    drawn.ends = drawn.ends || !leaves;
    duration = std::max(duration, p.trajectory.back().time_s);
  }
  const double legend_in = kLegendRowIn * static_cast<double>(legend_rows(drawn)) + 0.06;
  height += legend_in;
  // A whole number of PNG pixels, so that the PNG keeps the plots' aspect exactly too (the slack
  // goes to the legend's band).
  height = std::ceil(height * kPngDpi - 1e-9) / kPngDpi;
  canvas.width_in = kWidthIn;
  canvas.height_in = height;
  canvas.font_pt = kFontPt;
  for (std::size_t i = 0; i < panels.size(); ++i)
    datablocks +=
        marks_datablocks(panels[i], areas[i], panel_id(i), inches_per_metre, kLabelFontPt);

  const auto at = [&](const char* side, double inches, double of) {
    return std::string("set ") + side + "margin at screen " + fmt("%.6f", inches / of) + "\n";
  };
  std::string s = fmt("set xrange [%.6f:", x_min) + fmt("%.6f]\n", x_max);
  s += "set xtics 1 out nomirror\nset mxtics 2\nset ytics 0.5 out nomirror\nset mytics 5\n";
  s += "set ylabel 'y (m)' offset 1.5,0\nset tics front\nunset key\n";
  // The time labels on a white ground, readable where a path crosses them.
  s += "set style textbox opaque margins 0.5,0.2 noborder\n";
  s += at("l", kLeftIn, kWidthIn) + at("r", kWidthIn - kRightIn, kWidthIn);
  s += "set multiplot\n";
  double top = height;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const TrajectoryPanel& p = panels[i];
    const bool last = i + 1 == panels.size();
    top -= kTitleIn;
    s += fmt("set yrange [%.6f:", p.map.y_min) + fmt("%.6f]\n", p.map.y_max);
    s += at("t", top, height) + at("b", top - plot_h[i], height);
    top -= plot_h[i] + (last ? kTicsIn : kTicMarksIn);
    std::string title = p.title + leaving_note(p, areas[i]);
    if (letters) title.insert(0, {'(', static_cast<char>('a' + i), ')', ' '});
    s += "set title " + gnuplot_quote(title) + " noenhanced offset 0,-0.6\n";
    // One x range for all: its tic labels under the last plot only, clear of the next title.
    s += last ? "set format x '%g'\nset xlabel 'x along the corridor (m)' offset 0,0.5\n"
              : "set format x ''\n";
    s += panel_plot(p, areas[i], indices[i], panel_id(i));
  }
  // The legend in the band at the bottom, in rows across the figure.
  s += at("t", legend_in, height) + at("b", 0.0, height);
  s += legend_plot(drawn, time_mark_interval(duration));
  s += "unset multiplot\n";
  return s;
}

}  // namespace

double time_mark_interval(double duration_s) {
  return duration_s <= 8.0 ? 1.0 : 2.0;
}

std::vector<TimeLabel> thin_time_labels(const std::vector<double>& times,
                                        const std::vector<double>& xs,
                                        const std::vector<double>& ys, double inches_per_metre,
                                        double font_pt) {
  // A label's box, inches: a digit about 0.6 of the font's size wide, a line 1.3 high, and a
  // little room between two.
  const double digit_in = 0.6 * font_pt / 72.0, line_in = 1.3 * font_pt / 72.0, gap_in = 0.04;
  const auto width = [&](const std::string& text) {
    return static_cast<double>(text.size()) * digit_in;
  };
  struct Kept {
    TimeLabel label;
    double first_time;
    double width_in;
  };
  std::vector<Kept> kept;
  const auto overlaps = [&](const Kept& k, double x, double y, double w) {
    return std::abs(k.label.x - x) * inches_per_metre < (k.width_in + w) / 2 + gap_in &&
           std::abs(k.label.y - y) * inches_per_metre < line_in + gap_in;
  };
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::string text = fmt("%g", times[i]);
    const double w = width(text);
    if (!kept.empty() && overlaps(kept.back(), xs[i], ys[i], w)) {
      // The bot lingers: the last label names the span ("4–12"; the dash is one character wide).
      Kept& k = kept.back();
      k.label.text = fmt("%g", k.first_time) + "\u2013" + text;
      k.width_in = width(fmt("%g", k.first_time)) + digit_in + w;
      continue;
    }
    if (std::any_of(kept.begin(), kept.end(),
                    [&](const Kept& k) { return overlaps(k, xs[i], ys[i], w); }))
      continue;  // it comes back where an earlier label is: its dot alone
    kept.push_back({{xs[i], ys[i], text}, times[i], w});
  }
  std::vector<TimeLabel> out;
  for (const Kept& k : kept)
    out.push_back(k.label);
  return out;
}

std::vector<FigureResult> write_trajectory_figures(const fs::path& out_dir,
                                                   const std::vector<TrajectoryPanel>& panels,
                                                   Rendering rendering) {
  std::vector<FigureResult> out;
  if (panels.empty()) return out;
  fs::create_directories(out_dir);
  const XRange x = union_x(panels);
  for (const TrajectoryPanel& p : panels) {
    const std::array<int, 3> index = write_panel_data(out_dir, p);
    Canvas canvas;
    std::string datablocks;
    const std::string body = stacked_body({p}, {index}, x.min, x.max, false, canvas, datablocks);
    const fs::path script = out_dir / (p.name + ".gp");
    write_text_file(script, two_format_script(p.name, canvas, body, datablocks));
    out.push_back(render_gnuplot(script, p.name, rendering));
  }
  return out;
}

FigureResult write_stacked_trajectory_figure(const fs::path& out_dir, const std::string& stem,
                                             const std::vector<TrajectoryPanel>& panels,
                                             Rendering rendering) {
  if (panels.empty()) throw InputError("figure 6 (" + stem + "): no trajectory to draw");
  fs::create_directories(out_dir);
  std::vector<std::array<int, 3>> indices;
  for (const TrajectoryPanel& p : panels)
    indices.push_back(write_panel_data(out_dir, p));
  Canvas canvas;
  std::string datablocks;
  const XRange x = union_x(panels);
  const std::string body = stacked_body(panels, indices, x.min, x.max, true, canvas, datablocks);
  const fs::path script = out_dir / (stem + ".gp");
  write_text_file(script, two_format_script(stem, canvas, body, datablocks));
  return render_gnuplot(script, stem, rendering);
}

}  // namespace snakebot::report
