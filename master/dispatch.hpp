// Running batches of independent jobs (one job = one trial): in this process, or dynamically
// dispatched to MPI worker ranks. Replies come back in request order, whatever the order of
// arrival, so results never depend on the number of ranks or on timing.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace snakebot {

enum class BatchOutcome { Complete, Stopped };

struct BatchResult {
  BatchOutcome outcome = BatchOutcome::Complete;
  std::vector<std::string> replies;  // replies[i] answers requests[i]; all filled when Complete
};

class JobRunner {
 public:
  virtual ~JobRunner() = default;
  // Runs every request. Stops early, with outcome Stopped, once stop_requested() is true:
  // no new job is started, the ones running are waited for.
  virtual BatchResult run(const std::vector<std::string>& requests) = 0;
  // How many jobs run at the same time.
  virtual int parallelism() const = 0;
  // How many processes take part (the master included).
  virtual int ranks() const = 0;
};

// The handler turns a request into its reply; it must not throw (it reports errors in the reply).
using JobHandler = std::function<std::string(std::string_view request)>;

// One rank: the master runs every job itself.
class InProcessRunner final : public JobRunner {
 public:
  explicit InProcessRunner(JobHandler handler) : handler_(std::move(handler)) {}
  BatchResult run(const std::vector<std::string>& requests) override;
  int parallelism() const override { return 1; }
  int ranks() const override { return 1; }

 private:
  JobHandler handler_;
};

struct DispatchOptions {
  int poll_interval_us = 1000;   // sleep between tests for a reply (µs); keeps the master < 5% CPU
  double reply_timeout_s = 600;  // a worker silent this long on one job is taken for dead (s)
};

// Rank 0 of MPI_COMM_WORLD hands jobs to ranks 1..size-1, the next job to whichever worker
// replies first. Throws RuntimeFailure naming the rank when a worker stops answering.
class MpiDispatcher final : public JobRunner {
 public:
  MpiDispatcher(int world_size, DispatchOptions options);
  // Tells every worker to exit (see shutdown()).
  ~MpiDispatcher() override;
  BatchResult run(const std::vector<std::string>& requests) override;
  int parallelism() const override { return world_size_ - 1; }
  int ranks() const override { return world_size_; }
  // Sends Stop to every worker; idempotent.
  void shutdown();

 private:
  int world_size_;
  DispatchOptions options_;
  std::uint64_t next_id_ = 0;  // job ids are unique over the dispatcher's life
  bool shut_down_ = false;
};

}  // namespace snakebot
