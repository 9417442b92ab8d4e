#include "common/trial/trial_spec.hpp"

#include <gtest/gtest.h>

namespace snakebot {
namespace {

TEST(TrialSpec, NamesRoundTrip) {
  for (SceneKind k : {SceneKind::Plain, SceneKind::Corridor})
    EXPECT_EQ(scene_kind_from_name(name(k)), k);
  for (Terrain t : {Terrain::Smooth, Terrain::Rough})
    EXPECT_EQ(terrain_from_name(name(t)), t);
  EXPECT_EQ(name(SceneKind::Corridor), "corridor");
  EXPECT_FALSE(scene_kind_from_name("maze").has_value());
  EXPECT_FALSE(terrain_from_name("Rough").has_value());
}

TEST(TrialSpec, SceneTextNamesTheTerrainOnlyInTheCorridor) {
  EXPECT_EQ(scene_text(SceneSpec{SceneKind::Plain, Terrain::Rough, 7}), "on the plain");
  EXPECT_EQ(scene_text(SceneSpec{SceneKind::Corridor, Terrain::Rough, 7}),
            "in the corridor (rough terrain, map seed 7)");
}

}  // namespace
}  // namespace snakebot
