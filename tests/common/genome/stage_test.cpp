#include "common/genome/stage.hpp"

#include <gtest/gtest.h>

namespace snakebot {
namespace {

TEST(Stage, NumbersRoundTripAndOthersAreRefused) {
  for (const Stage s : {Stage::Locomotion, Stage::Sensing})
    EXPECT_EQ(stage_from_number(stage_number(s)), s);
  EXPECT_EQ(stage_number(Stage::Locomotion), 1u);
  EXPECT_EQ(stage_number(Stage::Sensing), 2u);
  EXPECT_FALSE(stage_from_number(0).has_value());
  EXPECT_FALSE(stage_from_number(3).has_value());
}

TEST(Stage, OnlyTheSecondStageSenses) {
  EXPECT_EQ(stage_sensing(Stage::Locomotion), Sensing::Off);
  EXPECT_EQ(stage_sensing(Stage::Sensing), Sensing::On);
}

}  // namespace
}  // namespace snakebot
