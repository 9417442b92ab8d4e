// Figure 6: the trajectory of the centre of mass and of the central segment of a best-of-run bot,
// seen from above, over the corridor's map with its obstacles drawn, with the start, the end and
// a mark every few seconds along the path. The caller records the trajectory with the simulation
// (worker's TrialRunner + TrajectoryRecorder) and passes it here with the map's boxes; this file
// only draws, as PNG and PDF (or SVG).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/gnuplot.hpp"

namespace snakebot::report {

// One sample of a trial, top view, in metres (x along the corridor, y across it).
struct TrajectorySample {
  double time_s = 0.0;
  double com_x = 0.0, com_y = 0.0;          // centre of mass of the 15 segments
  double central_x = 0.0, central_y = 0.0;  // segment 7 (the central one)
};

// An obstacle's footprint: a rectangle of the given sizes about its centre, turned by yaw about
// z; metres and radians.
enum class ObstacleKind { Wall, TallBox, SmallBox };
struct Footprint {
  ObstacleKind kind = ObstacleKind::SmallBox;
  double centre_x = 0.0, centre_y = 0.0;
  double size_x = 0.0, size_y = 0.0;
  double yaw_rad = 0.0;
};

struct MapDrawing {
  std::vector<Footprint> obstacles;
  // The area to show, metres: the corridor (a path that leaves it is cut at its edge, and the
  // panel says where and when), or on the plain the path's own extent.
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  std::optional<double> exit_x;        // the corridor's exit (fitness 120), m; drawn red
  std::optional<double> fitness100_x;  // where fitness reaches 100, m; drawn dashed green
};

// One trial's picture: its trajectory over its map.
struct TrajectoryPanel {
  std::string name;  // file stem of its data and its own figure, e.g. "fig6_gt"
  std::string
      title;  // the panel's title, short (seeds belong in the text), e.g. "gt run-02: 130.4"
  std::vector<TrajectorySample> trajectory;
  MapDrawing map;
};

// Seconds between two time marks on a trial of `duration_s` seconds: 2 s, 1 s for a trial of 8 s
// or less.
double time_mark_interval(double duration_s);

// A time mark's label and where it stands, m.
struct TimeLabel {
  double x = 0.0, y = 0.0;
  std::string text;  // "6", or "4–12" where the bot lingered from 4 s to 12 s
};

// The labels of time marks `times` (s) at `xs`, `ys` (m) on a plot of `inches_per_metre` (the
// same across and along) with labels of `font_pt`: a mark whose label would overlap the last
// label kept joins it ("4–12"), one that would overlap an earlier label has no label (its dot
// stays), so that no two labels overlap.
std::vector<TimeLabel> thin_time_labels(const std::vector<double>& times,
                                        const std::vector<double>& xs,
                                        const std::vector<double>& ys, double inches_per_metre,
                                        double font_pt);

// Writes every panel's `<name>.dat` (trajectory), `<name>_map.dat` (obstacle rectangles),
// `<name>.gp` and, rendered, `<name>.png` and `<name>.pdf` into `out_dir`, all on one x range
// (the union of the panels' areas), so that they compare side by side. Colours as on the replay
// page: walls grey, tall boxes blue, the rough terrain's small boxes brown; the exit a red line,
// fitness 100 a dashed green one. A path that leaves the area is cut at its edge: a triangle
// where it leaves, and the title says when and where it ends. Time marks every
// time_mark_interval(), their labels thinned by thin_time_labels(). The results in the order of
// `panels`. InputError if a trajectory is empty.
std::vector<FigureResult> write_trajectory_figures(const std::filesystem::path& out_dir,
                                                   const std::vector<TrajectoryPanel>& panels,
                                                   Rendering rendering);

// The panels stacked in one figure `stem`.{gp,png,pdf} (their data files as above, written by
// write_trajectory_figures), one x range with its tic labels under the last panel only, one
// legend at the bottom, panels lettered (a), (b), ...
FigureResult write_stacked_trajectory_figure(const std::filesystem::path& out_dir,
                                             const std::string& stem,
                                             const std::vector<TrajectoryPanel>& panels,
                                             Rendering rendering);

}  // namespace snakebot::report
