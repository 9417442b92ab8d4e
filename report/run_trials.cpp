#include "report/run_trials.hpp"

#include <climits>
#include <cstdint>
#include <filesystem>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/run/best_files.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/stats_csv.hpp"
#include "common/trial/evolution_trials.hpp"
#include "common/trial/fitness_config.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

GenomeRules best_genome_rules() {
  GenomeRules rules{Sensing::On, TreeLimits{}};
  rules.limits.max_depth = 1000;
  rules.limits.max_size = 1000000;
  return rules;
}

BestGenomes read_best_genomes(const ExperimentFolder& ex) {
  BestGenomes out;
  for (const ArmRuns& a : ex.arms)
    for (const RunFolder& r : a.runs) {
      if (!r.finished()) continue;
      try {
        out.genomes.push_back({a.name, r.index, read_best_genome(r.dir, best_genome_rules())});
      } catch (const InputError& e) {
        out.problems.push_back(e.what());
      }
    }
  return out;
}

SimDef run_sim_def(const RunFolder& run) {
  const fs::path config = run.dir / kConfigFile;
  if (!fs::exists(config)) return default_sim_def();
  const toml::table table = read_config_toml(run.dir);
  TableReader root(table, config.string());
  return read_sim_def(root);
}

std::optional<EvolutionTrial> evolution_trial(const RunFolder& run) {
  if (!run.summary) return std::nullopt;
  const fs::path config = run.dir / kConfigFile;
  // config.toml is the effective config, every key written out by evolve. The fallbacks are the
  // behaviour of the code that wrote a folder without the key: the run config's defaults for
  // folders made by hand, and "stage" / "fixed" for runs of a snakebot before these policies.
  FitnessConfig fitness_config = legacy_fitness_defaults();
  if (fs::exists(config)) {
    const toml::table table = read_config_toml(run.dir);
    TableReader root(table, config.string());
    TableReader fitness = root.sub("fitness");
    fitness_config = read_fitness_config(fitness, legacy_fitness_defaults());
  }
  const TrialPolicy policy = fitness_config.trial_policy();
  const FitnessAggregate aggregate = fitness_config.aggregate;
  const auto make = [&](Stage stage, int generation, Terrain terrain) {
    const GenerationTrials g = generation_trials(run.summary->seed, policy, stage,
                                                 static_cast<std::uint32_t>(generation), terrain);
    EvolutionTrial t;
    for (std::uint64_t seed : g.trial_seeds)
      t.trials.push_back(TrialSpec{g.scene, seed});
    t.trial = t.trials.front();
    t.aggregate = aggregate;
    t.stage = static_cast<int>(stage_number(stage));
    t.generation = generation;
    t.trials_per_genome = policy.trials;
    return t;
  };
  if (const auto& recorded = run.summary->best_trials) {
    const EvolutionTrial t =
        make(recorded->stage, static_cast<int>(recorded->generation), recorded->scene.terrain);
    std::vector<TrialSpec> expected;
    for (std::uint64_t seed : recorded->trial_seeds)
      expected.push_back(TrialSpec{recorded->scene, seed});
    if (t.trials != expected)
      throw InputError((run.dir / "summary.json").string() +
                       ": best_map_seed / best_trial_seeds are not the trials that " +
                       config.string() + " gives for stage " +
                       std::to_string(stage_number(recorded->stage)) + " generation " +
                       std::to_string(recorded->generation) +
                       ": the summary and the config are not of the same run");
    return t;
  }
  // The best genome was first found in the first stage-2 row whose best is the run's best.
  for (const StatsRow& row : run.rows) {
    if (row.stage != Stage::Sensing || row.best != run.summary->best_fitness) continue;
    return make(Stage::Sensing, static_cast<int>(row.generation), row.terrain);
  }
  return std::nullopt;
}

}  // namespace snakebot::report
