// The [fitness] table of a run config: which trials score a generation, how a genome's trials
// combine, and when rough terrain comes. One reader, used by the evolution's run config
// (master/run_config.hpp) and by everything that rebuilds a run's trials from its config.toml
// (the report, `eval --run`, `replay --run`).
#pragma once

#include <cstdint>
#include <string_view>

#include "common/base/config_reader.hpp"
#include "common/base/name_table.hpp"
#include "common/trial/evolution_trials.hpp"
#include "common/trial/fitness_aggregate.hpp"

namespace snakebot {

// When the corridor's rough terrain is present (stage 2 and canonical).
enum class Curriculum : std::uint8_t {
  RoughAfterThreshold,  // smooth until the best fitness reaches rough_threshold, rough after
                        // (paper)
  AlwaysSmooth,
  AlwaysRough,
};

inline constexpr NameTable<Curriculum, 3> kCurriculumNames = {
    {{"threshold", Curriculum::RoughAfterThreshold},
     {"smooth", Curriculum::AlwaysSmooth},
     {"rough", Curriculum::AlwaysRough}}};

std::string_view curriculum_name(Curriculum c);  // "threshold", "smooth", "rough"

struct FitnessConfig {
  int trials = 1;  // trials per genome (N); 1 reproduces the paper
  FitnessAggregate aggregate = FitnessAggregate::Mean;
  // Fresh trial seeds and a fresh map every generation: measured (docs/manual.md "Fitness against
  // chaotic physics"), best-of-run genomes that do better on unseen maps than with one map per run.
  TrialSeedPolicy trial_seeds = TrialSeedPolicy::Generation;
  MapPolicy map = MapPolicy::Generation;
  std::uint64_t map_seed = 1;  // the corridor map (rough terrain) with MapPolicy::Fixed
  Curriculum curriculum = Curriculum::RoughAfterThreshold;
  double rough_threshold = 60;  // best fitness that switches rough terrain on

  // The keys that choose a generation's trials (generation_trials()).
  TrialPolicy trial_policy() const { return TrialPolicy{trial_seeds, map, map_seed, trials}; }
};

// What a run folder's config.toml without trial_seeds or map did: it was written by a snakebot
// before these policies, whose only ones were "stage" and "fixed". The other keys as
// FitnessConfig{}.
FitnessConfig legacy_fitness_defaults();

// Reads the [fitness] table `fitness` (its keys, each absent one as in `defaults`); InputError
// naming the key and the line for a wrong type or an out-of-range value. Does not call
// fitness.finish(): the caller says whether other keys are errors.
FitnessConfig read_fitness_config(TableReader& fitness, const FitnessConfig& defaults = {});

}  // namespace snakebot
