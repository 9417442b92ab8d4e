#include "common/trial/evolution_trials.hpp"

#include <gtest/gtest.h>

#include <set>

#include "common/base/random.hpp"

namespace snakebot {
namespace {

TrialPolicy policy(TrialSeedPolicy seeds, MapPolicy map, int trials = 3) {
  return TrialPolicy{seeds, map, 17, trials};
}

TEST(EvolutionTrials, PolicyNamesRoundTrip) {
  for (TrialSeedPolicy p : {TrialSeedPolicy::Stage, TrialSeedPolicy::Generation})
    EXPECT_EQ(trial_seed_policy_from_name(name(p)), p);
  for (MapPolicy p : {MapPolicy::Fixed, MapPolicy::Run, MapPolicy::Generation})
    EXPECT_EQ(map_policy_from_name(name(p)), p);
  EXPECT_FALSE(trial_seed_policy_from_name("run").has_value());
  EXPECT_FALSE(map_policy_from_name("stage").has_value());
}

// "stage" + "fixed" are the trials of the code before the policies: the pinned results of runs
// made with it stay valid.
TEST(EvolutionTrials, StageSeedsAreThoseOfEveryEarlierRun) {
  const TrialPolicy p = policy(TrialSeedPolicy::Stage, MapPolicy::Fixed);
  for (std::uint32_t generation : {0u, 1u, 9u}) {
    const GenerationTrials plain =
        generation_trials(5, p, Stage::Locomotion, generation, Terrain::Rough);
    EXPECT_EQ(plain.scene, (SceneSpec{SceneKind::Plain, Terrain::Smooth, 17}));
    const GenerationTrials rough =
        generation_trials(5, p, Stage::Sensing, generation, Terrain::Rough);
    EXPECT_EQ(rough.scene, (SceneSpec{SceneKind::Corridor, Terrain::Rough, 17}));
    ASSERT_EQ(rough.trial_seeds.size(), 3u);
    for (std::uint64_t k = 0; k < 3; ++k) {
      EXPECT_EQ(plain.trial_seeds[k], derive_seed(5, 1, 0, k, StreamPurpose::TrialSeeds));
      EXPECT_EQ(rough.trial_seeds[k], derive_seed(5, 2, 1, k, StreamPurpose::TrialSeeds));
    }
  }
  // One pinned value, so that a change of the derivation shows.
  EXPECT_EQ(generation_trials(7, p, Stage::Sensing, 0, Terrain::Smooth).trial_seeds[0],
            3154385575560476530ULL);
}

TEST(EvolutionTrials, GenerationSeedsAreFreshEveryGenerationAndSharedWithinIt) {
  const TrialPolicy p = policy(TrialSeedPolicy::Generation, MapPolicy::Fixed);
  std::set<std::uint64_t> seen;
  for (Stage stage : {Stage::Locomotion, Stage::Sensing})
    for (std::uint32_t generation = 0; generation < 20; ++generation) {
      const GenerationTrials t = generation_trials(5, p, stage, generation, Terrain::Smooth);
      EXPECT_EQ(generation_trials(5, p, stage, generation, Terrain::Smooth).trial_seeds,
                t.trial_seeds);
      for (std::uint64_t s : t.trial_seeds)
        EXPECT_TRUE(seen.insert(s).second)
            << "stage " << stage_number(stage) << " generation " << generation;
    }
  EXPECT_NE(generation_trials(5, p, Stage::Sensing, 3, Terrain::Rough).trial_seeds,
            generation_trials(6, p, Stage::Sensing, 3, Terrain::Rough).trial_seeds);
}

TEST(EvolutionTrials, MapPolicies) {
  const auto map = [](MapPolicy m, std::uint64_t run, std::uint32_t generation,
                      Terrain terrain = Terrain::Rough, Stage stage = Stage::Sensing) {
    return generation_trials(run, policy(TrialSeedPolicy::Stage, m), stage, generation, terrain)
        .scene.map_seed;
  };
  EXPECT_EQ(map(MapPolicy::Fixed, 5, 0), 17u);
  EXPECT_EQ(map(MapPolicy::Fixed, 6, 9), 17u);
  // One map per run: the same in every generation, another in another run.
  EXPECT_EQ(map(MapPolicy::Run, 5, 0), map(MapPolicy::Run, 5, 9));
  EXPECT_NE(map(MapPolicy::Run, 5, 0), map(MapPolicy::Run, 6, 0));
  EXPECT_NE(map(MapPolicy::Run, 5, 0), 17u);
  // A map per generation.
  std::set<std::uint64_t> maps;
  for (std::uint32_t g = 0; g < 20; ++g)
    maps.insert(map(MapPolicy::Generation, 5, g));
  EXPECT_EQ(maps.size(), 20u);
  // Derived maps fit fitness.map_seed's range.
  for (std::uint64_t m : maps)
    EXPECT_LE(m, static_cast<std::uint64_t>(INT64_MAX));
  // Without rough boxes there is no map to draw: the plain and the smooth corridor keep
  // fitness.map_seed, so their results stay reusable across generations.
  for (MapPolicy m : {MapPolicy::Run, MapPolicy::Generation}) {
    EXPECT_EQ(map(m, 5, 3, Terrain::Smooth), 17u);
    EXPECT_EQ(map(m, 5, 3, Terrain::Rough, Stage::Locomotion), 17u);
  }
}

}  // namespace
}  // namespace snakebot
