// The shape every evolving command shares: rank 0 runs the master's work with a JobRunner;
// ranks 1.. serve trials until the master's Stop; one rank runs the trials in-process.
#pragma once

#include <functional>

#include "common/mpi_env.hpp"
#include "master/dispatch.hpp"
#include "master/run_config.hpp"

namespace snakebot::app {

// Runs `master_work` on rank 0 (its return value is the exit code) and serves trials with the
// simulation and genome limits of `config` on the other ranks. A RuntimeFailure on the master
// with workers (a worker died or hangs) aborts every rank.
int run_cluster(const MpiEnvironment& mpi, const RunConfig& config,
                const std::function<int(JobRunner&)>& master_work);

}  // namespace snakebot::app
