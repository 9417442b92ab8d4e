// worker/world.cpp: the ODE world of one trial. It owns its handles and sets the world from the
// physics; a contact's friction is the smaller of its two surfaces'; neighbouring segments never
// collide; every static pass moves the bodies identically.
#include "worker/world.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <type_traits>
#include <vector>

#include "ode_fixture.hpp"

namespace snakebot {
namespace {

class WorldTest : public testing::OdeTest {};

static_assert(!std::is_copy_constructible_v<SimWorld> && !std::is_copy_assignable_v<SimWorld>,
              "a SimWorld owns its ODE handles: a copy would destroy them twice");

TEST_F(WorldTest, OwnsAWorldAndTwoTopLevelSimpleSpacesThatDestroyTheirGeoms) {
  PhysicsDef physics;
  physics.gravity_m_s2 = 7.5;
  physics.solver_iterations = 13;
  SimWorld w(physics);
  ASSERT_NE(w.world(), nullptr);
  ASSERT_NE(w.snake_space(), nullptr);
  ASSERT_NE(w.static_space(), nullptr);
  EXPECT_NE(w.snake_space(), w.static_space());
  for (const dSpaceID s : {w.snake_space(), w.static_space()}) {
    EXPECT_EQ(dSpaceGetClass(s), dSimpleSpaceClass);
    EXPECT_EQ(dGeomGetSpace(reinterpret_cast<dGeomID>(s)), nullptr);  // not nested
    // The space destroys the geoms left in it: a trial need not destroy its own.
    EXPECT_EQ(dSpaceGetCleanup(s), 1);
  }
  dVector3 gravity;
  dWorldGetGravity(w.world(), gravity);
  EXPECT_EQ(gravity[0], 0);
  EXPECT_EQ(gravity[1], 0);
  EXPECT_EQ(gravity[2], -7.5);
  EXPECT_EQ(dWorldGetERP(w.world()), physics.world_erp);
  EXPECT_EQ(dWorldGetCFM(w.world()), physics.world_cfm);
  EXPECT_EQ(dWorldGetQuickStepNumIterations(w.world()), 13);
  EXPECT_EQ(dWorldGetContactSurfaceLayer(w.world()), physics.contact_surface_layer_m);
}

// Many worlds, each with bodies and geoms left in it, built and destroyed: no ODE message (the
// fixture fails on any) and, under the sanitizer build, no leak.
TEST_F(WorldTest, DestroysEverythingItHolds) {
  for (int i = 0; i < 50; ++i) {
    SimWorld w(PhysicsDef{});
    for (int k = 0; k < 5; ++k) {
      const dBodyID b = dBodyCreate(w.world());
      const dGeomID g = dCreateSphere(w.snake_space(), 0.02);
      dGeomSetBody(g, b);
      dGeomSetData(g, w.add_tag(GeomTag{SurfaceKind::Segment, 2 * k, 1.0}));
      dBodySetPosition(b, 0.1 * k, 0, 0.02);
    }
    dGeomSetData(dCreatePlane(w.static_space(), 0, 0, 1, 0),
                 w.add_tag(GeomTag{SurfaceKind::Floor, 0, 1.0}));
    w.step(PhysicsDef{}.substep_s());
  }
}

TEST_F(WorldTest, TagsKeepTheirAddresses) {
  SimWorld w(PhysicsDef{});
  GeomTag* first = w.add_tag(GeomTag{SurfaceKind::Wall, 7, 0.25});
  std::vector<GeomTag*> tags;
  for (int i = 0; i < 5000; ++i)
    tags.push_back(w.add_tag(GeomTag{SurfaceKind::Rough, i, 0.5}));
  EXPECT_EQ(first->kind, SurfaceKind::Wall);
  EXPECT_EQ(first->index, 7);
  EXPECT_EQ(first->friction, 0.25);
  for (int i = 0; i < 5000; ++i)
    ASSERT_EQ(tags[static_cast<std::size_t>(i)]->index, i);
}

// A box (as a segment) sliding along the floor at 1 m/s for 0.2 s, with the friction
// coefficients of its surface and the floor's; its final position and velocity.
struct Slide {
  dVector3 position;
  dVector3 velocity;
};

Slide slide(double segment_friction, double floor_friction, StaticPass pass = StaticPass::Grid) {
  const PhysicsDef physics;
  // QuickStep draws on ODE's global generator: each slide starts it afresh, as a trial does.
  dRandSetSeed(0);
  SimWorld w(physics, pass);
  const double side = 0.05;
  const dBodyID body = dBodyCreate(w.world());
  dMass m;
  dMassSetBoxTotal(&m, 0.1, side, side, side);
  dBodySetMass(body, &m);
  dBodySetPosition(body, 0, 0, side / 2);
  dBodySetLinearVel(body, 1.0, 0, 0);
  const dGeomID box = dCreateBox(w.snake_space(), side, side, side);
  dGeomSetBody(box, body);
  dGeomSetData(box, w.add_tag(GeomTag{SurfaceKind::Segment, 0, segment_friction}));
  dGeomSetData(dCreatePlane(w.static_space(), 0, 0, 1, 0),
               w.add_tag(GeomTag{SurfaceKind::Floor, 0, floor_friction}));
  for (int i = 0; i < 30; ++i)
    w.step(physics.substep_s());
  Slide s;
  std::memcpy(s.position, dBodyGetPosition(body), sizeof s.position);
  std::memcpy(s.velocity, dBodyGetLinearVel(body), sizeof s.velocity);
  return s;
}

bool same_bits(const Slide& a, const Slide& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST_F(WorldTest, AContactsFrictionIsTheSmallerOfItsTwoSurfaces) {
  const Slide low = slide(0.2, 0.2);
  EXPECT_TRUE(same_bits(slide(0.2, 0.9), low));
  EXPECT_TRUE(same_bits(slide(0.9, 0.2), low));
  const Slide high = slide(0.4, 0.4);
  EXPECT_FALSE(same_bits(high, low));
  // Sliding friction decelerates by mu g: after 0.2 s at mu = 0.2 about 1 - 0.2 x 9.81 x 0.2 m/s.
  const double t = 30 * PhysicsDef{}.substep_s();
  EXPECT_NEAR(low.velocity[0], 1.0 - 0.2 * 9.81 * t, 0.05);
  EXPECT_NEAR(high.velocity[0], 1.0 - 0.4 * 9.81 * t, 0.05);
}

// Every static pass gives the same contacts in the same order: the same bits.
TEST_F(WorldTest, EveryStaticPassMovesTheBodiesIdentically) {
  const Slide grid = slide(0.5, 0.7, StaticPass::Grid);
  EXPECT_TRUE(same_bits(slide(0.5, 0.7, StaticPass::OdeSpace), grid));
  EXPECT_TRUE(same_bits(slide(0.5, 0.7, StaticPass::Checked), grid));
}

TEST_F(WorldTest, TheCheckedPassCountsItsStepsAndPairs) {
  SimWorld w(PhysicsDef{}, StaticPass::Checked);
  const dBodyID body = dBodyCreate(w.world());
  const dGeomID sphere = dCreateSphere(w.snake_space(), 0.02);
  dGeomSetBody(sphere, body);
  dGeomSetData(sphere, w.add_tag(GeomTag{SurfaceKind::Segment, 0, 1.0}));
  dBodySetPosition(body, 0, 0, 0.02);
  dGeomSetData(dCreatePlane(w.static_space(), 0, 0, 1, 0),
               w.add_tag(GeomTag{SurfaceKind::Floor, 0, 1.0}));
  EXPECT_EQ(w.checked_steps(), 0);
  for (int i = 0; i < 4; ++i)
    w.step(PhysicsDef{}.substep_s());
  EXPECT_EQ(w.checked_steps(), 4);
  EXPECT_EQ(w.checked_pairs(), 4);  // the sphere and the floor, once a step
}

// Two overlapping spheres side by side, falling freely: whether the world pushes them apart.
double separation_speed(int index_a, int index_b) {
  SimWorld w(PhysicsDef{});
  dBodyID bodies[2];
  const int indices[2] = {index_a, index_b};
  for (int i = 0; i < 2; ++i) {
    bodies[i] = dBodyCreate(w.world());
    const dGeomID g = dCreateSphere(w.snake_space(), 0.02);
    dGeomSetBody(g, bodies[i]);
    dGeomSetData(g, w.add_tag(GeomTag{SurfaceKind::Segment, indices[i], 1.0}));
    dBodySetPosition(bodies[i], 0.03 * i, 0, 1.0);
  }
  for (int i = 0; i < 3; ++i)
    w.step(PhysicsDef{}.substep_s());
  return dBodyGetLinearVel(bodies[1])[0] - dBodyGetLinearVel(bodies[0])[0];
}

TEST_F(WorldTest, NeighbouringSegmentsNeverCollideOthersDo) {
  EXPECT_EQ(separation_speed(3, 4), 0);
  EXPECT_EQ(separation_speed(4, 3), 0);
  EXPECT_EQ(separation_speed(5, 5), 0);
  EXPECT_GT(separation_speed(3, 5), 0.01);
  EXPECT_GT(separation_speed(0, 14), 0.01);
}

}  // namespace
}  // namespace snakebot
