// An experiment: every (approach, run) pair of a design, each a run folder of its own, with run
// seeds derived from one experiment seed. Read from an experiment TOML file
// (configs/paper.toml, configs/laptop.toml).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "master/run_config.hpp"

namespace snakebot {

// One (approach, run) pair: where its folder is and the config it runs with.
struct ExperimentTask {
  std::size_t index = 0;  // 0.. in the order approaches × runs (the Slurm array index)
  std::string approach;   // its name, also the folder under the experiment folder
  int run = 0;            // 0..runs-1
  std::string dir;        // OUT/<approach>/run-NN
  RunConfig config;       // the approach's config with the overrides and the derived seed
};

struct Experiment {
  std::uint64_t seed = 1;               // experiment seed
  int runs = 1;                         // runs per approach
  std::vector<std::string> approaches;  // in order
  std::vector<ExperimentTask> tasks;
  std::string effective_text;  // the experiment file's effective form
};

// Reads an experiment file: [experiment] seed, runs, approaches, and [configs] giving the run
// config of each approach (a path relative to the experiment file), and an optional [set] table
// of overrides (dotted keys) applied to every run; run.approach is set to the approach's name.
// `out` is the experiment folder. Run r of approach a gets seed derive_seed(seed, a, 0, r,
// Experiment). All runs must share the simulation ([physics], [scene], [controller]) and the genome
// limits, since workers serve them all.
Experiment read_experiment(const std::string& path, const std::string& out,
                           const std::vector<std::string>& overrides);

// Zero-padded run folder name, "run-07".
std::string run_folder_name(int run);

}  // namespace snakebot
