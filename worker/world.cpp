#include "worker/world.hpp"

#include <algorithm>
#include <cstdlib>

namespace snakebot {

SimWorld::SimWorld(const PhysicsDef& physics)
    : physics_(physics),
      world_((ensure_ode_initialised(), dWorldCreate())),
      snake_space_(dSimpleSpaceCreate(nullptr)),
      static_space_(dSimpleSpaceCreate(nullptr)),
      contacts_(dJointGroupCreate(0)),
      contact_buffer_(static_cast<std::size_t>(physics.max_contacts_per_pair)) {
  dWorldSetGravity(world(), 0, 0, -physics.gravity_m_s2);
  dWorldSetERP(world(), physics.world_erp);
  dWorldSetCFM(world(), physics.world_cfm);
  dWorldSetQuickStepNumIterations(world(), physics.solver_iterations);
  dWorldSetContactSurfaceLayer(world(), physics.contact_surface_layer_m);
}

GeomTag* SimWorld::add_tag(const GeomTag& tag) {
  tags_.push_back(tag);
  return &tags_.back();
}

void SimWorld::near_callback(void* data, dGeomID a, dGeomID b) {
  static_cast<SimWorld*>(data)->collide_pair(a, b);
}

void SimWorld::collide_pair(dGeomID a, dGeomID b) {
  const auto* ta = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tb = static_cast<const GeomTag*>(dGeomGetData(b));
  // Neighbouring segments overlap at their joint and must not push each other apart.
  if (ta->kind == SurfaceKind::Segment && tb->kind == SurfaceKind::Segment &&
      std::abs(ta->index - tb->index) <= 1)
    return;
  const int n =
      dCollide(a, b, physics_.max_contacts_per_pair, contact_buffer_.data(), sizeof(dContactGeom));
  for (int i = 0; i < n; ++i) {
    dContact c{};
    c.geom = contact_buffer_[static_cast<std::size_t>(i)];
    c.surface.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
    c.surface.mu = std::min(ta->friction, tb->friction);
    c.surface.soft_cfm = physics_.contact_soft_cfm;
    c.surface.soft_erp = physics_.contact_soft_erp;
    dJointID j = dJointCreateContact(world(), contacts_.get(), &c);
    dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
  }
}

void SimWorld::step(double dt_s) {
  // Two spaces: the snake against itself, then against the static scene; the static geoms are
  // never tested against each other (measured faster than one space, with identical results).
  dSpaceCollide(snake_space(), this, &SimWorld::near_callback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(snake_space()),
                 reinterpret_cast<dGeomID>(static_space()), this, &SimWorld::near_callback);
  dWorldQuickStep(world(), dt_s);
  dJointGroupEmpty(contacts_.get());
}

}  // namespace snakebot
