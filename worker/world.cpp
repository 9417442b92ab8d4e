#include "worker/world.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "common/base/errors.hpp"

namespace snakebot {

SimWorld::SimWorld(const PhysicsDef& physics, StaticPass pass)
    : physics_(physics),
      world_((ensure_ode_initialised(), dWorldCreate())),
      snake_space_(dSimpleSpaceCreate(nullptr)),
      static_space_(dSimpleSpaceCreate(nullptr)),
      contacts_(dJointGroupCreate(0)),
      contact_buffer_(static_cast<std::size_t>(physics.max_contacts_per_pair)),
      pass_(pass) {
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

void SimWorld::record_callback(void* data, dGeomID a, dGeomID b) {
  static_cast<std::vector<std::pair<dGeomID, dGeomID>>*>(data)->emplace_back(a, b);
}

StaticGrid& SimWorld::grid() {
  // Cells of two sphere diameters: a sphere's bounding box then covers at most 2 x 2 cells.
  if (!grid_ || grid_->size() != dSpaceGetNumGeoms(static_space()))
    grid_ = std::make_unique<StaticGrid>(static_space(), 4.0 * physics_.segment_radius_m);
  return *grid_;
}

void SimWorld::checked_static_pass() {
  ode_pairs_.clear();
  grid_pairs_.clear();
  dSpaceCollide2(reinterpret_cast<dGeomID>(snake_space()),
                 reinterpret_cast<dGeomID>(static_space()), &ode_pairs_,
                 &SimWorld::record_callback);
  grid().collide(snake_space(), &grid_pairs_, &SimWorld::record_callback);
  if (grid_pairs_ != ode_pairs_) {
    std::size_t i = 0;
    while (i < ode_pairs_.size() && i < grid_pairs_.size() && ode_pairs_[i] == grid_pairs_[i])
      ++i;
    throw RuntimeFailure("StaticGrid differs from dSpaceCollide2 at sub-step " +
                         std::to_string(checked_steps_) + ", pair " + std::to_string(i) + " (ODE " +
                         std::to_string(ode_pairs_.size()) + " pairs, grid " +
                         std::to_string(grid_pairs_.size()) + ")");
  }
  ++checked_steps_;
  checked_pairs_ += static_cast<long>(ode_pairs_.size());
  // Contacts are made after both passes: making them moves no geom, so the order is ODE's.
  for (const auto& [a, b] : ode_pairs_)
    collide_pair(a, b);
}

void SimWorld::step(double dt_s) {
  // Two spaces: the snake against itself, then against the static scene; the static geoms are
  // never tested against each other (measured faster than one space, with identical results).
  dSpaceCollide(snake_space(), this, &SimWorld::near_callback);
  switch (pass_) {
    case StaticPass::Grid:
      grid().collide(snake_space(), this, &SimWorld::near_callback);
      break;
    case StaticPass::OdeSpace:
      dSpaceCollide2(reinterpret_cast<dGeomID>(snake_space()),
                     reinterpret_cast<dGeomID>(static_space()), this, &SimWorld::near_callback);
      break;
    case StaticPass::Checked:
      checked_static_pass();
      break;
  }
  dWorldQuickStep(world(), dt_s);
  dJointGroupEmpty(contacts_.get());
}

}  // namespace snakebot
