#include "worker/static_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/base/errors.hpp"
#include "ode_fixture.hpp"
#include "test_genomes.hpp"
#include "worker/body.hpp"
#include "worker/scene.hpp"
#include "worker/trial.hpp"
#include "worker/world.hpp"

namespace snakebot {
namespace {

using Pairs = std::vector<std::pair<dGeomID, dGeomID>>;

void record(void* data, dGeomID a, dGeomID b) {
  static_cast<Pairs*>(data)->emplace_back(a, b);
}

// The near-callback calls of ODE's own dSpaceCollide2(moving, statics), in order.
Pairs ode_pairs(dSpaceID moving, dSpaceID statics) {
  Pairs p;
  dSpaceCollide2(reinterpret_cast<dGeomID>(moving), reinterpret_cast<dGeomID>(statics), &p,
                 &record);
  return p;
}

Pairs grid_pairs(StaticGrid& grid, dSpaceID moving) {
  Pairs p;
  grid.collide(moving, &p, &record);
  return p;
}

class StaticGridTest : public testing::OdeTest {
 protected:
  static SimDef trial_def(double seconds) {
    SimDef d;
    d.physics.trial_duration_s = seconds;
    return d;
  }
  // A genome that curls and rolls the snake about: many contacts with walls and boxes.
  static Genome tumbler() {
    using namespace testing;
    Genome g;
    g.vertical =
        tree({op(Symbol::Mul), k(1.2), op(Symbol::Sin), op(Symbol::Mul), k(3.0), op(Symbol::Time)});
    g.horizontal = tree({op(Symbol::Mul), k(0.9), op(Symbol::Cos), op(Symbol::Add),
                         op(Symbol::SegmentId), op(Symbol::Time)});
    return g;
  }
};

// The trial under StaticPass::Checked compares the grid's pair sequence with ODE's at every
// sub-step (an Error result if they ever differ); grid and ODE runs must then end identically.
TEST_F(StaticGridTest, RealTrialsGiveOdesPairsAndOdesTrajectories) {
  struct Scene {
    SceneSpec spec;
    int rough_boxes;
    CorridorLid lid;
  };
  const Scene scenes[] = {
      {SceneSpec{SceneKind::Plain, Terrain::Smooth, 0}, 90, CorridorLid::Open},
      {SceneSpec{SceneKind::Corridor, Terrain::Smooth, 0}, 90, CorridorLid::Open},
      {SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, 90, CorridorLid::Open},
      {SceneSpec{SceneKind::Corridor, Terrain::Rough, 7}, 300, CorridorLid::Open},
      {SceneSpec{SceneKind::Corridor, Terrain::Rough, 3}, 90, CorridorLid::Closed},
  };
  const Genome genomes[] = {testing::sidewinder(), tumbler(), testing::constant_genome(0.4)};
  for (const Scene& s : scenes) {
    SimDef def = trial_def(6.0);
    def.scene.rough_box_count = s.rough_boxes;
    def.scene.lid = s.lid;
    if (s.lid == CorridorLid::Closed) def.scene.wall_height_m = 0.12;
    for (const Genome& g : genomes) {
      for (std::uint64_t seed : {0u, 5u}) {
        const TrialSpec spec{s.spec, seed};
        const TrialResult checked = TrialRunner(def, StaticPass::Checked).run(g, spec);
        const TrialResult ode = TrialRunner(def, StaticPass::OdeSpace).run(g, spec);
        const TrialResult grid = TrialRunner(def, StaticPass::Grid).run(g, spec);
        SCOPED_TRACE(::testing::Message() << "scene " << static_cast<int>(s.spec.kind)
                                          << " terrain " << static_cast<int>(s.spec.terrain)
                                          << " boxes " << s.rough_boxes << " seed " << seed);
        EXPECT_NE(checked.status, TrialStatus::Error) << checked.message;
        EXPECT_GT(ode.control_steps, 0);
        EXPECT_EQ(grid, ode);
        EXPECT_EQ(grid.pose_hash, ode.pose_hash);
        EXPECT_EQ(checked.pose_hash, ode.pose_hash);
      }
    }
  }
}

// A snake on 300 yawed rough boxes, sub-step after sub-step: the same pairs in the same order,
// and many of them with rough boxes (so the comparison is not vacuous).
TEST_F(StaticGridTest, ASnakeOnRoughTerrainMeetsBoxesInOdesOrder) {
  SimDef def;
  def.scene.rough_box_count = 300;
  SimWorld world(def.physics, StaticPass::Checked);
  const SceneLayout layout =
      make_scene_layout(def, SceneSpec{SceneKind::Corridor, Terrain::Rough, 4});
  build_scene(world, def.scene, layout);
  SnakeBody body(world, def.physics, stretched_pose(def.physics, 3.0));
  StaticGrid grid(world.static_space(), 0.12);
  EXPECT_GT(grid.cells_x(), 10);
  long rough_pairs = 0, total = 0;
  const int steps = 600;
  for (int i = 0; i < steps; ++i) {
    JointTargets t;
    for (int j = 0; j < kJointCount; ++j) {
      t.vertical[static_cast<std::size_t>(j)] = 0.8 * std::sin(0.05 * i + j);
      t.horizontal[static_cast<std::size_t>(j)] = 0.5 * std::sin(0.05 * i + j - 2.0);
    }
    body.drive_servos(t);
    // The pairs of the coming sub-step: the one SimWorld::step also compares.
    const Pairs want = ode_pairs(world.snake_space(), world.static_space());
    ASSERT_EQ(grid_pairs(grid, world.snake_space()), want) << "before sub-step " << i;
    world.step(def.physics.substep_s());
    total += static_cast<long>(want.size());
    for (const auto& [a, b] : want) {
      EXPECT_EQ(static_cast<const GeomTag*>(dGeomGetData(a))->kind, SurfaceKind::Segment);
      if (static_cast<const GeomTag*>(dGeomGetData(b))->kind == SurfaceKind::Rough) ++rough_pairs;
    }
  }
  EXPECT_EQ(world.checked_steps(), steps);
  EXPECT_EQ(world.checked_pairs(), total);
  EXPECT_GT(rough_pairs, steps);
}

// Everything ODE's collideAABBs looks at, drawn at random: planes of every orientation (infinite
// and half-space bounds), yawed and tilted boxes, a disabled and a zero-sized box, category and
// collide bits, disabled and bodiless spheres, NaN and huge positions, geoms sharing a body, and
// both of dSpaceCollide2's loop orders (fewer static geoms than spheres, and more).
TEST_F(StaticGridTest, MatchesOdeOnRandomSpacesWithEveryCornerCase) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  WorldPtr world(dWorldCreate());
  long pairs = 0, nan_rounds = 0;
  for (int statics_count : {6, 15, 40, 200}) {
    for (int round = 0; round < 25; ++round) {
      SpacePtr statics(dSimpleSpaceCreate(nullptr));
      SpacePtr moving(dSimpleSpaceCreate(nullptr));
      dCreatePlane(statics.get(), 0, 0, 1, 0);
      dCreatePlane(statics.get(), 0, 0, -1, -0.3);
      dCreatePlane(statics.get(), 1, 0, 0, -0.5);
      dCreatePlane(statics.get(), 0.6, 0, 0.8, -2.0);
      for (int i = 4; i < statics_count; ++i) {
        const double sx = 0.01 + 0.5 * u(rng) * u(rng);
        dGeomID b = dCreateBox(statics.get(), i % 17 == 5 ? 0.0 : sx, 0.01 + 0.3 * u(rng),
                               0.01 + 0.1 * u(rng));
        dGeomSetPosition(b, 4.0 * u(rng) - 0.5, 2.0 * u(rng) - 1.0, 0.1 * u(rng));
        dMatrix3 r;
        if (i % 3 == 0) {
          dRFromAxisAndAngle(r, 0, 0, 1, u(rng) * std::numbers::pi);
          dGeomSetRotation(b, r);
        } else if (i % 7 == 0) {
          dRFromAxisAndAngle(r, u(rng), u(rng), 1, u(rng));
          dGeomSetRotation(b, r);
        }
        if (i % 11 == 0) dGeomDisable(b);
        if (i % 13 == 0) dGeomSetCollideBits(b, 0);
        if (i % 19 == 0) dGeomSetCategoryBits(b, 0);
      }
      dBodyID shared = dBodyCreate(world.get());
      for (int i = 0; i < 15; ++i) {
        dGeomID s = dCreateSphere(moving.get(), i == 9 ? 0.0 : 0.03 + 0.2 * u(rng) * u(rng));
        if (i == 2 || i == 3) {
          dGeomSetBody(s, shared);
        } else {
          dGeomSetPosition(s, 4.4 * u(rng) - 0.7, 2.4 * u(rng) - 1.2, 0.4 * u(rng) - 0.05);
        }
        if (i == 4) dGeomDisable(s);
        if (i == 5) dGeomSetCategoryBits(s, 0);
        if (i == 6) dGeomSetCollideBits(s, 0);
        if (i == 7 && round % 5 == 0)
          dGeomSetPosition(s, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.05);
        if (i == 8 && round % 5 == 1) dGeomSetPosition(s, 1e300, -1e300, 0.05);
      }
      dBodySetPosition(shared, 4.0 * u(rng) - 0.5, 2.0 * u(rng) - 1.0, 0.03);
      // A space's geoms' bounding boxes are up to date after dSpaceCollide, as in SimWorld::step.
      dSpaceCollide(moving.get(), nullptr, [](void*, dGeomID, dGeomID) {});
      StaticGrid grid(statics.get(), 0.1 + 0.3 * u(rng));
      SCOPED_TRACE(::testing::Message() << statics_count << " static geoms, round " << round);
      const Pairs want = ode_pairs(moving.get(), statics.get());
      EXPECT_EQ(grid_pairs(grid, moving.get()), want);
      pairs += static_cast<long>(want.size());
      if (round % 5 == 0) ++nan_rounds;
      // The same geoms again after ODE's pass (its clean flags set): no difference either.
      EXPECT_EQ(grid_pairs(grid, moving.get()), want);
      dBodyDestroy(shared);
    }
  }
  // Not vacuous: hundreds of pairs (a NaN sphere alone pairs with every geom ODE tests).
  EXPECT_GT(pairs, 1000);
  EXPECT_EQ(nan_rounds, 20);
}

// Adding a static geom after stepping rebuilds the grid: its pairs appear, in ODE's order.
TEST_F(StaticGridTest, AStaticGeomAddedAfterAStepIsSeen) {
  SimDef def;
  SimWorld world(def.physics, StaticPass::Checked);
  build_scene(world, def.scene,
              make_scene_layout(def, SceneSpec{SceneKind::Corridor, Terrain::Smooth, 0}));
  SnakeBody body(world, def.physics, stretched_pose(def.physics, 1.0));
  world.step(def.physics.substep_s());
  const long first = world.checked_pairs();
  for (int i = 0; i < 20; ++i) {
    dGeomID b = dCreateBox(world.static_space(), 0.05, 0.05, 0.01);
    dGeomSetPosition(b, 1.0, -0.45 + 0.05 * i, 0.005);
    dGeomSetData(b, world.add_tag({SurfaceKind::Rough, 100 + i, 1.0}));
  }
  world.step(def.physics.substep_s());
  // Every sphere rests on a new box or two.
  EXPECT_GE(world.checked_pairs() - first, first + 15);
  EXPECT_EQ(world.checked_steps(), 2);
  const Pairs p = ode_pairs(world.snake_space(), world.static_space());
  long rough = 0;
  for (const auto& [a, b] : p)
    if (static_cast<const GeomTag*>(dGeomGetData(b))->kind == SurfaceKind::Rough) ++rough;
  EXPECT_GT(rough, 5);
}

TEST_F(StaticGridTest, AHugeSceneGetsCoarserCellsNotAHugeTable) {
  SpacePtr statics(dSimpleSpaceCreate(nullptr));
  dCreateBox(statics.get(), 1, 1, 1);
  dGeomID far = dCreateBox(statics.get(), 1, 1, 1);
  dGeomSetPosition(far, 1e5, 3e4, 0);
  const StaticGrid grid(statics.get(), 0.1);
  EXPECT_EQ(grid.cells_x(), 1024);
  EXPECT_LE(grid.cells_y(), 1024);
  EXPECT_EQ(grid.size(), 2);
}

TEST_F(StaticGridTest, PlanesAloneNeedNoCells) {
  SpacePtr statics(dSimpleSpaceCreate(nullptr));
  dCreatePlane(statics.get(), 0, 0, 1, 0);
  const StaticGrid grid(statics.get(), 0.1);
  EXPECT_EQ(grid.cells_x(), 0);
  EXPECT_EQ(grid.size(), 1);
}

TEST_F(StaticGridTest, RefusesANestedSpaceOrAnotherSpaceKind) {
  SpacePtr statics(dSimpleSpaceCreate(nullptr));
  dSimpleSpaceCreate(statics.get());
  EXPECT_THROW(StaticGrid(statics.get(), 0.1), RuntimeFailure);
  SpacePtr hash(dHashSpaceCreate(nullptr));
  EXPECT_THROW(StaticGrid(hash.get(), 0.1), RuntimeFailure);
  SpacePtr plain(dSimpleSpaceCreate(nullptr));
  EXPECT_THROW(StaticGrid(plain.get(), 0.0), RuntimeFailure);
}

}  // namespace
}  // namespace snakebot
