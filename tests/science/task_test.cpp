// The paper's task as properties of the default corridor (docs/manual.md "Scenes", docs/results.md
// "Calibration: the paper's task"): 120 is "the fitness required to clear the whole corridor", so
// a corridor trial ends at the exit and never scores more; and the corridor is the hard part,
// where a fast sensorless gait that runs straight is stopped by the tall boxes.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/genome/genome_xml.hpp"
#include "worker/trial.hpp"

namespace snakebot {
namespace {

const std::string kSidewinder = SNAKEBOT_SOURCE_DIR "/configs/genomes/sidewinder.xml";

TrialSpec corridor(Terrain terrain, std::uint64_t seed) {
  return TrialSpec{SceneSpec{SceneKind::Corridor, terrain, seed + 1}, seed};
}

// In a corridor 5 lengths wide and 2 long, without tall boxes, the sidewinder runs out of the
// exit (in the default one its ends drag on the walls): with the default exit rule the trial ends
// there at 120, the time recorded; with exit "open" it goes on past 120.
TEST(Task, ACorridorTrialEndsAtTheExitWithFitness120) {
  const Genome sidewinder = read_genome_file(kSidewinder);
  SimDef def;
  def.scene.tall_boxes_per_group = 0;
  def.scene.corridor_width_lengths = 5;
  def.scene.corridor_length_lengths = 2;
  const TrialResult ends = TrialRunner(def).run(sidewinder, corridor(Terrain::Smooth, 0));
  ASSERT_EQ(ends.status, TrialStatus::Ok) << ends.message;
  ASSERT_TRUE(ends.exit_time_s.has_value());
  EXPECT_EQ(ends.fitness, 120.0);
  EXPECT_EQ(ends.simulated_s, *ends.exit_time_s);
  EXPECT_LT(*ends.exit_time_s, def.physics.trial_duration_s);
  EXPECT_LT(ends.control_steps, def.physics.control_steps());

  def.scene.exit = CorridorExit::Open;
  const TrialResult open = TrialRunner(def).run(sidewinder, corridor(Terrain::Smooth, 0));
  EXPECT_FALSE(open.exit_time_s.has_value());
  EXPECT_EQ(open.control_steps, def.physics.control_steps());
  EXPECT_GT(open.fitness, 120.0);
  // The same trial up to the exit: the open one is at least as far when the other stopped.
  EXPECT_GE(open.peak_progress_m, ends.progress_m);
}

// The shipped sidewinder (fast, straight) over trial seeds 0..9: less in the rough corridor than
// on the plain, and no corridor trial above 120.
TEST(Task, TheSidewinderScoresLessInTheRoughCorridorThanOnThePlain) {
  const Genome sidewinder = read_genome_file(kSidewinder);
  TrialRunner runner{SimDef{}};
  double plain = 0, rough = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    plain += runner.run(sidewinder, TrialSpec{SceneSpec{}, seed}).fitness / 10;
    const TrialResult r = runner.run(sidewinder, corridor(Terrain::Rough, seed));
    EXPECT_LE(r.fitness, 120.0) << "trial seed " << seed;
    rough += r.fitness / 10;
  }
  std::printf("sidewinder, trial seeds 0..9: plain %.1f, rough corridor %.1f\n", plain, rough);
  EXPECT_LT(rough, plain);
}

// The easy-v1 preset is the corridor of every experiment before issue 21, exit open included.
TEST(Task, TheEasyV1PresetIsTheEarlierCorridor) {
  const SceneDef v1 = scene_def(ScenePreset::EasyV1);
  EXPECT_EQ(v1.preset, ScenePreset::EasyV1);
  EXPECT_EQ(v1.exit, CorridorExit::Open);
  EXPECT_EQ(v1.wall_friction, 0.1);
  EXPECT_EQ(v1.rough_box_count, 90);
  EXPECT_EQ(v1.rough_size_min_m, 0.02);
  EXPECT_EQ(v1.rough_size_max_m, 0.06);
  EXPECT_EQ(v1.rough_height_min_m, 0.005);
  EXPECT_EQ(v1.rough_height_max_m, 0.02);
  EXPECT_EQ(scene_def(ScenePreset::Paper), SceneDef{});
}

}  // namespace
}  // namespace snakebot
