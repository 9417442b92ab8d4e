// The subcommands of the snakebot executable. Each adds itself to the CLI and sets `run` to the
// function that executes it once the command line is parsed; `run` returns the exit code.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>

#include "common/cluster/mpi_env.hpp"

namespace snakebot::app {

using CommandRun = std::function<int()>;

// The process's MPI session, for the commands that use MPI (evolve, experiment, report): started
// by the first get(), ended (MPI_Finalize) when main's session object goes out of scope. That is
// after main has printed a failed command's error: under mpirun the master's message is out
// before the ranks that failed alike end the job.
class MpiSession {
 public:
  // The MPI environment, started on first use. InputError when srun started several tasks
  // (SLURM_STEP_NUM_TASKS) and MPI sees each as a job of one rank: srun's --mpi plugin does not
  // match this snakebot's MPI, and every task would run the whole job alone.
  const MpiEnvironment& get();

 private:
  std::optional<MpiEnvironment> env_;
};

void add_version_command(CLI::App& app, CommandRun& run);
// `snakebot show GENOME.xml [--raw]`: a genome's trees as infix and its decoded LRF parameters.
void add_show_command(CLI::App& app, CommandRun& run);
// `snakebot eval GENOME.xml [--scene plain|corridor] [--rough] [--map-seed N] [--trial-seed N]
// [--trials N] [--trajectory FILE.csv] [--json] [--config FILE]`: trials of one genome, or of
// every genome of a pool file; `snakebot eval --run DIR`: a run's best genome re-run in the
// trial(s) that scored it.
void add_eval_command(CLI::App& app, CommandRun& run);
// `snakebot seed --approach seeding|gt --pool POOL.xml --count N --out POP.xml [--seed S]
// [--config RUN.toml] [--force]`: the first N stage-2 initial individuals, as evolve builds them.
void add_seed_command(CLI::App& app, CommandRun& run);
// `snakebot replay GENOME.xml [--genome K] [--scene plain|corridor] [--rough] [--map-seed N]
// [--trial-seed N] [--trial K] [--config FILE] --out FILE.html`, or `snakebot replay --run DIR
// [--trial K] [--out FILE.html]`: one trial simulated in this process (a hall of fame's genome K
// in the trial that scored it) and written as a self-contained 3D replay page.
void add_replay_command(CLI::App& app, CommandRun& run);
void add_evolve_command(CLI::App& app, CommandRun& run, MpiSession& mpi);
void add_experiment_command(CLI::App& app, CommandRun& run, MpiSession& mpi);
void add_report_command(CLI::App& app, CommandRun& run, MpiSession& mpi);
// `snakebot status DIR [--json]`: a run folder's status, or every run's of an experiment folder.
void add_status_command(CLI::App& app, CommandRun& run);

}  // namespace snakebot::app
