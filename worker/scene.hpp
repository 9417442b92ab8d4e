// The static scenes: the open plain, and the corridor (walls, closed end, optional lid, two groups
// of tall boxes, optional rough terrain from a map seed). The corridor runs along +x from its
// closed end at x = 0; the snake starts stretched across it, at the closed end.
#pragma once

#include <vector>

#include "common/trial/sim_def.hpp"
#include "common/trial/trial_spec.hpp"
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
  double start_x_m = 0;         // x of the snake's stretched centre line at the start
  double exit_x_m = 0;          // x of the corridor's exit (the same on the plain)
  double width_m = 0;           // inner width of the corridor (0 on the plain)
  double wall_height_m = 0;     // height of walls, closed end and tall boxes (0 on the plain)
  double wall_thickness_m = 0;  // thickness of the side walls and the closed end (0 on the plain)
  double lid_height_m = 0;      // height of the lid; 0 when there is none
  std::vector<BoxSpec> boxes;

  // Distance from the start to the exit: progress over it scores 120, m.
  double way_m() const { return exit_x_m - start_x_m; }
  // Whether a sphere centre at (x, y, z), m, is within the corridor's bounds: at or past the exit
  // (x >= exit_x_m: the way out), or not above the walls' height (z <= wall height) and not
  // beyond the outer faces of the side walls (|y| <= width / 2 + thickness) and of the closed end
  // (x >= -thickness). A centre gets out of these bounds only over a wall or a tall box: soft
  // contacts let a sphere hit a wall a few cm deep, never through its 10 cm. True on the plain.
  bool contains(double x, double y, double z) const;
};

// Computes the scene's geometry; rough-terrain boxes come from the map seed alone.
SceneLayout make_scene_layout(const SimDef& def, const SceneSpec& spec);

// Creates the layout's static geoms (floor plane, boxes, lid plane) in world.static_space().
void build_scene(SimWorld& world, const SceneDef& scene, const SceneLayout& layout);

}  // namespace snakebot
