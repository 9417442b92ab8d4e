#include "worker/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_genomes.hpp"

namespace snakebot {
namespace {

using testing::k;
using testing::op;
using testing::tree;

TEST(Controller, Eq1GivesTheTravellingWaveInTheChosenUnits) {
  const SimDef def;
  PhysicsDef p = def.physics;
  p.desired_max_rate_rad_s = 1e9;  // no slew limit: see the raw targets
  Genome g;
  g.horizontal = tree({op(Symbol::Mul), k(0.4), op(Symbol::Sin), op(Symbol::Add),
                       op(Symbol::SegmentId), op(Symbol::Time)});
  g.vertical = tree({op(Symbol::Mul), k(0.5), op(Symbol::Adf)});
  Controller c(g, p, def.units);
  EXPECT_FALSE(c.uses_lrf());
  JointTargets d;
  c.update(0.2, SegmentValues::Zero(), d);
  for (int j = 0; j < kJointCount; ++j) {
    const double h = 0.4 * std::sin(0.55 * j + 3.5 * std::acos(-1.0) * 0.2);
    EXPECT_NEAR(d.horizontal[static_cast<std::size_t>(j)], h, 1e-12);
    EXPECT_NEAR(d.vertical[static_cast<std::size_t>(j)], 0.5 * h, 1e-12);  // ADF = h
  }
}

TEST(Controller, NonFiniteOutputsAreClampedOrZero) {
  const SimDef def;
  PhysicsDef p = def.physics;
  p.desired_max_rate_rad_s = 1e9;
  Controller c(testing::constant_genome(0.0), p, def.units);
  EXPECT_EQ(c.target_of(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_EQ(c.target_of(std::numeric_limits<double>::infinity()), p.joint_limit_rad);
  EXPECT_EQ(c.target_of(-std::numeric_limits<double>::infinity()), -p.joint_limit_rad);
  EXPECT_EQ(c.target_of(7.0), p.joint_limit_rad);
  EXPECT_EQ(c.target_of(0.1), 0.1);
  // Overflow: 1e308 * 1e308 = inf -> the limit; inf - inf = NaN -> 0.
  Genome g;
  g.horizontal = tree({op(Symbol::Mul), k(1e308), k(1e308)});
  g.vertical = tree({op(Symbol::Sub), op(Symbol::Mul), k(1e308), k(1e308), op(Symbol::Mul),
                     k(1e308), k(1e308)});  // inf - inf = NaN
  Controller nan(g, p, def.units);
  JointTargets d;
  nan.update(0.0, SegmentValues::Zero(), d);
  EXPECT_EQ(d.horizontal[3], p.joint_limit_rad);
  EXPECT_EQ(d.vertical[3], 0.0);
}

TEST(Controller, DesiredAnglesAreSlewLimited) {
  const SimDef def;
  Controller c(testing::constant_genome(0.7), def.physics, def.units);
  JointTargets d;
  const double step = def.physics.desired_max_rate_rad_s * def.physics.control_step_s;
  c.update(0.0, SegmentValues::Zero(), d);
  EXPECT_NEAR(d.horizontal[0], step, 1e-12);
  c.update(0.04, SegmentValues::Zero(), d);
  EXPECT_NEAR(d.horizontal[0], 2 * step, 1e-12);
  for (int i = 0; i < 10; ++i)
    c.update(0.04 * (i + 2), SegmentValues::Zero(), d);
  EXPECT_NEAR(d.vertical[13], 0.7, 1e-12);
}

TEST(Controller, ReadsTheLrfTerminal) {
  const SimDef def;
  PhysicsDef p = def.physics;
  p.desired_max_rate_rad_s = 1e9;
  Genome g;
  g.horizontal = tree({op(Symbol::Mul), k(0.5), op(Symbol::Lrf)});
  g.vertical = tree({k(0.0)});
  Controller c(g, p, def.units);
  EXPECT_TRUE(c.uses_lrf());
  SegmentValues lrf = SegmentValues::Zero();
  lrf[6] = 0.8;
  JointTargets d;
  c.update(0.0, lrf, d);
  EXPECT_NEAR(d.horizontal[6], 0.4, 1e-12);
  EXPECT_EQ(d.horizontal[5], 0.0);
}

}  // namespace
}  // namespace snakebot
