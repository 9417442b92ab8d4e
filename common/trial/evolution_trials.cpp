#include "common/trial/evolution_trials.hpp"

#include "common/base/random.hpp"

namespace snakebot {

namespace {
std::uint64_t map_seed(std::uint64_t run_seed, const TrialPolicy& p, Stage stage,
                       std::uint32_t generation, Terrain terrain) {
  if (stage == Stage::Locomotion || terrain == Terrain::Smooth) return p.fixed_map_seed;
  // Derived map seeds are halved so that they fit fitness.map_seed's range (0..2^63 - 1): a
  // run's map can be given to another run as its fixed map.
  switch (p.map) {
    case MapPolicy::Fixed:
      return p.fixed_map_seed;
    case MapPolicy::Run:
      return derive_seed(run_seed, 0, 0, 0, StreamPurpose::RunMap) >> 1;
    case MapPolicy::Generation:
      return derive_seed(run_seed, stage_number(stage), generation, 0,
                         StreamPurpose::GenerationMap) >>
             1;
  }
  return p.fixed_map_seed;
}
}  // namespace

std::string_view name(TrialSeedPolicy p) {
  return name_of(kTrialSeedPolicyNames, p);
}
std::string_view name(MapPolicy p) {
  return name_of(kMapPolicyNames, p);
}
std::optional<TrialSeedPolicy> trial_seed_policy_from_name(std::string_view n) {
  return from_name(kTrialSeedPolicyNames, n);
}
std::optional<MapPolicy> map_policy_from_name(std::string_view n) {
  return from_name(kMapPolicyNames, n);
}

GenerationTrials generation_trials(std::uint64_t run_seed, const TrialPolicy& policy, Stage stage,
                                   std::uint32_t generation, Terrain terrain) {
  GenerationTrials g;
  const bool plain = stage == Stage::Locomotion;
  g.scene =
      SceneSpec{plain ? SceneKind::Plain : SceneKind::Corridor, plain ? Terrain::Smooth : terrain,
                map_seed(run_seed, policy, stage, generation, terrain)};
  for (int k = 0; k < policy.trials; ++k) {
    const auto index = static_cast<std::uint64_t>(k);
    // Stage: the seeds of the code before the policies existed (terrain in the generation
    // coordinate), so runs made with it keep their results.
    g.trial_seeds.push_back(policy.trial_seeds == TrialSeedPolicy::Stage
                                ? derive_seed(run_seed, stage_number(stage),
                                              static_cast<std::uint32_t>(g.scene.terrain), index,
                                              StreamPurpose::TrialSeeds)
                                : derive_seed(run_seed, stage_number(stage), generation, index,
                                              StreamPurpose::GenerationTrialSeeds));
  }
  return g;
}

}  // namespace snakebot
