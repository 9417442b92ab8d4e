#include "worker/trial.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "bench/bench_support.hpp"
#include "common/base/config_reader.hpp"
#include "common/genome/genome_xml.hpp"
#include "ode_fixture.hpp"
#include "test_genomes.hpp"

namespace snakebot {
namespace {

class TrialTest : public testing::OdeTest {};

SimDef short_trial(double seconds) {
  SimDef def;
  def.physics.trial_duration_s = seconds;
  return def;
}

TEST_F(TrialTest, AMotionlessGenomeScoresAboutZero) {
  TrialRunner runner(short_trial(4.0));
  const TrialResult r = runner.run(testing::constant_genome(0.0), TrialSpec{});
  EXPECT_EQ(r.status, TrialStatus::Ok) << r.message;
  EXPECT_EQ(r.control_steps, 100);
  EXPECT_LT(r.fitness, 0.1);
  EXPECT_LT(r.distance_m, 0.005);
  EXPECT_EQ(r.sensor_activations, 0);
}

const std::string kSidewinderPath = SNAKEBOT_SOURCE_DIR "/configs/genomes/sidewinder.xml";

// The shipped sidewinder senses nothing, and the benchmarks' variant with its 0 x LRF term
// follows the same trajectory bit for bit.
TEST_F(TrialTest, TheShippedSidewinderSensesNothingAndItsLrfVariantMovesTheSame) {
  const Genome g = read_genome_file(kSidewinderPath, GenomeRules{Sensing::Off, TreeLimits{}});
  EXPECT_FALSE(g.horizontal.contains(Symbol::Lrf) || g.vertical.contains(Symbol::Lrf));
  EXPECT_FALSE(g.horizontal.contains(Symbol::Adf) || g.vertical.contains(Symbol::Adf));
  EXPECT_TRUE(bench::sidewinder(true).horizontal.contains(Symbol::Lrf));
  TrialRunner runner(SimDef{});
  const TrialSpec rough{SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, 3};
  EXPECT_EQ(runner.run(bench::sidewinder(true), rough).pose_hash,
            runner.run(bench::sidewinder(false), rough).pose_hash);
}

// The shipped gait, read from configs/genomes/sidewinder.xml: fitness >= 100 on the plain for
// each of five trial seeds (full 16 s trials).
TEST_F(TrialTest, TheSidewinderScoresAtLeast100OnThePlainForFiveSeeds) {
  const Genome sidewinder = read_genome_file(kSidewinderPath);
  TrialRunner runner(SimDef{});
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const TrialResult r = runner.run(sidewinder, TrialSpec{SceneSpec{}, seed});
    EXPECT_EQ(r.status, TrialStatus::Ok) << r.message;
    EXPECT_EQ(r.control_steps, 400);
    EXPECT_GE(r.fitness, 100.0) << "trial seed " << seed;
    EXPECT_GE(r.peak_progress_m, r.progress_m);
    EXPECT_GE(r.distance_m, r.progress_m - 1e-12);
  }
}

TEST_F(TrialTest, AbsurdGainsFromTheConfigAreFlaggedUnstableNotNaN) {
  const toml::table t = parse_toml_text(
      "[physics]\nservo_gain_per_s = 1e6\nservo_max_torque_nm = 1e6\n"
      "servo_max_speed_rad_s = 1e6\nmotor_fudge_factor = 1.0\nsubsteps_per_control = 1\n"
      "solver_iterations = 2\ntrial_duration_s = 4.0\n",
      "absurd.toml");
  TableReader root(t, "absurd.toml");
  TrialRunner runner(read_sim_def(root));
  const TrialResult r = runner.run(testing::sidewinder(), TrialSpec{});
  EXPECT_EQ(r.status, TrialStatus::Unstable);
  EXPECT_EQ(r.fitness, 0.0);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(std::isfinite(r.distance_m));
  EXPECT_TRUE(std::isfinite(r.peak_progress_m));
  EXPECT_LT(r.control_steps, 100);
}

// The peak height is the highest sphere top: a motionless snake's is its resting top (2 radii),
// the sidewinder lifts segments off the floor but not far.
TEST_F(TrialTest, PeakHeightIsTheHighestSphereTop) {
  const double r = PhysicsDef{}.segment_radius_m;
  TrialRunner runner(short_trial(2.0));
  const TrialResult still = runner.run(testing::constant_genome(0.0), TrialSpec{});
  EXPECT_NEAR(still.peak_height_m, 2 * r, 2e-3);
  const TrialResult moving = runner.run(testing::sidewinder(), TrialSpec{});
  EXPECT_GT(moving.peak_height_m, 2 * r + 0.01);
  EXPECT_LT(moving.peak_height_m, 0.5);
}

// The default corridor, with no lid: the shipped sidewinder stays in (status ok) on five trial
// seeds of the rough corridor, and no segment rises above 80% of the walls.
TEST_F(TrialTest, TheSidewinderStaysInTheDefaultCorridor) {
  const SimDef def;
  ASSERT_EQ(def.scene.lid, CorridorLid::Open);
  const Genome sidewinder = read_genome_file(kSidewinderPath);
  TrialRunner runner(def);
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const TrialResult r =
        runner.run(sidewinder, TrialSpec{SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, seed});
    EXPECT_EQ(r.status, TrialStatus::Ok) << "trial seed " << seed << ": " << r.message;
    EXPECT_EQ(r.control_steps, 400);
    EXPECT_GT(r.fitness, 0.0);
    EXPECT_GE(r.peak_height_m, def.physics.segment_radius_m);
    EXPECT_LT(r.peak_height_m, 0.8 * def.scene.wall_height_m);
  }
}

