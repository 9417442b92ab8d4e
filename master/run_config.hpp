// The configuration of one evolution run, read from a TOML file (configs/*.toml) plus --set
// overrides. Tables: [run] [fitness] [gp] [physics] [scene] [controller] [dispatch].
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "common/cluster/dispatch.hpp"
#include "common/trial/evolution_trials.hpp"
#include "common/trial/fitness_config.hpp"
#include "common/trial/sim_def.hpp"
#include "master/gp_def.hpp"
#include "master/seeding.hpp"

namespace snakebot {

// When the sensorless stage 1 hands its pool on (before its generation cap).
enum class Stage1Stop : std::uint8_t {
  First,        // as soon as one genome reaches target_fitness (the paper's termination rule)
  Pool,         // once the gp.pool_size best distinct genomes all reach target_fitness
  Generations,  // never early: all stage1_generations
};

// Where stage 1's pool comes from.
enum class PoolSource : std::uint8_t {
  HallOfFame,      // the stage's hall of fame, each genome re-run on run.pool_trials fresh trials
                   // on the plain and ranked by that (aggregated) fitness
  LastGeneration,  // the last generation's best distinct genomes by their recorded fitness (the
                   // rule before issue 21; a run folder written before it reads as this)
};

// Which stages a seeding or GT run runs.
enum class RunStages : std::uint8_t {
  Both,    // stage 1 on the plain, then stage 2 in the corridor (or stage 2 alone from a pool file)
  Stage1,  // stage 1 alone: the run ends once it has written its pool (pool.xml), for other runs
           // to seed their stage 2 from (an experiment's shared stage 1)
};

// The [fitness] keys are the base's (common/trial/fitness_config.hpp: the reader the report
// shares).
struct RunConfig : FitnessConfig {
  // [run]
  Approach approach = Approach::Gt;
  std::uint64_t seed = 1;                     // the run seed: every random stream derives from it
  std::uint32_t canonical_generations = 80;   // generation cap of canonical GP's single stage
  std::uint32_t stage1_generations = 40;      // cap of the sensorless stage on the plain
  std::uint32_t stage2_generations = 40;      // cap of the stage with sensors in the corridor
  double target_fitness = 120;                // a stage ends when its best reaches this
  Stage1Stop stage1_stop = Stage1Stop::Pool;  // ... or, for stage 1, as this says
  std::string seed_pool;                      // a pool file: skip stage 1 and seed stage 2 from it
  RunStages stages = RunStages::Both;         // stage 1 alone, or both
  std::uint32_t hall_of_fame = 10;            // distinct genomes kept per stage in the hall of fame
  PoolSource pool_from = PoolSource::HallOfFame;  // where stage 1's pool comes from
  std::uint32_t pool_trials = 1;  // fresh trials each pool candidate is re-run on (HallOfFame)

  GpDef gp;                  // [gp]
  SimDef sim;                // [physics] [scene] [controller]
  DispatchOptions dispatch;  // [dispatch]: how jobs reach workers; does not change results

  toml::table effective;  // every key with its value, defaults filled in
};

// Reads a run config from a parsed table; `source` names the file in errors. Unknown keys, wrong
// types and out-of-range values are InputErrors naming the key and the line. A relative
// run.seed_pool is made absolute (against the working directory), in `effective` too.
RunConfig read_run_config(const toml::table& table, const std::string& source);

// run.seed_pool as recorded: a relative path made absolute against the working directory (so
// that a config.toml or an experiment.toml names the same file from any folder); "" stays "".
std::string recorded_seed_pool(const std::string& path);

// Loads FILE (a regular file with at least one key: an empty one is an InputError), applies the
// --set overrides and --seed (if given), and reads it.
RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides,
                          const std::string& seed_override);
// The same from TOML text (a checkpoint's copy of the config); `source` names it in errors.
RunConfig load_run_config_text(const std::string& text, const std::string& source,
                               const std::vector<std::string>& overrides,
                               const std::string& seed_override);

// The effective config as TOML text (written into the run folder and the checkpoint).
std::string config_text(const RunConfig& c);

// Keys whose values differ between two effective configs, ignoring [dispatch] (which does not
// change results). Each entry reads "key: old -> new".
std::vector<std::string> evolution_differences(const toml::table& before, const toml::table& after);

std::string_view stage1_stop_name(Stage1Stop s);  // "first", "pool", "generations"
std::string_view pool_source_name(PoolSource s);  // "hall_of_fame", "last_generation"
std::string_view run_stages_name(RunStages s);    // "both", "stage1"

}  // namespace snakebot
