// The ODE world of one trial: the world, the snake's space and the static scene's space, the
// contact group, and the physics sub-step (collision + dWorldQuickStep).
#pragma once

#include <ode/ode.h>

#include <deque>
#include <vector>

#include "common/sim_def.hpp"
#include "worker/ode_handles.hpp"

namespace snakebot {

// What a geom is, for contact friction and for what the LRF rays see.
enum class SurfaceKind : std::uint8_t { Segment, Floor, Wall, Lid, Rough };

// Attached to every geom through dGeomSetData.
struct GeomTag {
  SurfaceKind kind = SurfaceKind::Segment;
  int index = 0;          // segment index for Segment geoms, else a running number
  double friction = 1.0;  // Coulomb coefficient of this surface
};

class SimWorld {
 public:
  explicit SimWorld(const PhysicsDef& physics);
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  dWorldID world() const { return world_.get(); }
  // Holds the spheres; collided with itself (non-neighbours only) and with the static space.
  dSpaceID snake_space() const { return snake_space_.get(); }
  // Holds floor, walls, boxes and lid; never collided with itself.
  dSpaceID static_space() const { return static_space_.get(); }

  // A tag with a stable address for dGeomSetData, owned by the world.
  GeomTag* add_tag(const GeomTag& tag);

  // One physics sub-step of `dt_s` seconds: contacts, dWorldQuickStep, contacts removed.
  void step(double dt_s);

 private:
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void collide_pair(dGeomID a, dGeomID b);

  PhysicsDef physics_;
  // Declared first so that it is destroyed last, after the geoms and the contact group.
  WorldPtr world_;
  SpacePtr snake_space_;
  SpacePtr static_space_;
  JointGroupPtr contacts_;
  std::deque<GeomTag> tags_;
  std::vector<dContactGeom> contact_buffer_;
};

}  // namespace snakebot
