#include "report/figure6_panels.hpp"

#include <algorithm>
#include <string_view>

#include "worker/scene.hpp"

namespace snakebot::report {

namespace {

// As the replay page sees the box (one classification for both pictures).
ObstacleKind classify(const BoxSpec& b, const SceneLayout& layout) {
  const std::string_view kind = box_kind(b, layout);
  if (kind == "rough") return ObstacleKind::SmallBox;
  return kind == "tall_box" ? ObstacleKind::TallBox : ObstacleKind::Wall;
}

// How far beyond the exit Figure 6 shows the corridor, m.
constexpr double kBeyondExitM = 0.3;

}  // namespace

TrajectoryPanel trajectory_panel(const std::string& name, const std::string& title,
                                 const ReplayTrial& trial) {
  TrajectoryPanel panel;
  panel.name = name;
  panel.title = title;
  for (const TrajectoryRow& row : trial.rows)
    panel.trajectory.push_back({row.time_s, row.centre_of_mass.x(), row.centre_of_mass.y(),
                                row.segments[7].x(), row.segments[7].y()});
  const SceneLayout layout = make_scene_layout(trial.def, trial.spec.scene);
  MapDrawing& map = panel.map;
  const double half = 0.5 * layout.width_m;
  map.x_min = -trial.def.scene.wall_thickness_m;
  // A little beyond the exit, so that its line and a bot ending on it show whole.
  map.x_max = layout.exit_x_m + kBeyondExitM;
  map.y_min = -half - trial.def.scene.wall_thickness_m;
  map.y_max = half + trial.def.scene.wall_thickness_m;
  map.exit_x = layout.exit_x_m;
  map.fitness100_x = layout.start_x_m + layout.way_m() * 100.0 / 120.0;
  for (const BoxSpec& b : layout.boxes)
    map.obstacles.push_back(
        {classify(b, layout), b.centre_x_m, b.centre_y_m, b.size_x_m, b.size_y_m, b.yaw_rad});
  // The corridor is the picture: a bot that leaves it by an open exit is cut at the edge (and the
  // figure says where it went), so that it does not shrink the other panels. The plain has no
  // edge: the path is the picture.
  if (layout.kind == SceneKind::Corridor) return panel;
  for (const TrajectorySample& p : panel.trajectory) {
    map.x_max = std::max({map.x_max, p.com_x + 0.05, p.central_x + 0.05});
    map.x_min = std::min({map.x_min, p.com_x - 0.05, p.central_x - 0.05});
    map.y_max = std::max({map.y_max, p.com_y + 0.05, p.central_y + 0.05});
    map.y_min = std::min({map.y_min, p.com_y - 0.05, p.central_y - 0.05});
  }
  return panel;
}

}  // namespace snakebot::report
