#include "common/cluster/dispatch.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <optional>
#include <sstream>
#include <utility>

#include "common/base/errors.hpp"
#include "common/base/stop_signal.hpp"
#include "common/cluster/envelope.hpp"
#include "common/cluster/protocol.hpp"

namespace snakebot {

Dispatcher::Dispatcher(Transport& transport, DispatchOptions options, DispatchClock clock)
    : transport_(transport),
      options_(options),
      clock_(std::move(clock)),
      usage_(static_cast<std::size_t>(std::max(transport.size(), 0))) {
  if (transport_.rank() != 0)
    throw RuntimeFailure("the dispatcher runs on rank 0, not on rank " +
                         std::to_string(transport_.rank()));
  if (transport_.size() < 2) throw RuntimeFailure("the dispatcher needs at least one worker rank");
  if (!clock_) clock_ = std::chrono::steady_clock::now;
}

Dispatcher::~Dispatcher() {
  shutdown();
}

std::vector<RankUsage> Dispatcher::worker_usage() const {
  std::vector<RankUsage> out;
  for (std::size_t rank = 1; rank < usage_.size(); ++rank)
    if (usage_[rank]) out.push_back(RankUsage{static_cast<int>(rank), *usage_[rank]});
  return out;
}

void Dispatcher::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  for (int rank = 1; rank < transport_.size(); ++rank)
    transport_.send(rank, static_cast<int>(MessageTag::Stop), "");
}

// One run() of the dispatcher: the requests, where each job is, and the stop-wait reports.
class Dispatcher::Batch {
 public:
  Batch(Dispatcher& dispatcher, const std::vector<std::string>& requests);
  DispatchResult run();

 private:
  using Clock = std::chrono::steady_clock;
  struct InFlight {
    std::size_t index;
    std::uint64_t id;
  };
  // A worker's jobs in the order it got them (it answers them in that order); the first one
  // runs since `started`: its sending, or the reply to the one before it.
  struct Queue {
    std::deque<InFlight> jobs;
    Clock::time_point started;
  };

  void prime();
  void send_next(int rank);
  bool queue_ahead() const;
  void feed(int rank);
  void check_deadlines() const;
  void cancel_queued();
  void report_stop_wait();
  void tell(double waited) const;
  void take(Message m);
  Queue& queue(int rank) { return queues_[static_cast<std::size_t>(rank)]; }
  const Queue& queue(int rank) const { return queues_[static_cast<std::size_t>(rank)]; }

  Dispatcher& d_;
  const std::vector<std::string>& requests_;
  const int size_;
  const std::size_t workers_;
  DispatchResult result_;
  std::vector<Queue> queues_;  // by rank; [0] unused
  std::size_t next_ = 0;       // the next request to send
  std::size_t done_ = 0;       // requests answered
  std::size_t running_ = 0;    // jobs sent and not answered, queued ones included
  bool cancelled_ = false;
  // A stop request that waits for running jobs is reported when it starts to wait and once more
  // StopWait::kReport later, naming the ranks still out each time.
  Clock::time_point stop_seen_;
  bool reported_start_ = false;
  bool reported_late_ = false;
};

Dispatcher::Batch::Batch(Dispatcher& dispatcher, const std::vector<std::string>& requests)
    : d_(dispatcher),
      requests_(requests),
      size_(dispatcher.transport_.size()),
      workers_(static_cast<std::size_t>(size_ - 1)),
      queues_(static_cast<std::size_t>(size_)) {
  result_.replies.assign(requests.size(), std::string());
}

DispatchResult Dispatcher::run(const std::vector<std::string>& requests) {
  return Batch(*this, requests).run();
}

DispatchResult Dispatcher::Batch::run() {
  prime();
  // Wait for a reply in slices of 0.1 s at most (shorter than the timeout), so that a silent
  // worker is noticed within about one timeout and a stop request within 0.1 s, for its report:
  // mpirun kills every rank one second after its SIGTERM.
  const long slice_ms =
      std::clamp(static_cast<long>(d_.options_.reply_timeout_s * 1000.0), 1L, 100L);
  while (done_ < requests_.size()) {
    if (stop_requested() && running_ == 0) {
      result_.outcome = BatchOutcome::Stopped;
      return std::move(result_);
    }
    cancel_queued();
    report_stop_wait();
    std::optional<Message> m = d_.transport_.receive(slice_ms);
    if (!m) {
      check_deadlines();
      continue;
    }
    take(std::move(*m));
    // Other workers' replies may keep coming while one of them is silent.
    check_deadlines();
  }
  return std::move(result_);
}

// Every worker gets one job, then (job ahead) a second one each, so that the first jobs are
// spread over all workers before any worker gets two.
void Dispatcher::Batch::prime() {
  for (int rank = 1; rank < size_ && next_ < requests_.size(); ++rank)
    send_next(rank);
  for (int rank = 1; rank < size_ && !stop_requested() && queue_ahead(); ++rank)
    send_next(rank);
}

void Dispatcher::Batch::send_next(int rank) {
  const std::uint64_t id = d_.next_id_++;
  if (!d_.transport_.send(rank, static_cast<int>(MessageTag::Job), seal(id, requests_[next_])))
    throw RuntimeFailure("sending a job to worker rank " + std::to_string(rank) + " failed");
  Queue& q = queue(rank);
  if (q.jobs.empty()) q.started = d_.clock_();
  q.jobs.push_back(InFlight{next_, id});
  ++next_;
  ++running_;
}

