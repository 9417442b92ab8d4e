#include "report/figure6.hpp"

#include <cmath>
#include <cstdio>

#include "common/errors.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

FigureResult write_trajectory_figure(const fs::path& out_dir, const std::string& name,
                                     const std::vector<TrajectorySample>& trajectory,
                                     const MapDrawing& map, Rendering rendering) {
  if (trajectory.empty()) throw InputError("figure 6 (" + name + "): the trajectory is empty");
  fs::create_directories(out_dir);
  char buf[256];

  std::string data = "# time_s com_x com_y central_x central_y (metres)\n";
  for (const auto& s : trajectory) {
    std::snprintf(buf, sizeof buf, "%.4f %.6f %.6f %.6f %.6f\n", s.time_s, s.com_x, s.com_y,
                  s.central_x, s.central_y);
    data += buf;
  }
  write_text_file(out_dir / (name + ".dat"), data);

  // Each obstacle as a closed polygon (five corners, blank line between), grouped by kind so
  // that gnuplot fills each kind with its own colour through `index`.
  std::string boxes =
      "# obstacle footprints x y (metres); index 0 walls, 1 tall boxes, 2 small boxes\n";
  const ObstacleKind kinds[] = {ObstacleKind::Wall, ObstacleKind::TallBox, ObstacleKind::SmallBox};
  for (const ObstacleKind kind : kinds) {
    bool any = false;
    for (const auto& o : map.obstacles) {
      if (o.kind != kind) continue;
      any = true;
      // The corners in order, the first repeated to close the polygon.
      const double c = std::cos(o.yaw_rad), sn = std::sin(o.yaw_rad);
      const double hx[] = {-0.5, 0.5, 0.5, -0.5, -0.5}, hy[] = {-0.5, -0.5, 0.5, 0.5, -0.5};
      for (int k = 0; k < 5; ++k) {
        const double dx = hx[k] * o.size_x, dy = hy[k] * o.size_y;
        std::snprintf(buf, sizeof buf, "%.6f %.6f\n", o.centre_x + c * dx - sn * dy,
                      o.centre_y + sn * dx + c * dy);
        boxes += buf;
      }
      boxes += "\n";
    }
    // An empty index would make gnuplot fail; a degenerate point off the plot keeps it valid.
    if (!any) {
      std::snprintf(buf, sizeof buf, "%.6f %.6f\n\n", map.x_min - 1e3, map.y_min - 1e3);
      boxes += buf;
    }
    boxes += "\n";
  }
  write_text_file(out_dir / (name + "_map.dat"), boxes);

  std::string gp = png_terminal(1400, 500) + "\n";
  gp += "set output '" + name + ".png'\n";
  gp += "set title \"" + map.title + "\" noenhanced\n";
  gp += "set xlabel 'x along the corridor (m)'\nset ylabel 'y across (m)'\n";
  std::snprintf(buf, sizeof buf, "set xrange [%.6f:%.6f]\nset yrange [%.6f:%.6f]\n", map.x_min,
                map.x_max, map.y_min, map.y_max);
  gp += buf;
  gp += "set size ratio -1\nset key outside right top\n";
  gp += "plot '" + name +
        "_map.dat' index 0 with filledcurves closed fc rgb '#404040' title 'walls', \\\n";
  gp += "     '' index 1 with filledcurves closed fc rgb '#b05050' title 'tall boxes', \\\n";
  gp += "     '' index 2 with filledcurves closed fc rgb '#c8b078' title 'small boxes', \\\n";
  gp += "     '" + name +
        ".dat' using 2:3 with lines lw 2 lc rgb '#0050c0' title 'centre of mass', \\\n";
  gp += "     '' using 4:5 with lines lw 1 lc rgb '#00a050' title 'central segment'\n";
  const fs::path script = out_dir / (name + ".gp");
  write_text_file(script, gp);
  return render_gnuplot(script, out_dir / (name + ".png"), rendering);
}

}  // namespace snakebot::report
