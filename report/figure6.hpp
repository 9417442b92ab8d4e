// Figure 6: the trajectory of the centre of mass and of the central segment of a best-of-run bot,
// seen from above, over the corridor's map with its obstacles drawn. The caller records the
// trajectory with the simulation (worker's TrialRunner + TrajectoryRecorder) and passes it here
// with the map's boxes; this file only draws.
#pragma once

#include <filesystem>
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
  std::string title;  // e.g. "gt run-07, corridor map seed 123"
  std::vector<Footprint> obstacles;
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;  // the plotted area, metres
};

// Writes `<name>.dat` (trajectory), `<name>_map.dat` (obstacle rectangles), `<name>.gp` and,
// rendered, `<name>.png` into `out_dir`. Throws InputError if the trajectory is empty.
FigureResult write_trajectory_figure(const std::filesystem::path& out_dir, const std::string& name,
                                     const std::vector<TrajectorySample>& trajectory,
                                     const MapDrawing& map, Rendering rendering);

}  // namespace snakebot::report