// Whether a worker that already has a job gets one more behind it.
bool Dispatcher::Batch::queue_ahead() const {
  const std::size_t left = requests_.size() - next_;
  switch (d_.options_.job_ahead) {
    case JobAhead::None:
      return false;
    case JobAhead::Always:
      return left > 0;
    case JobAhead::UntilTail:
      return left >= workers_;
  }
  return false;
}

// Tops `rank` up: a job if it has none, one more behind it when queue_ahead() says so.
void Dispatcher::Batch::feed(int rank) {
  const Queue& q = queue(rank);
  if (stop_requested()) return;
  if (q.jobs.empty() && next_ < requests_.size()) send_next(rank);
  if (q.jobs.size() == 1 && queue_ahead()) send_next(rank);
}

// A worker busy on one job for longer than the reply timeout has died or hangs.
void Dispatcher::Batch::check_deadlines() const {
  const auto now = d_.clock_();
  for (int rank = 1; rank < size_; ++rank) {
    const Queue& q = queue(rank);
    if (!q.jobs.empty() &&
        std::chrono::duration<double>(now - q.started).count() > d_.options_.reply_timeout_s) {
      std::ostringstream os;
      os << "worker rank " << rank << " sent no reply for " << d_.options_.reply_timeout_s
         << " s (job " << q.jobs.front().index << "); it has died or hangs";
      throw RuntimeFailure(os.str());
    }
  }
}

// On a stop request, the jobs queued ahead are not started: a stop waits for about one job.
void Dispatcher::Batch::cancel_queued() {
  if (cancelled_ || !stop_requested()) return;
  cancelled_ = true;
  for (int rank = 1; rank < size_; ++rank)
    if (queue(rank).jobs.size() > 1 &&
        !d_.transport_.send(rank, static_cast<int>(MessageTag::Cancel), ""))
      throw RuntimeFailure("sending a cancel to worker rank " + std::to_string(rank) + " failed");
}

void Dispatcher::Batch::report_stop_wait() {
  if (!stop_requested() || running_ == 0 || reported_late_) return;
  const auto now = d_.clock_();
  if (!reported_start_) {
    reported_start_ = true;
    stop_seen_ = now;
    tell(0);
  } else if (const double waited = std::chrono::duration<double>(now - stop_seen_).count();
             waited >= StopWait::kReport) {
    reported_late_ = true;
    tell(waited);
  }
}

// Tells the stop-wait listener, if any, which ranks still run a job after `waited` seconds.
void Dispatcher::Batch::tell(double waited) const {
  if (!d_.stop_wait_) return;
  StopWait w{{}, waited};
  for (int rank = 1; rank < size_; ++rank)
    if (!queue(rank).jobs.empty()) w.ranks.push_back(rank);
  d_.stop_wait_(w);
}

// A worker's answer to its oldest job (a reply, or Skipped after a Cancel): stored, and the
// worker fed. RuntimeFailure for a wrong tag, source or job id.
void Dispatcher::Batch::take(Message m) {
  const std::string from = "message from rank " + std::to_string(m.source);
  const bool skipped = m.tag == static_cast<int>(MessageTag::Skipped) && cancelled_;
  if ((m.tag != static_cast<int>(MessageTag::Reply) && !skipped) || m.source <= 0 ||
      m.source >= size_)
    throw RuntimeFailure(from + ": unexpected tag " + std::to_string(m.tag));
  Queue& q = queue(m.source);
  // A malformed envelope is an InputError naming the rank.
  Envelope e = open(m.bytes, from);
  if (q.jobs.empty() || q.jobs.front().id != e.id) {
    const bool later =
        std::any_of(q.jobs.begin(), q.jobs.end(), [&](const InFlight& f) { return f.id == e.id; });
    throw RuntimeFailure(
        from + ": reply to job id " + std::to_string(e.id) +
        (later ? " before job id " + std::to_string(q.jobs.front().id) + " sent to it earlier"
               : " that was not sent to it"));
  }
  if (e.sender_usage) d_.usage_[static_cast<std::size_t>(m.source)] = e.sender_usage;
  if (!skipped) {
    result_.replies[q.jobs.front().index] = std::move(e.payload);
    ++done_;
  }
  q.jobs.pop_front();
  q.started = d_.clock_();
  --running_;
  feed(m.source);
}

TrialBatch DispatchEvaluator::evaluate(const std::vector<TrialJob>& jobs) {
  // A job's genome is written here only if the caller did not hand its text over (the evolution
  // does, written once per genome for all its trials).
  std::vector<std::string> requests;
  requests.reserve(jobs.size());
  for (const TrialJob& job : jobs)
    requests.push_back(encode_job(job));
  DispatchResult d = dispatcher_.run(requests);
  TrialBatch batch;
  batch.outcome = d.outcome;
  if (d.outcome == BatchOutcome::Stopped) return batch;
  batch.results.reserve(jobs.size());
  for (std::size_t j = 0; j < d.replies.size(); ++j)
    batch.results.push_back(decode_result(d.replies[j], "reply to trial " + std::to_string(j)));
  return batch;
}

}  // namespace snakebot
