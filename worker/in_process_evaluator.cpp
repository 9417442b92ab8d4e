#include "worker/in_process_evaluator.hpp"

#include "common/base/stop_signal.hpp"

namespace snakebot {

TrialRunner& InProcessEvaluator::runner_for(const TrialJob& job) {
  if (job.def == nullptr || *job.def == runner_.def()) return runner_;
  for (const std::unique_ptr<TrialRunner>& r : other_runners_)
    if (r->def() == *job.def) return *r;
  other_runners_.push_back(std::make_unique<TrialRunner>(*job.def));
  return *other_runners_.back();
}

TrialBatch InProcessEvaluator::evaluate(const std::vector<TrialJob>& jobs) {
  TrialBatch batch;
  batch.results.reserve(jobs.size());
  for (const TrialJob& job : jobs) {
    if (stop_requested()) {
      batch.outcome = BatchOutcome::Stopped;
      batch.results.clear();
      return batch;
    }
    // What a worker does with the job's XML, without the round trip (which is exact): the one
    // check of the genome rules on this side. TrialRunner::run never throws: a failing trial is its
    // result.
    if (const auto violation = check_genome(*job.genome, rules_))
      batch.results.push_back(trial_error("trial genome: " + *violation));
    else
      batch.results.push_back(runner_for(job).run(*job.genome, job.trial));
  }
  return batch;
}

}  // namespace snakebot
