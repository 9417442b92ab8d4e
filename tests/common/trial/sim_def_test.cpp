#include "common/trial/sim_def.hpp"
#include "support/input_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "common/base/errors.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;

using testing::input_error_of;

SimDef read_text(const std::string& text) {
  const toml::table t = parse_toml_text(text, "sim.toml");
  TableReader root(t, "sim.toml");
  return read_sim_def(root);
}

TEST(SimDef, DefaultsAreThoseOfTheMeasuredModel) {
  const SimDef d = default_sim_def();
  EXPECT_DOUBLE_EQ(d.physics.snake_length_m(), 1.04);
  EXPECT_EQ(d.physics.control_steps(), 400);
  EXPECT_NEAR(d.physics.substep_s(), 0.04 / 6, 1e-15);
  EXPECT_EQ(d.physics.motor_fudge_factor, 0.0);
  EXPECT_NEAR(d.units.time_rad_per_s, 3.5 * 3.141592653589793, 1e-12);
}

// The shipped example config lists every key, each with its default value.
TEST(SimDef, ExampleConfigListsEveryKeyWithItsDefault) {
  const std::string path = SNAKEBOT_SOURCE_DIR "/configs/sim.toml";
  const toml::table file = parse_toml_file(path);
  TableReader from_file(file, path);
  read_sim_def(from_file);
  from_file.finish();
  const toml::table none;
  TableReader from_defaults(none, "defaults");
  read_sim_def(from_defaults);
  EXPECT_EQ(from_file.effective(), from_defaults.effective());
  for (const char* table : {"physics", "scene", "controller"}) {
    ASSERT_NE(file.get_as<toml::table>(table), nullptr) << table;
    EXPECT_EQ(file.get_as<toml::table>(table)->size(),
              from_defaults.effective().get_as<toml::table>(table)->size())
        << "keys missing from [" << table << "]";
  }
}

// scene.preset gives the other scene keys their defaults; keys given still override it.
TEST(SimDef, AScenePresetSetsTheDefaultsOfTheSceneKeys) {
  EXPECT_EQ(read_text("").scene, scene_def(ScenePreset::Paper));
  const SimDef v1 = read_text("[scene]\npreset = \"easy-v1\"\n");
  EXPECT_EQ(v1.scene, scene_def(ScenePreset::EasyV1));
  EXPECT_EQ(v1.scene.exit, CorridorExit::Open);
  const SimDef mixed = read_text("[scene]\npreset = \"easy-v1\"\nexit = \"ends_trial\"\n");
  EXPECT_EQ(mixed.scene.exit, CorridorExit::EndsTrial);
  EXPECT_EQ(mixed.scene.wall_friction, 0.1);
  EXPECT_THAT(input_error_of([] { read_text("[scene]\npreset = \"easy\"\n"); }),
              HasSubstr("sim.toml:2: key \"scene.preset\" must be one of paper, easy-v1"));
  EXPECT_THAT(input_error_of([] { read_text("[scene]\nexit = \"closed\"\n"); }),
              HasSubstr("key \"scene.exit\" must be one of ends_trial, open"));
}

TEST(SimDef, ReadsOverridesAndLeavesOtherTablesAlone) {
  const SimDef s = read_text(
      "[physics]\nsubsteps_per_control = 8\n[scene]\nlid = \"closed\"\n[controller]\n"
      "segment_id_rad = 0.6\n[gp]\nanything = 1\n");
  EXPECT_EQ(s.physics.substeps_per_control, 8);
  EXPECT_EQ(s.scene.lid, CorridorLid::Closed);
  EXPECT_DOUBLE_EQ(s.units.segment_id_rad, 0.6);
  EXPECT_DOUBLE_EQ(s.physics.segment_radius_m, 0.03);
}

TEST(SimDef, BadValuesNameFileLineAndKey) {
  std::string e = input_error_of([] { read_text("[physics]\n\nservo_gain_per_s = -1\n"); });
  EXPECT_THAT(e, HasSubstr("sim.toml:3"));
  EXPECT_THAT(e, HasSubstr("physics.servo_gain_per_s"));
  e = input_error_of([] { read_text("[scene]\nwal_height_m = 1\n"); });
  EXPECT_THAT(e, HasSubstr("sim.toml:2"));
  EXPECT_THAT(e, HasSubstr("unknown key \"scene.wal_height_m\""));
  e = input_error_of([] { read_text("[scene]\nlid = \"ajar\"\n"); });
  EXPECT_THAT(e, HasSubstr("scene.lid"));
  e = input_error_of([] { read_text("[scene]\ngroup1_start_way = 0.6\ngroup1_end_way = 0.5\n"); });
  EXPECT_THAT(e, HasSubstr("group1_end_way"));
  // Walls no higher than a resting segment's centre: the snake would start escaped.
  e = input_error_of([] { read_text("[scene]\nwall_height_m = 0.03\n"); });
  EXPECT_THAT(e, HasSubstr("sim.toml:2"));
  EXPECT_THAT(e, HasSubstr("scene.wall_height_m\" must exceed physics.segment_radius_m (0.03 m)"));
  e = input_error_of(
      [] { read_text("[physics]\nsegment_radius_m = 1.0\nsegment_spacing_m = 2.0\n"); });
  EXPECT_THAT(e, HasSubstr("scene.wall_height_m"));
  e = input_error_of([] { read_text("[controller]\ntime_rad_per_s = \"fast\"\n"); });
  EXPECT_THAT(e, HasSubstr("controller.time_rad_per_s"));
}

}  // namespace
}  // namespace snakebot
