// An experiment's design: every (arm, run) pair (an arm: an approach plus overrides), each a run
// folder of its own, with run seeds derived from one experiment seed. Read from an experiment TOML
// file (configs/paper.toml, configs/laptop.toml). What an experiment folder holds on disk is
// common/run/run_folder.hpp's ExperimentFolder.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "master/run_config.hpp"

namespace snakebot {

// One (arm, run) pair: where its folder is and the config it runs with.
struct ExperimentTask {
  std::size_t index = 0;  // 0.. in the order arms × runs (the Slurm array index)
  std::string arm;        // the arm's name, also the folder under the experiment folder
  std::string approach;   // the arm's approach: canonical, seeding or gt
  int run = 0;            // 0..runs-1
  std::string dir;        // OUT/<arm>/run-NN (run_folder_path())
  RunConfig config;       // the arm's config with the overrides and the derived seed
  // The shared stage-1 run whose pool.xml this run seeds its stage 2 from (OUT/stage1/run-NN,
  // an index into ExperimentDesign::stage1_runs), for an arm of experiment.shared_stage1.
  std::optional<std::size_t> stage1;
};

// An arm of a design: an approach, its run config and overrides of its own (an ablation such as
// GT with gp.gt_construction = "literal").
struct ExperimentArm {
  std::string name;                    // folder name: letters, digits, '-' and '_'
  std::string approach;                // canonical | seeding | gt
  std::string config_path;             // the run config, resolved against the design file
  std::vector<std::string> overrides;  // "dotted.key=value", after the design's [set]
};

// The arm position of the shared stage-1 runs' seeds: beyond any real arm's.
inline constexpr std::uint32_t kSharedStage1Stream = 0xffffffffu;

struct ExperimentDesign {
  std::uint64_t seed = 1;           // experiment seed
  int runs = 1;                     // runs per arm
  std::vector<ExperimentArm> arms;  // in order
  std::vector<ExperimentTask> tasks;
  // experiment.shared_stage1: the arms (seeding or GT) whose run r starts its corridor stage from
  // one stage-1 run r, run once for all of them (empty: every run runs its own stage 1).
  std::vector<std::string> shared_stage1;
  // Those stage-1 runs, run r at position r: arm kSharedStage1Folder, run.stages = "stage1", the
  // config of shared_stage1's first arm, a seed of their own. Not tasks: the first task that
  // needs run r runs it.
  std::vector<ExperimentTask> stage1_runs;
  std::string
      effective_text;  // the experiment file's effective form, run configs as absolute paths
};

// An arm's runs and fitness evaluations if every run goes to its generation caps
// (population_size × run_generation_cap per run): an upper bound of what the design costs. The
// shared stage-1 runs, if any, are one more entry, named kSharedStage1Folder.
struct ArmCost {
  std::string arm;
  int runs = 0;
  double evaluations = 0;
};
std::vector<ArmCost> design_costs(const ExperimentDesign& e);

// Reads an experiment file. The arms are either
//   [experiment] arms = ["NAME", ...] with a table [arms.NAME] per arm: approach, config (a path
//   relative to the experiment file) and an optional table `set` of overrides (dotted keys), or
//   [experiment] approaches = [...] with [configs] giving each approach's run config: one arm per
//   approach, named after it (the older form, read as before).
// An optional [set] table of overrides applies to every run, before an arm's own `set`;
// run.approach is set to the arm's approach. `out` is the experiment folder. Run r of the arm
// at position a gets seed derive_seed(seed, a, 0, r, Experiment). All runs must share the
// simulation ([physics], [scene], [controller]) and the genome limits, since workers serve them
// all. An optional experiment.shared_stage1 = ["ARM", ...] names two or more seeding/GT arms
// that share stage 1: their run r seeds stage 2 from OUT/stage1/run-NN/pool.xml, a stage-1 run
// with seed derive_seed(seed, kSharedStage1Stream, 0, r, Experiment); their run configs must agree
// on every key but those of stage 2 alone (InputError naming the keys otherwise).
ExperimentDesign read_experiment_design(const std::string& path, const std::string& out,
                                        const std::vector<std::string>& overrides);

// The design's seed, runs per arm and arms (names, approaches, config paths), every key checked
// as above, without reading any run config and with no tasks: what `snakebot report` counts an
// experiment folder's runs against (DIR/experiment.toml). InputError naming file, line and key.
ExperimentDesign read_experiment_plan(const std::string& path);

// What a design found in an experiment folder (`recorded`, the effective text written there
// before) is to the design given now (`given`, read from `given_path`).
enum class DesignMatch {
  Same,   // the same experiment
  Grown,  // the same but for more runs per arm (experiment.runs): the folder may grow
};

// Compares two effective designs key by key; run configs named by relative paths (folders written
// by older versions) are resolved against `given_path`'s folder. InputError naming every changed
// key ("key: before -> now") when they differ otherwise, or when experiment.runs shrank.
DesignMatch compare_designs(const std::string& recorded, const std::string& recorded_path,
                            const std::string& given, const std::string& given_path);

}  // namespace snakebot
