// What a run folder gives the re-runs of its best genome: the genome (best.xml, read with
// best_genome_rules()), the simulation settings it was evolved with (run_sim_def()) and the trials
// that scored it (evolution_trial(), rebuilt with the evolution's own generation_trials()).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/genome/genome_rules.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "common/trial/fitness_aggregate.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_spec.hpp"
#include "report/robustness.hpp"

namespace snakebot::report {

// The trials in which the evolution scored a run's best genome, from generation_trials() (the
// function the evolution used) with the run's config.toml ([fitness] trials, trial_seeds, map,
// map_seed), its seed and the best genome's stage, generation and terrain that summary.json
// records. For run folders of older snakebots (no best_generation in summary.json): the terrain
// of the first stats.csv row reaching the best fitness, with their only policies, "stage" and
// "fixed".
struct EvolutionTrial {
  TrialSpec trial;                // the first of `trials` (Figure 6 draws it)
  std::vector<TrialSpec> trials;  // every trial whose aggregate was the genome's fitness
  FitnessAggregate aggregate = FitnessAggregate::Mean;
  int stage = 2;
  int generation = 0;         // of that stage
  int trials_per_genome = 1;  // [fitness] trials: with more, fitness aggregated several trials
};

// Empty when the run folder cannot tell (no best recorded, no stats.csv row with the best
// fitness). InputError naming file, line and key for a bad config.toml, or when summary.json's
// recorded trials disagree with what its config gives.
std::optional<EvolutionTrial> evolution_trial(const RunFolder& run);

// The rules best.xml files are read with: any valid genome, sensing allowed, generous limits
// (GT's genomes may be larger than the default limits allow).
GenomeRules best_genome_rules();

struct BestGenomes {
  std::vector<BestOfRun> genomes;     // of finished runs, in experiment order
  std::vector<std::string> problems;  // best.xml files that could not be read, with the reason
};

// Reads best.xml of every finished run (any valid genome: sensing allowed, generous limits).
BestGenomes read_best_genomes(const ExperimentFolder& ex);

// The SimDef a run was evolved with: [physics], [scene] and [controller] of its config.toml
// (defaults where absent). Throws InputError naming file, line and key.
SimDef run_sim_def(const RunFolder& run);

}  // namespace snakebot::report
