// Trials served by the simulation: the in-process BatchEvaluator (one rank, or the report's runs
// with settings of their own), a worker's answer to one trial request, and the worker ranks'
// loop serving trial requests. Never throws for a bad request or genome: it becomes a result
// with status error.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/cluster/transport.hpp"
#include "common/genome/genome_rules.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "common/trial/sim_def.hpp"
#include "worker/serve.hpp"
#include "worker/trial.hpp"

namespace snakebot {

// Runs every job in this process, one after the other, with the simulation `def` (or the job's
// own, TrialJob::def: one TrialRunner per SimDef met, kept). A genome breaking `rules` gives
// status Error, as on a worker rank (which reads it with the same rules).
class InProcessEvaluator final : public BatchEvaluator {
 public:
  InProcessEvaluator(const SimDef& def, GenomeRules rules) : runner_(def), rules_(rules) {}
  TrialBatch evaluate(const std::vector<TrialJob>& jobs) override;
  int parallelism() const override { return 1; }
  int ranks() const override { return 1; }

 private:
  TrialRunner& runner_for(const TrialJob& job);

  TrialRunner runner_;
  GenomeRules rules_;
  std::vector<std::unique_ptr<TrialRunner>> other_runners_;  // of the jobs' other SimDefs
};

// Decodes a request, reads and checks its genome with `rules`, runs the trial, encodes the
// result. A bad request or genome (InputError) is encoded as a result with status Error.
std::string handle_trial_request(std::string_view request, TrialRunner& runner,
                                 const GenomeRules& rules);

// A worker rank's life: serves trial requests from rank 0 of `transport` with the simulation
// `def` and genome `rules` until the master's Stop.
ServeOutcome serve_trials(Transport& transport, const SimDef& def, const GenomeRules& rules);

}  // namespace snakebot
