#include "report/served_evaluator.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "common/base/errors.hpp"
#include "report/run_trials.hpp"
#include "worker/in_process_evaluator.hpp"

namespace snakebot::report {

ServedEvaluator::ServedEvaluator(BatchEvaluator& cluster, const SimDef& served)
    : cluster_(cluster),
      served_(served),
      here_(std::make_unique<InProcessEvaluator>(served, best_genome_rules())) {}

TrialBatch ServedEvaluator::evaluate(const std::vector<TrialJob>& jobs) {
  // The cluster's jobs as one batch, without a SimDef of their own (the workers have it).
  std::vector<TrialJob> served;
  std::vector<TrialJob> here;
  std::vector<std::size_t> served_at;
  std::vector<std::size_t> here_at;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (jobs[i].def == nullptr || *jobs[i].def == served_) {
      served.push_back(TrialJob{jobs[i].genome, jobs[i].trial});
      served_at.push_back(i);
    } else {
      here.push_back(jobs[i]);
      here_at.push_back(i);
    }
  }
  TrialBatch out;
  out.results.resize(jobs.size());
  const auto run = [&out](BatchEvaluator& evaluator, const std::vector<TrialJob>& batch,
                          const std::vector<std::size_t>& at) {
    if (batch.empty()) return true;
    TrialBatch done = evaluator.evaluate(batch);
    if (done.outcome == BatchOutcome::Stopped) return false;
    for (std::size_t k = 0; k < at.size(); ++k)
      out.results[at[k]] = std::move(done.results[k]);
    return true;
  };
  if (!run(cluster_, served, served_at) || !run(*here_, here, here_at))
    return TrialBatch{BatchOutcome::Stopped, {}};
  return out;
}

std::vector<TrialResult> evaluate_all(BatchEvaluator& evaluator, const std::vector<TrialJob>& jobs,
                                      const Feedback& feedback, Progress* progress) {
  // Said for the long batches (those with a progress count), not for the re-run of one genome;
  // before the progress line, which then redraws itself alone on its line.
  if (progress != nullptr) {
    say(feedback, "report: %zu trials on %d job slot(s)\n", jobs.size(), evaluator.parallelism());
    progress->advance(0);
  }
  // Counted in batches of a few trials per job slot (the slots idle only at a batch's end);
  // without a progress line, all at once.
  const std::size_t step = progress != nullptr && progress->shown()
                               ? 16 * static_cast<std::size_t>(std::max(1, evaluator.parallelism()))
                               : jobs.size();
  std::vector<TrialResult> results;
  results.reserve(jobs.size());
  for (std::size_t from = 0; from < jobs.size(); from += step) {
    const std::size_t to = std::min(jobs.size(), from + step);
    TrialBatch done =
        evaluator.evaluate(std::vector<TrialJob>(jobs.begin() + static_cast<std::ptrdiff_t>(from),
                                                 jobs.begin() + static_cast<std::ptrdiff_t>(to)));
    if (done.outcome != BatchOutcome::Complete)
      throw RuntimeFailure("report: the trials were stopped");
    for (TrialResult& r : done.results)
      results.push_back(std::move(r));
    if (progress != nullptr) progress->advance(to - from);
  }
  return results;
}

}  // namespace snakebot::report
