#include "app/cluster.hpp"

#include <cstdio>

#include "common/errors.hpp"
#include "common/genome_rules.hpp"
#include "worker/serve.hpp"
#include "worker/trial_service.hpp"

namespace snakebot::app {

int run_cluster(const MpiEnvironment& mpi, const RunConfig& config,
                const std::function<int(JobRunner&)>& master_work) {
  const GenomeRules rules{Sensing::On, config.gp.limits};
  if (mpi.rank() != 0) {
    TrialRunner trials(config.sim);
    serve_jobs([&](std::string_view r) { return handle_trial_request(r, trials, rules); },
               config.dispatch.poll_interval_us);
    return 0;
  }
  if (mpi.size() == 1) {
    TrialRunner trials(config.sim);
    InProcessRunner runner(
        [&](std::string_view r) { return handle_trial_request(r, trials, rules); });
    return master_work(runner);
  }
  // The dispatcher's destructor sends Stop to every worker, also when the master fails on bad
  // input. A worker that died or hangs cannot be stopped that way: then every rank is aborted.
  try {
    MpiDispatcher dispatcher(mpi.size(), config.dispatch);
    return master_work(dispatcher);
  } catch (const RuntimeFailure& e) {
    std::fprintf(stderr,
                 "snakebot: failure: %s\nsnakebot: aborting all ranks; the last checkpoint stays "
                 "valid\n",
                 e.what());
    abort_all_ranks(static_cast<int>(ExitCode::Failure));
  }
}

}  // namespace snakebot::app
