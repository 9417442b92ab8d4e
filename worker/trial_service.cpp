#include "worker/trial_service.hpp"

#include "common/base/errors.hpp"
#include "common/base/stop_signal.hpp"
#include "common/cluster/protocol.hpp"
#include "common/genome/genome_xml.hpp"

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

std::string handle_trial_request(std::string_view request, TrialRunner& runner,
                                 const GenomeRules& rules) {
  // A bad request or genome is the trial's result (TrialRunner::run catches its own failures);
  // anything else is a bug, which serve_jobs answers as an error reply.
  try {
    const TrialRequest r = decode_request(request, "trial request");
    // The one check of the genome rules on the worker: reading it with them (the master's
    // checks do not count here, the bytes came over the wire).
    const Genome g = genome_from_xml(r.genome_xml, "trial request genome", rules);
    return encode_result(runner.run(g, r.spec));
  } catch (const InputError& e) {
    return encode_result(trial_error(e.what()));
  }
}

ServeOutcome serve_trials(Transport& transport, const SimDef& def, const GenomeRules& rules) {
  TrialRunner runner(def);
  return serve_jobs(transport,
                    [&](std::string_view r) { return handle_trial_request(r, runner, rules); });
}

}  // namespace snakebot
