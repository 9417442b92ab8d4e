// The in-process BatchEvaluator: trials run one after the other in this process (one rank, or
// the report's and eval's runs with settings of their own). Never throws for a genome that breaks
// the rules: it becomes a result with status error, as on a worker rank.
#pragma once

#include <memory>
#include <vector>

#include "common/genome/genome_rules.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "common/trial/sim_def.hpp"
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

}  // namespace snakebot
