// Batches of jobs dispatched from rank 0 to worker ranks over a Transport: every worker is primed
// with one job, then the next job goes to whichever worker replies first. Replies come back in
// request order, whatever the order of arrival, so results never depend on the number of ranks
// or on timing. Dispatcher moves bytes; DispatchEvaluator is the BatchEvaluator on top of it
// (trial jobs encoded and results decoded by common/protocol.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/batch_evaluator.hpp"
#include "common/transport.hpp"

namespace snakebot {

struct DispatchOptions {
  int poll_interval_us = 1000;   // sleep between tests for a reply (µs); keeps the master < 5% CPU
  double reply_timeout_s = 600;  // a worker silent this long on one job is taken for dead (s)
};

struct DispatchResult {
  BatchOutcome outcome = BatchOutcome::Complete;
  std::vector<std::string> replies;  // replies[i] answers requests[i]; all filled when Complete
};

// Rank 0's side: hands jobs to ranks 1..size-1 of `transport`. Throws RuntimeFailure naming the
// rank when a worker sends no reply within reply_timeout_s, a send fails, or a message has a
// wrong tag, source or job id.
class Dispatcher {
 public:
  // RuntimeFailure unless `transport` is rank 0 of at least two ranks.
  Dispatcher(Transport& transport, DispatchOptions options);
  // Tells every worker to exit (see shutdown()).
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  // Runs every request on the workers. Stops early, with outcome Stopped, once stop_requested()
  // is true: no new job is sent, the ones running are waited for.
  DispatchResult run(const std::vector<std::string>& requests);
  int workers() const { return transport_.size() - 1; }
  // Sends Stop to every worker; idempotent.
  void shutdown();
  // Told when run() waits for running jobs after a stop request (BatchEvaluator's listener).
  void set_stop_wait_listener(StopWaitListener listener) { stop_wait_ = std::move(listener); }
  // What each worker rank reported with its last reply, in rank order (ranks not heard from
  // yet are left out).
  std::vector<RankUsage> worker_usage() const;

 private:
  Transport& transport_;
  DispatchOptions options_;
  std::uint64_t next_id_ = 0;  // job ids are unique over the dispatcher's life
  bool shut_down_ = false;
  StopWaitListener stop_wait_;
  std::vector<std::optional<ProcessUsage>> usage_;  // by rank; [0] unused
};

// Trials on the worker ranks of `transport` (each worker serving them with worker/
// trial_service.hpp's serve_trials). A malformed reply is an InputError naming the trial.
class DispatchEvaluator final : public BatchEvaluator {
 public:
  DispatchEvaluator(Transport& transport, DispatchOptions options)
      : dispatcher_(transport, options), ranks_(transport.size()) {}
  TrialBatch evaluate(const std::vector<TrialJob>& jobs) override;
  int parallelism() const override { return dispatcher_.workers(); }
  int ranks() const override { return ranks_; }
  void set_stop_wait_listener(StopWaitListener listener) override {
    dispatcher_.set_stop_wait_listener(std::move(listener));
  }
  std::vector<RankUsage> worker_usage() const override { return dispatcher_.worker_usage(); }
  // Sends Stop to every worker (also done on destruction).
  void shutdown() { dispatcher_.shutdown(); }

 private:
  Dispatcher dispatcher_;
  int ranks_;
};

}  // namespace snakebot
