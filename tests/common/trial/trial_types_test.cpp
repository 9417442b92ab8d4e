#include "common/trial/trial_types.hpp"

#include <gtest/gtest.h>

namespace snakebot {
namespace {

TEST(TrialTypes, NamesRoundTrip) {
  for (SceneKind k : {SceneKind::Plain, SceneKind::Corridor})
    EXPECT_EQ(scene_kind_from_name(name(k)), k);
  for (Terrain t : {Terrain::Smooth, Terrain::Rough})
    EXPECT_EQ(terrain_from_name(name(t)), t);
  for (TrialStatus s :
       {TrialStatus::Ok, TrialStatus::Unstable, TrialStatus::Error, TrialStatus::Escaped})
    EXPECT_EQ(trial_status_from_name(name(s)), s);
  EXPECT_EQ(name(TrialStatus::Escaped), "escaped");
  EXPECT_EQ(name(SceneKind::Corridor), "corridor");
  EXPECT_EQ(name(TrialStatus::Unstable), "unstable");
  EXPECT_FALSE(scene_kind_from_name("maze").has_value());
  EXPECT_FALSE(terrain_from_name("Rough").has_value());
  EXPECT_FALSE(trial_status_from_name("").has_value());
}

}  // namespace
}  // namespace snakebot
