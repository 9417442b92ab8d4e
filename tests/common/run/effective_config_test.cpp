// config.toml: written and read back, and the effective configs of older snakebots completed.
#include "common/run/effective_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/base/config_reader.hpp"
#include "common/base/text_file.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

class EffectiveConfigFile : public testing::ScratchDirTest {};

TEST_F(EffectiveConfigFile, IsReadBackAsWritten) {
  const std::string config = "# effective\n[gp]\npopulation_size = 7\n";
  write_config_toml(dir_, config);
  EXPECT_EQ(read_text_file((dir_ / kConfigFile).string()), config);
  EXPECT_EQ(read_config_toml(dir_)["gp"]["population_size"].value<int>(), 7);
}

// A config.toml written before issue 21 ran on easy-v1 with the last generation's pool: read
// again it says so; a user's config, or an effective one that names them, is left alone.
TEST(EffectiveConfig, AnEffectiveConfigOfBeforeScenePresetsReadsAsEasyV1) {
  const std::string old_text = std::string(kConfigHeader) + "\n[scene]\nwall_friction = 0.1\n";
  toml::table old = parse_toml_text(old_text, "config.toml");
  complete_legacy_config(old, old_text);
  EXPECT_EQ(old["scene"]["preset"].value<std::string>(), "easy-v1");
  EXPECT_EQ(old["run"]["pool_from"].value<std::string>(), "last_generation");
  EXPECT_EQ(old["scene"]["wall_friction"].value<double>(), 0.1);
  const std::string user_text = "[scene]\nwall_friction = 0.1\n";
  toml::table user = parse_toml_text(user_text, "mine.toml");
  complete_legacy_config(user, user_text);
  EXPECT_FALSE(user["scene"]["preset"]);
  EXPECT_FALSE(user["run"]);
  const std::string new_text = std::string(kConfigHeader) +
                               "\n[run]\npool_from = 'hall_of_fame'\n[scene]\npreset = 'paper'\n";
  toml::table now = parse_toml_text(new_text, "config.toml");
  complete_legacy_config(now, new_text);
  EXPECT_EQ(now["scene"]["preset"].value<std::string>(), "paper");
  EXPECT_EQ(now["run"]["pool_from"].value<std::string>(), "hall_of_fame");
}

}  // namespace
}  // namespace snakebot
