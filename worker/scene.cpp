#include "worker/scene.hpp"

#include <cmath>
#include <numbers>

#include "common/base/random.hpp"

namespace snakebot {

namespace {

BoxSpec wall_box(double x0, double x1, double y0, double y1, double height) {
  BoxSpec b;
  b.centre_x_m = 0.5 * (x0 + x1);
  b.centre_y_m = 0.5 * (y0 + y1);
  b.centre_z_m = 0.5 * height;
  b.size_x_m = x1 - x0;
  b.size_y_m = y1 - y0;
  b.size_z_m = height;
  b.kind = SurfaceKind::Wall;
  return b;
}

// A group of tall boxes side by side between x0 and x1, standing on the wall at y = wall_y and
// reaching `depth` into the corridor (toward y = 0).
void add_tall_group(std::vector<BoxSpec>& boxes, int count, double x0, double x1, double wall_y,
                    double depth, double height) {
  if (count <= 0 || x1 <= x0 || depth <= 0) return;
  const double step = (x1 - x0) / count;
  const double inner_y = wall_y > 0 ? wall_y - depth : wall_y + depth;
  for (int i = 0; i < count; ++i) {
    const double a = x0 + i * step;
    boxes.push_back(
        wall_box(a, a + step, std::min(wall_y, inner_y), std::max(wall_y, inner_y), height));
  }
}

}  // namespace

bool SceneLayout::contains(double x, double y, double z) const {
  if (kind == SceneKind::Plain || x >= exit_x_m) return true;
  return z <= wall_height_m && std::abs(y) <= 0.5 * width_m + wall_thickness_m &&
         x >= -wall_thickness_m;
}

SceneLayout make_scene_layout(const SimDef& def, const SceneSpec& spec) {
  const PhysicsDef& p = def.physics;
  const SceneDef& s = def.scene;
  const double length = p.snake_length_m();
  SceneLayout layout;
  layout.kind = spec.kind;
  layout.start_x_m = s.start_clearance_m + p.segment_radius_m;
  layout.exit_x_m = s.corridor_length_lengths * length;
  if (spec.kind == SceneKind::Plain) return layout;

  const double width = s.corridor_width_lengths * length;
  const double half = 0.5 * width;
  const double exit = layout.exit_x_m;
  const double t = s.wall_thickness_m;
  const double h = s.wall_height_m;
  layout.width_m = width;
  layout.wall_height_m = h;
  layout.wall_thickness_m = t;
  layout.lid_height_m = s.lid == CorridorLid::Closed ? h : 0.0;
  // Side walls run from behind the closed end to the exit; the closed end spans both.
  layout.boxes.push_back(wall_box(-t, exit, half, half + t, h));
  layout.boxes.push_back(wall_box(-t, exit, -half - t, -half, h));
  layout.boxes.push_back(wall_box(-t, 0.0, -half, half, h));

  const auto at_way = [&](double fraction) { return layout.start_x_m + fraction * layout.way_m(); };
  const double depth = s.tall_box_protrusion * width;
  add_tall_group(layout.boxes, s.tall_boxes_per_group, at_way(s.group1_start_way),
                 at_way(s.group1_end_way), half, depth, h);
  add_tall_group(layout.boxes, s.tall_boxes_per_group, at_way(s.group2_start_way),
                 at_way(s.group2_end_way), -half, depth, h);

  if (spec.terrain == Terrain::Rough) {
    Rng rng = derive_rng(spec.map_seed, 0, 0, 0, StreamPurpose::MapSeed);
    const double x0 = at_way(s.rough_start_way);
    const double x1 = at_way(s.rough_end_way);
    for (int i = 0; i < s.rough_box_count; ++i) {
      BoxSpec b;
      b.kind = SurfaceKind::Rough;
      b.size_x_m = uniform(rng, s.rough_size_min_m, s.rough_size_max_m);
      b.size_y_m = uniform(rng, s.rough_size_min_m, s.rough_size_max_m);
      b.size_z_m = uniform(rng, s.rough_height_min_m, s.rough_height_max_m);
      b.centre_x_m = uniform(rng, x0, x1);
      b.centre_y_m = uniform(rng, -half, half);
      b.centre_z_m = 0.5 * b.size_z_m;
      b.yaw_rad = uniform(rng, 0.0, 0.5 * std::numbers::pi);
      layout.boxes.push_back(b);
    }
  }
  return layout;
}

void build_scene(SimWorld& world, const SceneDef& scene, const SceneLayout& layout) {
  int counter = 0;
  const auto friction_of = [&scene](SurfaceKind k) {
    switch (k) {
      case SurfaceKind::Floor:
        return scene.floor_friction;
      case SurfaceKind::Rough:
        return scene.rough_friction;
      default:
        return scene.wall_friction;
    }
  };
  const auto tag = [&](SurfaceKind k) { return world.add_tag({k, counter++, friction_of(k)}); };

  dGeomID floor = dCreatePlane(world.static_space(), 0, 0, 1, 0);
  dGeomSetData(floor, tag(SurfaceKind::Floor));
  // The lid: a downward-facing plane at wall height, so nothing can leave over the walls.
  if (layout.lid_height_m > 0) {
    dGeomID lid = dCreatePlane(world.static_space(), 0, 0, -1, -layout.lid_height_m);
    dGeomSetData(lid, tag(SurfaceKind::Lid));
  }
  for (const BoxSpec& b : layout.boxes) {
    dGeomID g = dCreateBox(world.static_space(), b.size_x_m, b.size_y_m, b.size_z_m);
    dGeomSetPosition(g, b.centre_x_m, b.centre_y_m, b.centre_z_m);
    if (b.yaw_rad != 0.0) {
      dMatrix3 r;
      dRFromAxisAndAngle(r, 0, 0, 1, b.yaw_rad);
      dGeomSetRotation(g, r);
    }
    dGeomSetData(g, tag(b.kind));
  }
}

}  // namespace snakebot
