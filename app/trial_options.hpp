// The options that choose one trial (scene, terrain, map, trial seed, simulation config), shared by
// `snakebot eval` and `snakebot replay` so that both read a command line alike.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "common/trial/fitness_aggregate.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_spec.hpp"
#include "report/best_rerun.hpp"

namespace snakebot::app {

struct TrialOptions {
  std::string scene = "plain";  // plain or corridor
  bool rough = false;
  std::uint64_t map_seed = 1;  // the default map of evolution runs (fitness.map_seed)
  std::uint64_t trial_seed = 0;
  std::string config_path;  // TOML whose [physics], [scene], [controller] override the defaults
};

// The options add_trial_options added, for the checks of a command line.
struct TrialOptionHandles {
  CLI::Option* scene = nullptr;
  CLI::Option* rough = nullptr;
  CLI::Option* map_seed = nullptr;
  CLI::Option* trial_seed = nullptr;
  // Whether any of the four was given (not merely defaulted).
  bool any_given() const;
};

// Adds --scene, --rough, --map-seed and --trial-seed (described by `trial_seed_help`) to `cmd`,
// each excluded by `run_dir` (--run: the run's own settings apply).
TrialOptionHandles add_trial_options(CLI::App& cmd, TrialOptions& o, CLI::Option* run_dir,
                                     const std::string& trial_seed_help);
// Adds --config, excluded by `run_dir`.
void add_sim_config_option(CLI::App& cmd, TrialOptions& o, CLI::Option* run_dir);

// In a command's callback: --rough and --map-seed shape only the corridor, so giving either on the
// plain is a mistake (CLI::ValidationError naming the option).
void check_trial_options(const TrialOptions& o, const TrialOptionHandles& h);

// The scene the options describe (trial seed aside).
SceneSpec trial_scene(const TrialOptions& o);

// The defaults, or those of --config. Throws InputError naming file, line and key.
SimDef trial_sim_def(const TrialOptions& o);

// The SimDef a hall of fame's genomes (file `hall_path`) were scored with: --config's, or its
// run's config.toml beside the file. No silent default: other physics would give other fitness.
SimDef hall_sim_def(const TrialOptions& o, const std::string& hall_path);

// "recorded fitness F (SOURCE), <verb> F' (mean of N trials): identical" (or "different"): a
// genome's recorded fitness (in file `source`) beside the one its recorded trials gave again.
std::string rerun_verdict(double recorded, const std::string& source, double rerun,
                          FitnessAggregate aggregate, std::size_t trials, const char* verb,
                          bool same);
// The same for a run's best genome re-run by `eval --run` (verb "re-run") or `replay --run`
// ("replayed"), recorded in summary.json.
std::string rerun_verdict(const report::BestRerun& r, const char* verb, bool same);

}  // namespace snakebot::app
