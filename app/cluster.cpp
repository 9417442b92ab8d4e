#include "app/cluster.hpp"

#include <cstdio>

#include "common/base/errors.hpp"
#include "common/cluster/mpi_transport.hpp"
#include "worker/in_process_evaluator.hpp"
#include "worker/trial_server.hpp"

namespace snakebot::app {

ClusterSetup cluster_setup(const RunConfig& config) {
  return ClusterSetup{config.sim, GenomeRules{Sensing::On, config.gp.limits}, config.dispatch};
}

int run_cluster(const MpiEnvironment& mpi, const ClusterSetup& setup,
                const std::function<int(BatchEvaluator&)>& master_work) {
  if (mpi.size() == 1) {
    InProcessEvaluator evaluator(setup.sim, setup.rules);
    return master_work(evaluator);
  }
  MpiTransport transport(setup.dispatch.poll_interval_us);
  if (mpi.rank() != 0) {
    serve_trials(transport, setup.sim, setup.rules);
    return 0;
  }
  // The dispatcher's destructor sends Stop to every worker, also when the master fails on bad
  // input. A worker that died or hangs cannot be stopped that way: then every rank is aborted.
  try {
    DispatchEvaluator evaluator(transport, setup.dispatch);
    return master_work(evaluator);
  } catch (const RuntimeFailure& e) {
    std::fprintf(stderr,
                 "snakebot: failure: %s\nsnakebot: aborting all ranks; the last checkpoint stays "
                 "valid\n",
                 e.what());
    abort_all_ranks(static_cast<int>(ExitCode::Failure));
  }
}

}  // namespace snakebot::app
