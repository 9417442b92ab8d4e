#include "report/figure6.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/errors.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

TEST(Figure6, WritesTrajectoryMapAndPng) {
  const fs::path dir = fs::temp_directory_path() / ("snakebot-fig6-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<TrajectorySample> traj;
  for (int i = 0; i <= 400; ++i) {
    const double t = i * 0.04;
    traj.push_back(
        {t, 0.2 * t, 0.3 + 0.05 * std::sin(t), 0.2 * t + 0.02, 0.3 + 0.1 * std::sin(t + 1)});
  }
  MapDrawing map;
  map.title = "gt run-00";
  map.x_min = -0.2;
  map.x_max = 3.5;
  map.y_min = -0.1;
  map.y_max = 0.7;
  map.obstacles = {{ObstacleKind::Wall, 1.65, -0.05, 3.7, 0.1, 0.0},
                   {ObstacleKind::Wall, 1.65, 0.65, 3.7, 0.1, 0.0},
                   {ObstacleKind::TallBox, 1.1, 0.12, 0.2, 0.24, 0.0},
                   {ObstacleKind::SmallBox, 2.0, 0.3, 0.04, 0.04, std::numbers::pi / 4}};
  const Rendering rendering = std::system("command -v gnuplot >/dev/null 2>&1") == 0
                                  ? Rendering::Render
                                  : Rendering::ScriptsOnly;
  const FigureResult f = write_trajectory_figure(dir, "fig6_gt", traj, map, rendering);
  const std::string data = slurp(dir / "fig6_gt.dat");
  EXPECT_NE(data.find("\n16.0000 3.200000 "), std::string::npos);
  const std::string boxes = slurp(dir / "fig6_gt_map.dat");
  EXPECT_NE(boxes.find("1.000000 0.000000\n1.200000 0.000000\n1.200000 0.240000\n"),
            std::string::npos);
  if (rendering == Rendering::Render) {
    ASSERT_TRUE(f.rendered) << f.message;
    EXPECT_EQ(slurp(f.png).substr(1, 3), "PNG");
  }
  EXPECT_THROW(write_trajectory_figure(dir, "empty", {}, map, Rendering::ScriptsOnly), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace snakebot::report