// Walls lower than the gait lifts its segments: the trial ends as soon as a segment rises above
// them, as Escaped with fitness 0, whatever progress it made; the same trial with the default
// walls is ok. The plain has no walls: the same gait there is never escaped.
TEST_F(TrialTest, GettingOverLowWallsEndsTheTrialAsEscapedWithFitnessZero) {
  SimDef low;
  low.scene.wall_height_m = 0.05;
  low.scene.lid = CorridorLid::Open;
  const TrialSpec spec{SceneSpec{SceneKind::Corridor, Terrain::Smooth, 1}, 0};
  const Genome sidewinder = read_genome_file(kSidewinderPath);
  const TrialResult r = TrialRunner(low).run(sidewinder, spec);
  EXPECT_EQ(r.status, TrialStatus::Escaped) << r.message;
  EXPECT_EQ(r.fitness, 0.0);
  EXPECT_LT(r.control_steps, 400);
  EXPECT_DOUBLE_EQ(r.simulated_s, r.control_steps * low.physics.control_step_s);
  EXPECT_THAT(r.message, ::testing::HasSubstr("rose above the walls' height"));
  EXPECT_GT(r.peak_height_m, 0.05 + low.physics.segment_radius_m);
  EXPECT_EQ(TrialRunner(SimDef{}).run(sidewinder, spec).status, TrialStatus::Ok);
  EXPECT_EQ(TrialRunner(low).run(sidewinder, TrialSpec{SceneSpec{}, 0}).status, TrialStatus::Ok);
}

// With the lid option the corridor is closed at the walls' height: the gait that gets over low
// walls without it stays in.
TEST_F(TrialTest, TheClosedLidKeepsTheSnakeUnderLowWalls) {
  SimDef lidded;
  lidded.scene.wall_height_m = 0.1;
  lidded.scene.lid = CorridorLid::Closed;
  SimDef open = lidded;
  open.scene.lid = CorridorLid::Open;
  const TrialSpec spec{SceneSpec{SceneKind::Corridor, Terrain::Smooth, 1}, 0};
  const Genome sidewinder = read_genome_file(kSidewinderPath);
  EXPECT_EQ(TrialRunner(open).run(sidewinder, spec).status, TrialStatus::Escaped);
  const TrialResult r = TrialRunner(lidded).run(sidewinder, spec);
  EXPECT_EQ(r.status, TrialStatus::Ok) << r.message;
  // Soft contacts let a sphere press a few mm into the lid, not through it.
  EXPECT_LE(r.peak_height_m, 0.1 + 0.01);
}

