// The ODE world of one trial: the world, the snake's space and the static scene's space, the
// contact group, and the physics sub-step (collision + dWorldQuickStep).
#pragma once

#include <ode/ode.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include "common/trial/sim_def.hpp"
#include "worker/ode_handles.hpp"
#include "worker/static_grid.hpp"

namespace snakebot {

// What a geom is, for contact friction and for what the LRF rays see.
enum class SurfaceKind : std::uint8_t { Segment, Floor, Wall, Lid, Rough };

// Attached to every geom through dGeomSetData.
struct GeomTag {
  SurfaceKind kind = SurfaceKind::Segment;
  int index = 0;          // segment index for Segment geoms, else a running number
  double friction = 1.0;  // Coulomb coefficient of this surface
};

// How the snake is collided with the static scene. Every mode gives the same contacts in the same
// order (bit-identical trajectories); the old ones stay for benchmarks and tests.
enum class StaticPass : std::uint8_t {
  Grid,      // StaticGrid: each sphere against the static geoms near it (the default)
  OdeSpace,  // ODE's dSpaceCollide2 of the two simple spaces: each sphere against every geom
  Checked,   // both, throwing RuntimeFailure if their pair sequences differ (tests)
};

class SimWorld {
 public:
  explicit SimWorld(const PhysicsDef& physics, StaticPass pass = StaticPass::Grid);
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  dWorldID world() const { return world_.get(); }
  // Holds the spheres; collided with itself (non-neighbours only) and with the static space.
  dSpaceID snake_space() const { return snake_space_.get(); }
  // Holds floor, walls, boxes and lid; never collided with itself.
  dSpaceID static_space() const { return static_space_.get(); }

  // A tag with a stable address for dGeomSetData, owned by the world.
  GeomTag* add_tag(const GeomTag& tag);

  // One physics sub-step of `dt_s` seconds: contacts, dWorldQuickStep, contacts removed. With
  // StaticPass::Grid the static geoms must not move or change once the first step has run (the
  // grid is rebuilt only when their number changes).
  void step(double dt_s);

  // Under StaticPass::Checked: the sub-steps and the (sphere, static geom) pairs compared so far.
  long checked_steps() const { return checked_steps_; }
  long checked_pairs() const { return checked_pairs_; }

 private:
  static void near_callback(void* data, dGeomID a, dGeomID b);
  static void record_callback(void* data, dGeomID a, dGeomID b);
  void collide_pair(dGeomID a, dGeomID b);
  StaticGrid& grid();
  void checked_static_pass();

  PhysicsDef physics_;
  // Declared first so that it is destroyed last, after the geoms and the contact group.
  WorldPtr world_;
  SpacePtr snake_space_;
  SpacePtr static_space_;
  JointGroupPtr contacts_;
  std::deque<GeomTag> tags_;
  std::vector<dContactGeom> contact_buffer_;
  StaticPass pass_;
  std::unique_ptr<StaticGrid> grid_;
  std::vector<std::pair<dGeomID, dGeomID>> ode_pairs_, grid_pairs_;  // StaticPass::Checked
  long checked_steps_ = 0, checked_pairs_ = 0;
};

}  // namespace snakebot
