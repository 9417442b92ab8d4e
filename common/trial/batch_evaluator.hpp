// The one way trials are run in batches (pagmo's "batch fitness evaluator"): trial jobs in, trial
// results out, in the same order. Implementations: in this process
// (worker/in_process_evaluator.hpp's InProcessEvaluator), on worker ranks over a Transport
// (common/cluster/dispatch.hpp's DispatchEvaluator), and the report's mix of both
// (report/served_evaluator.hpp). The evolution, `eval`, `replay` and the report all run their
// trials through it; a result never depends on which implementation ran it, nor on the number of
// ranks.
//
// A job may carry its own simulation settings (TrialJob::def): the report and `eval --run` re-run
// each genome with the SimDef of the run that evolved it. InProcessEvaluator runs any SimDef; the
// worker ranks behind a DispatchEvaluator serve the one they were started with, so a job with
// other settings must not reach it: report/served_evaluator.hpp sends those to this process.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/base/process_usage.hpp"
#include "common/genome/genome.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_result.hpp"
#include "common/trial/trial_spec.hpp"

namespace snakebot {

// One trial: a genome (alive for the call) in a scene with a trial seed. The genome rules are the
// evaluator's; so are the simulation settings unless the job names its own.
struct TrialJob {
  const Genome* genome = nullptr;
  TrialSpec trial;
  const SimDef* def = nullptr;  // the settings to run it with (alive for the call); null: the
                                // evaluator's
  // The genome as genome_to_xml(*genome) writes it (alive for the call), if the caller has it
  // already: an evaluator that sends genomes sends this text instead of writing it again. Null:
  // written when needed. Never a different genome's text.
  const std::string* genome_xml = nullptr;
};

enum class BatchOutcome : std::uint8_t { Complete, Stopped };

struct TrialBatch {
  BatchOutcome outcome = BatchOutcome::Complete;
  std::vector<TrialResult> results;  // results[i] of jobs[i]; all of them when Complete
};

// A stop request waiting for trials still running on worker ranks (their replies are awaited):
// which ranks, and for how long so far.
struct StopWait {
  std::vector<int> ranks;  // the worker ranks whose trial has not come back
  double waited_s = 0;     // since the stop request was noticed, s
  // When the second report comes: long after any trial of the paper's size (about 0.1 s of CPU),
  // before mpirun's SIGKILL (1 s after its SIGTERM, Open MPI's odls_base_sigkill_timeout).
  static constexpr double kReport = 0.5;
};
using StopWaitListener = std::function<void(const StopWait&)>;

// A worker rank's process use, as it last reported it (with its last reply).
struct RankUsage {
  int rank = 0;
  ProcessUsage usage;
  bool operator==(const RankUsage&) const = default;
};

class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  // Runs every job. Stops early, with outcome Stopped, once stop_requested() is true: no new job
  // is started, the ones running are waited for. A trial that cannot run (a genome that breaks
  // the evaluator's rules) gives status Error, not an exception.
  virtual TrialBatch evaluate(const std::vector<TrialJob>& jobs) = 0;
  // How many trials run at the same time.
  virtual int parallelism() const = 0;
  // How many processes take part (the master included).
  virtual int ranks() const = 0;
  // Who is told when a stop request has to wait for running trials: when it starts to wait, and
  // once more if some are still out StopWait::kReport seconds later (a rank that died never
  // answers, and mpirun ends the job a second after it noticed). Evaluators that finish their one
  // running trial before they look at the stop request never wait, and ignore it.
  virtual void set_stop_wait_listener(StopWaitListener listener) { (void)listener; }
  // The worker ranks' CPU time and peak memory, in rank order, of those that have replied (none
  // for an evaluator that runs trials in this process: the caller's own use covers them).
  virtual std::vector<RankUsage> worker_usage() const { return {}; }
};

}  // namespace snakebot