TEST_F(TrialTest, AMalformedGenomeIsAnErrorResult) {
  TrialRunner runner(short_trial(0.4));
  Genome g = testing::sidewinder();
  g.vertical.nodes.pop_back();
  const TrialResult r = runner.run(g, TrialSpec{});
  EXPECT_EQ(r.status, TrialStatus::Error);
  EXPECT_EQ(r.fitness, 0.0);
  EXPECT_NE(r.message.find("vertical"), std::string::npos);
}

// Same (genome, scene, map seed, trial seed): bit-identical, whatever ran before in the process.
TEST_F(TrialTest, IsDeterministic) {
  TrialRunner runner(short_trial(2.0));
  const TrialSpec spec{SceneSpec{SceneKind::Corridor, Terrain::Rough, 11}, 5};
  const TrialResult first = runner.run(testing::sidewinder(), spec);
  runner.run(testing::constant_genome(0.3), TrialSpec{SceneSpec{}, 9});
  runner.run(testing::sidewinder(), TrialSpec{spec.scene, 6});
  const TrialResult again = runner.run(testing::sidewinder(), spec);
  EXPECT_EQ(first, again);
  EXPECT_EQ(first.pose_hash, again.pose_hash);
  // Another trial seed changes ODE's generator and the start: a different final pose.
  EXPECT_NE(runner.run(testing::sidewinder(), TrialSpec{spec.scene, 6}).pose_hash, first.pose_hash);
}

// The pinned final pose of the sidewinder's 2 s trial in the default (paper preset) rough
// corridor, map seed 1, trial seed 2.
constexpr std::uint64_t kPaperPoseHash = 0x2b63415668bc7014ULL;

// A fixed hash of the final poses: any change to the model, the solver settings or the build
// flags that alters trajectories shows here (update the constant deliberately, with the reason).
TEST_F(TrialTest, FinalPoseHashIsFixed) {
  const TrialSpec rough{SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, 2};
  TrialRunner runner(short_trial(2.0));
  EXPECT_EQ(runner.run(testing::sidewinder(), rough).pose_hash, kPaperPoseHash)
      << std::hex << runner.run(testing::sidewinder(), rough).pose_hash;
  // The easy-v1 preset is the corridor of every experiment before issue 21: the hash pinned then.
  SimDef v1 = short_trial(2.0);
  v1.scene = scene_def(ScenePreset::EasyV1);
  const TrialResult r = TrialRunner(v1).run(testing::sidewinder(), rough);
  EXPECT_EQ(r.pose_hash, 0x5c9733e65b5c048aULL) << std::hex << r.pose_hash;
  // The scene before the lid came off (closed lid, 25 cm walls) gives the hash pinned then: the
  // height and escape checks only watch the trajectory.
  SimDef old_scene = v1;
  old_scene.scene.wall_height_m = 0.25;
  old_scene.scene.lid = CorridorLid::Closed;
  const TrialResult before = TrialRunner(old_scene).run(testing::sidewinder(), rough);
  EXPECT_EQ(before.pose_hash, 0xb13d94454cdfe315ULL) << std::hex << before.pose_hash;
}

TEST_F(TrialTest, UncontrolledRunHoldsTheStretchedPose) {
  TrialRunner runner(short_trial(1.0));
  const TrialResult r = runner.run_uncontrolled(TrialSpec{});
  EXPECT_EQ(r.status, TrialStatus::Ok);
  EXPECT_LT(r.distance_m, 0.005);
}

}  // namespace
}  // namespace snakebot
