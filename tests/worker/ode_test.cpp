#include <gtest/gtest.h>

#include "worker/ode_handles.hpp"

namespace snakebot {
namespace {

TEST(Ode, IsDoublePrecision) {
  EXPECT_NE(ode_configuration().find("ODE_double_precision"), std::string::npos);
}

TEST(Ode, WorldStepsAFallingSphere) {
  ensure_ode_initialised();
  WorldPtr world(dWorldCreate());
  dWorldSetGravity(world.get(), 0, 0, -9.81);
  dBodyID body = dBodyCreate(world.get());
  dMass m;
  dMassSetSphereTotal(&m, 0.15, 0.03);
  dBodySetMass(body, &m);
  dBodySetPosition(body, 0, 0, 1);
  // 200 steps of 5 ms: free fall for 1 s gives z = 1 - g/2 (to the integrator's first order).
  for (int i = 0; i < 200; ++i)
    dWorldQuickStep(world.get(), 0.005);
  const dReal* p = dBodyGetPosition(body);
  EXPECT_NEAR(p[2], 1.0 - 0.5 * 9.81, 0.03);
  EXPECT_NEAR(dBodyGetLinearVel(body)[2], -9.81, 1e-9);
}

}  // namespace
}  // namespace snakebot
