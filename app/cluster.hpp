// The shape every command that runs trials on the cluster shares: rank 0 does the master's work
// with a BatchEvaluator; ranks 1.. serve trials until the master's Stop; one rank runs the trials
// in-process.
#pragma once

#include <functional>

#include "common/cluster/dispatch.hpp"
#include "common/cluster/mpi_env.hpp"
#include "common/genome/genome_rules.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "common/trial/sim_def.hpp"
#include "master/run_config.hpp"

namespace snakebot::app {

// What the workers serve and how jobs reach them: the simulation, the rules genomes are read
// with, and the dispatch options.
struct ClusterSetup {
  SimDef sim;
  GenomeRules rules;
  DispatchOptions dispatch;
};

// The setup of an evolution run: its simulation, sensing allowed, its genome limits, [dispatch].
ClusterSetup cluster_setup(const RunConfig& config);

// Runs `master_work` on rank 0 (its return value is the exit code) and serves trials as `setup`
// says on the other ranks. A RuntimeFailure on the master with workers (a worker died or hangs)
// aborts every rank.
int run_cluster(const MpiEnvironment& mpi, const ClusterSetup& setup,
                const std::function<int(BatchEvaluator&)>& master_work);

}  // namespace snakebot::app
