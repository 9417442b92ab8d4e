// The trials an evolution scores the genomes of one generation on: scene, map seed and trial
// seeds as a function of (run seed, policies, stage, generation, terrain). The master evaluates
// with it, and every re-run of "the trial that scored" a genome (report, eval --run) calls it
// again, so the two can never disagree.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "common/base/name_table.hpp"
#include "common/genome/stage.hpp"
#include "common/trial/trial_spec.hpp"

namespace snakebot {

// Which trial seeds score a generation ([fitness] trial_seeds).
enum class TrialSeedPolicy : std::uint8_t {
  Stage,       // the same N seeds in every generation of a stage and terrain: a genome's fitness
               // is a function of the genome, so elites keep a lucky score
  Generation,  // N fresh seeds every generation, the same for every genome of it (elites are
               // evaluated again, identical genomes still share one simulation)
};

// Which rough-terrain map the corridor runs on ([fitness] map).
enum class MapPolicy : std::uint8_t {
  Fixed,       // fitness.map_seed, in every run and generation
  Run,         // one map per run, derived from the run seed
  Generation,  // a fresh map every generation, the same for every genome of it
};

inline constexpr NameTable<TrialSeedPolicy, 2> kTrialSeedPolicyNames = {
    {{"stage", TrialSeedPolicy::Stage}, {"generation", TrialSeedPolicy::Generation}}};
inline constexpr NameTable<MapPolicy, 3> kMapPolicyNames = {
    {{"fixed", MapPolicy::Fixed}, {"run", MapPolicy::Run}, {"generation", MapPolicy::Generation}}};

std::string_view name(TrialSeedPolicy p);  // "stage", "generation"
std::string_view name(MapPolicy p);        // "fixed", "run", "generation"
std::optional<TrialSeedPolicy> trial_seed_policy_from_name(std::string_view n);
std::optional<MapPolicy> map_policy_from_name(std::string_view n);

// How a run draws its trials.
struct TrialPolicy {
  TrialSeedPolicy trial_seeds = TrialSeedPolicy::Stage;
  MapPolicy map = MapPolicy::Fixed;
  std::uint64_t fixed_map_seed = 1;  // fitness.map_seed (MapPolicy::Fixed)
  int trials = 1;                    // fitness.trials (N)
};

struct GenerationTrials {
  SceneSpec scene;
  std::vector<std::uint64_t> trial_seeds;  // N, in order
};

// The trials of generation `generation` of `stage` (the plain, then the corridor; canonical runs
// are Stage::Sensing) with `terrain` (the corridor's curriculum state). On the plain and on the
// smooth corridor no map is drawn (there are no rough boxes), so their map seed stays
// fitness.map_seed whatever the map policy, and results there can be reused across generations
// under TrialSeedPolicy::Stage. Stage + Fixed gives the seeds of the code before these policies.
GenerationTrials generation_trials(std::uint64_t run_seed, const TrialPolicy& policy, Stage stage,
                                   std::uint32_t generation, Terrain terrain);

}  // namespace snakebot
