// The static scenes: the open plain, and the corridor (walls, closed end, lid, two groups of tall
// boxes, optional rough terrain from a map seed). The corridor runs along +x from its closed end
// at x = 0; the snake starts stretched across it, at the closed end.
#pragma once

#include <vector>

#include "common/sim_def.hpp"
#include "common/trial_types.hpp"
#include "worker/world.hpp"

namespace snakebot {

// A box of the scene, axis-aligned but for a yaw about z.
struct BoxSpec {
  double centre_x_m = 0, centre_y_m = 0, centre_z_m = 0;
  double size_x_m = 0, size_y_m = 0, size_z_m = 0;
  double yaw_rad = 0;
  SurfaceKind kind = SurfaceKind::Wall;  // Wall (walls, closed end, tall boxes) or Rough
  bool operator==(const BoxSpec&) const = default;
};

// Everything about a scene that the trial and its fitness need, before any ODE object exists.
struct SceneLayout {
  SceneKind kind = SceneKind::Plain;
  double start_x_m = 0;     // x of the snake's stretched centre line at the start
  double exit_x_m = 0;      // x of the corridor's exit (the same on the plain)
  double width_m = 0;       // inner width of the corridor (0 on the plain)
  double lid_height_m = 0;  // height of the lid; 0 when there is none
  std::vector<BoxSpec> boxes;

  // Distance from the start to the exit: progress over it scores 120, m.
  double way_m() const { return exit_x_m - start_x_m; }
};

// Computes the scene's geometry; rough-terrain boxes come from the map seed alone.
SceneLayout make_scene_layout(const SimDef& def, const SceneSpec& spec);

// Creates the layout's static geoms (floor plane, boxes, lid plane) in world.static_space().
void build_scene(SimWorld& world, const SceneDef& scene, const SceneLayout& layout);

}  // namespace snakebot
