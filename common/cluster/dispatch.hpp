// Batches of jobs dispatched from rank 0 to worker ranks over a Transport: every worker is primed
// with a job (and, with a job ahead, a second one queued behind it, so that it never waits for the
// master between two jobs), then the next job goes to whichever worker replies first. Replies come
// back in request order, matched by job id, whatever the order of arrival, so results never
// depend on the number of ranks or on timing. Dispatcher moves bytes; DispatchEvaluator is the
// BatchEvaluator on top of it (trial jobs encoded and results decoded by
// common/cluster/protocol.hpp).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/cluster/transport.hpp"
#include "common/trial/batch_evaluator.hpp"

namespace snakebot {

// How many jobs a worker holds beyond the one it runs. A job ahead waits in the worker's inbox, so
// the worker starts it as soon as it has replied, without a round trip to the master.
enum class JobAhead : std::uint8_t {
  None,       // one job at a time: the next is sent when the reply comes
  Always,     // one job queued ahead on every worker until the batch runs out
  UntilTail,  // one ahead while at least as many jobs are left to send as there are workers;
              // the last ones go to workers that have nothing (none waits behind a long job)
};

struct DispatchOptions {
  int poll_interval_us = 1000;   // sleep between tests for a reply (µs); keeps the master < 5% CPU
  double reply_timeout_s = 600;  // a worker silent this long on one job is taken for dead (s),
                                 // counted from when the job could start (the previous reply)
  JobAhead job_ahead = JobAhead::UntilTail;
};

// The time the dispatcher's reply timeout and stop-wait reports are measured with: a steady
// clock's now(). Production uses std::chrono::steady_clock::now; tests drive a clock of their own.
using DispatchClock = std::function<std::chrono::steady_clock::time_point()>;

struct DispatchResult {
  BatchOutcome outcome = BatchOutcome::Complete;
  std::vector<std::string> replies;  // replies[i] answers requests[i]; all filled when Complete
};

// Rank 0's side: hands jobs to ranks 1..size-1 of `transport`. Throws RuntimeFailure naming the
// rank when a worker sends no reply within reply_timeout_s, a send fails, or a message has a
// wrong tag, source or job id (a worker answers its jobs in the order it got them).
class Dispatcher {
 public:
  // RuntimeFailure unless `transport` is rank 0 of at least two ranks. `clock` times the reply
  // timeout and the stop-wait reports (the receive slices still wait in real time).
  Dispatcher(Transport& transport, DispatchOptions options,
             DispatchClock clock = std::chrono::steady_clock::now);
  // Tells every worker to exit (see shutdown()).
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  // Runs every request on the workers. Stops early, with outcome Stopped, once stop_requested()
  // is true: no new job is sent, the jobs queued ahead are cancelled (Cancel; the worker answers
  // Skipped for those it has not started) and the running ones are waited for.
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
  class Batch;  // one run()

  Transport& transport_;
  DispatchOptions options_;
  DispatchClock clock_;
  std::uint64_t next_id_ = 0;  // job ids are unique over the dispatcher's life
  bool shut_down_ = false;
  StopWaitListener stop_wait_;
  std::vector<std::optional<ProcessUsage>> usage_;  // by rank; [0] unused
};

// Trials on the worker ranks of `transport` (each worker serving them with worker/
// trial_server.hpp's serve_trials). A malformed reply is an InputError naming the trial.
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
