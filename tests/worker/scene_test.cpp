#include "worker/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ode_fixture.hpp"
#include "test_genomes.hpp"
#include "worker/trial.hpp"

namespace snakebot {
namespace {

SceneSpec corridor(Terrain terrain, std::uint64_t map_seed) {
  return SceneSpec{SceneKind::Corridor, terrain, map_seed};
}

std::vector<BoxSpec> rough_boxes(const SceneLayout& l) {
  std::vector<BoxSpec> out;
  std::copy_if(l.boxes.begin(), l.boxes.end(), std::back_inserter(out),
               [](const BoxSpec& b) { return b.kind == SurfaceKind::Rough; });
  return out;
}

TEST(Scene, CorridorIsOneSnakeLengthWideAndSevenLong) {
  const SimDef def;
  const SceneLayout l = make_scene_layout(def, corridor(Terrain::Smooth, 0));
  const double length = def.physics.snake_length_m();
  EXPECT_DOUBLE_EQ(l.width_m, length);
  EXPECT_DOUBLE_EQ(l.exit_x_m, 7.0 * length);
  EXPECT_EQ(l.wall_height_m, def.scene.wall_height_m);
  // No lid by default (the paper has none); the Closed option puts it at the walls' height.
  EXPECT_EQ(l.lid_height_m, 0.0);
  SimDef lidded;
  lidded.scene.lid = CorridorLid::Closed;
  EXPECT_EQ(make_scene_layout(lidded, corridor(Terrain::Smooth, 0)).lid_height_m,
            def.scene.wall_height_m);
  // 2 side walls + the closed end + 2 groups of 3 tall boxes.
  EXPECT_EQ(l.boxes.size(), 9u);
  // The second group ends where fitness reaches 100.
  double group2_end = 0;
  for (const BoxSpec& b : l.boxes)
    if (b.centre_y_m < 0 && b.centre_x_m > 0.5 * l.exit_x_m && b.size_y_m < l.width_m)
      group2_end = std::max(group2_end, b.centre_x_m + 0.5 * b.size_x_m);
  EXPECT_NEAR(120.0 * (group2_end - l.start_x_m) / l.way_m(), 100.0, 1e-9);
  // Tall boxes protrude 40% of the width.
  EXPECT_NEAR(l.boxes[3].size_y_m, 0.4 * l.width_m, 1e-12);
}

TEST(Scene, PlainHasNoBoxesButTheSameAxisAndScale) {
  const SimDef def;
  const SceneLayout plain = make_scene_layout(def, SceneSpec{});
  const SceneLayout corr = make_scene_layout(def, corridor(Terrain::Smooth, 0));
  EXPECT_TRUE(plain.boxes.empty());
  EXPECT_EQ(plain.lid_height_m, 0.0);
  EXPECT_DOUBLE_EQ(plain.way_m(), corr.way_m());
}

// The corridor's bounds (docs/manual.md "Trial, fitness and status"): up to the walls' height, out
// to the walls' outer faces, and everything at or past the exit.
TEST(Scene, TheCorridorsBoundsEndAtTheWallsTopsAndOuterFacesButNotAtTheExit) {
  const SimDef def;
  const SceneLayout l = make_scene_layout(def, corridor(Terrain::Smooth, 0));
  const double h = def.scene.wall_height_m;
  const double t = def.scene.wall_thickness_m;
  const double half = 0.5 * l.width_m;
  const double mid = 0.5 * l.exit_x_m;
  EXPECT_TRUE(l.contains(mid, 0.0, 0.03));
  EXPECT_TRUE(l.contains(mid, 0.0, h));
  EXPECT_FALSE(l.contains(mid, 0.0, std::nextafter(h, 1.0)));  // above the walls
  EXPECT_TRUE(l.contains(mid, half + t, 0.03));             // pressed into a wall, not through it
  EXPECT_FALSE(l.contains(mid, -(half + t + 1e-9), 0.03));  // beyond a side wall
  EXPECT_TRUE(l.contains(-t, 0.0, 0.03));
  EXPECT_FALSE(l.contains(-t - 1e-9, 0.0, 0.03));  // behind the closed end
  // At or past the exit a sphere has left the right way: anywhere, at any height.
  EXPECT_TRUE(l.contains(l.exit_x_m, 3.0, 2.0 * h));
  EXPECT_FALSE(l.contains(std::nextafter(l.exit_x_m, 0.0), 0.0, 2.0 * h));
  // The plain has no walls.
  EXPECT_TRUE(make_scene_layout(def, SceneSpec{}).contains(-5.0, 9.0, 3.0));
}

TEST(Scene, RoughTerrainIsFixedByTheMapSeed) {
  const SimDef def;
  const auto a = rough_boxes(make_scene_layout(def, corridor(Terrain::Rough, 7)));
  const auto b = rough_boxes(make_scene_layout(def, corridor(Terrain::Rough, 7)));
  const auto c = rough_boxes(make_scene_layout(def, corridor(Terrain::Rough, 8)));
  ASSERT_EQ(a.size(), static_cast<std::size_t>(def.scene.rough_box_count));
  EXPECT_EQ(a, b);
  ASSERT_EQ(c.size(), static_cast<std::size_t>(def.scene.rough_box_count));
  EXPECT_NE(a, c);
  EXPECT_TRUE(rough_boxes(make_scene_layout(def, corridor(Terrain::Smooth, 7))).empty());
  const SceneLayout l = make_scene_layout(def, corridor(Terrain::Rough, 7));
  for (const BoxSpec& box : a) {
    EXPECT_GE(box.size_x_m, def.scene.rough_size_min_m);
    EXPECT_LE(box.size_z_m, def.scene.rough_height_max_m);
    EXPECT_LE(std::abs(box.centre_y_m), 0.5 * l.width_m);
    EXPECT_GT(box.centre_x_m, l.start_x_m);
    EXPECT_LT(box.centre_x_m, l.exit_x_m);
  }
}

class WallTest : public testing::OdeTest {};

// Strong gaits driven into the walls, the closed end and the boxes, with no lid: every segment
// stays inside the corridor at every control step, and below 80% of the walls' height.
TEST_F(WallTest, TheSnakeStaysInsideTheCorridor) {
  const SimDef def;
  TrialRunner runner(def);
  const SceneLayout l = make_scene_layout(def, corridor(Terrain::Rough, 3));
  // The sidewinder, its mirror image (toward the closed end), and a full-amplitude gait.
  Genome backward = testing::sidewinder();
  backward.vertical.nodes[2].value = -backward.vertical.nodes[2].value;
  backward.vertical.nodes[5].value = -backward.vertical.nodes[5].value;
  Genome wild = testing::sidewinder();
  wild.horizontal.nodes[1].value = 2.0;
  wild.vertical =
      testing::tree({testing::op(Symbol::Mul), testing::k(0.7), testing::op(Symbol::Adf)});
  for (const Genome& g : {testing::sidewinder(), backward, wild}) {
    TrajectoryRecorder rec;
    const TrialResult r = runner.run(g, TrialSpec{corridor(Terrain::Rough, 3), 1}, &rec);
    EXPECT_EQ(r.status, TrialStatus::Ok) << r.message;
    double top = 0;
    for (const TrajectoryRow& row : rec.rows())
      for (const auto& p : row.segments) {
        ASSERT_GT(p.x(), 0.0) << "behind the closed end at t = " << row.time_s;
        ASSERT_LT(std::abs(p.y()), 0.5 * l.width_m) << "through a wall at t = " << row.time_s;
        top = std::max(top, p.z() + def.physics.segment_radius_m);
      }
    // The peak height is sampled at every sub-step, the trajectory at every control step.
    EXPECT_GE(r.peak_height_m, top);
    EXPECT_LT(r.peak_height_m, 0.8 * def.scene.wall_height_m);
  }
}

}  // namespace
}  // namespace snakebot
