// How the report runs its trials. Each genome runs with the SimDef of the run that evolved it,
// carried by its job (TrialJob::def). Under `snakebot report` the cluster's worker ranks serve one
// SimDef, that of the experiment's runs: ServedEvaluator sends the jobs with it to the cluster's
// BatchEvaluator (all at once, so that mpirun spreads them) and runs the others in this process.
// It is itself a BatchEvaluator, so the report, `eval --run` and `replay --run` all take one
// (an InProcessEvaluator when there is no cluster).
#pragma once

#include <memory>
#include <vector>

#include "common/trial/batch_evaluator.hpp"
#include "common/trial/sim_def.hpp"
#include "report/progress.hpp"

namespace snakebot::report {

class ServedEvaluator final : public BatchEvaluator {
 public:
  // `cluster` (which must outlive this object) runs the jobs with the SimDef `served`, or none;
  // the others run here, their genomes checked with best_genome_rules() (report/run_trials.hpp).
  ServedEvaluator(BatchEvaluator& cluster, const SimDef& served);
  TrialBatch evaluate(const std::vector<TrialJob>& jobs) override;
  int parallelism() const override { return cluster_.parallelism(); }
  int ranks() const override { return cluster_.ranks(); }

 private:
  BatchEvaluator& cluster_;
  SimDef served_;
  std::unique_ptr<BatchEvaluator> here_;  // worker/in_process_evaluator.hpp's InProcessEvaluator
};

// The results of `jobs` through `evaluator`, in the order of `jobs`. RuntimeFailure if the trials
// were stopped. With `progress`: "report: N trials on P job slot(s)" said first, then the jobs go
// in batches of 16 per job slot when the progress line is shown, each counted on it.
std::vector<TrialResult> evaluate_all(BatchEvaluator& evaluator, const std::vector<TrialJob>& jobs,
                                      const Feedback& feedback = {}, Progress* progress = nullptr);

}  // namespace snakebot::report
