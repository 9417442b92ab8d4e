#include "common/dispatch.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <optional>
#include <sstream>
#include <utility>

#include "common/envelope.hpp"
#include "common/errors.hpp"
#include "common/protocol.hpp"
#include "common/stop_signal.hpp"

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

DispatchResult Dispatcher::run(const std::vector<std::string>& requests) {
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
  const int size = transport_.size();
  const std::size_t workers = static_cast<std::size_t>(size - 1);
  DispatchResult result;
  result.replies.assign(requests.size(), std::string());
  std::vector<Queue> queues(static_cast<std::size_t>(size));
  std::size_t next = 0;
  std::size_t done = 0;
  std::size_t running = 0;  // jobs sent and not answered, queued ones included
  bool cancelled = false;

  const auto send_next = [&](int rank) {
    const std::uint64_t id = next_id_++;
    if (!transport_.send(rank, static_cast<int>(MessageTag::Job), seal(id, requests[next])))
      throw RuntimeFailure("sending a job to worker rank " + std::to_string(rank) + " failed");
    Queue& q = queues[static_cast<std::size_t>(rank)];
    if (q.jobs.empty()) q.started = clock_();
    q.jobs.push_back(InFlight{next, id});
    ++next;
    ++running;
  };
  // Whether a worker that already has a job gets one more behind it.
  const auto queue_ahead = [&] {
    const std::size_t left = requests.size() - next;
    switch (options_.job_ahead) {
      case JobAhead::None:
        return false;
      case JobAhead::Always:
        return left > 0;
      case JobAhead::UntilTail:
        return left >= workers;
    }
    return false;
  };
  // Tops `rank` up: a job if it has none, one more behind it when queue_ahead() says so.
  const auto feed = [&](int rank) {
    const Queue& q = queues[static_cast<std::size_t>(rank)];
    if (stop_requested()) return;
    if (q.jobs.empty() && next < requests.size()) send_next(rank);
    if (q.jobs.size() == 1 && queue_ahead()) send_next(rank);
  };
  // A worker busy on one job for longer than the reply timeout has died or hangs.
  const auto check_deadlines = [&] {
    const auto now = clock_();
    for (int rank = 1; rank < size; ++rank) {
      const Queue& q = queues[static_cast<std::size_t>(rank)];
      if (!q.jobs.empty() &&
          std::chrono::duration<double>(now - q.started).count() > options_.reply_timeout_s) {
        std::ostringstream os;
        os << "worker rank " << rank << " sent no reply for " << options_.reply_timeout_s
           << " s (job " << q.jobs.front().index << "); it has died or hangs";
        throw RuntimeFailure(os.str());
      }
    }
  };
  // On a stop request, the jobs queued ahead are not started: a stop waits for about one job.
  const auto cancel_queued = [&] {
    if (cancelled || !stop_requested()) return;
    cancelled = true;
    for (int rank = 1; rank < size; ++rank)
      if (queues[static_cast<std::size_t>(rank)].jobs.size() > 1 &&
          !transport_.send(rank, static_cast<int>(MessageTag::Cancel), ""))
        throw RuntimeFailure("sending a cancel to worker rank " + std::to_string(rank) + " failed");
  };

  // A stop request that waits for running jobs is reported when it starts to wait and once more
  // StopWait::kReport later, naming the ranks still out each time.
  Clock::time_point stop_seen;
  bool reported_start = false;
  bool reported_late = false;
  const auto tell = [&](double waited) {
    if (!stop_wait_) return;
    StopWait w{{}, waited};
    for (int rank = 1; rank < size; ++rank)
      if (!queues[static_cast<std::size_t>(rank)].jobs.empty()) w.ranks.push_back(rank);
    stop_wait_(w);
  };
  const auto report_stop_wait = [&] {
    if (!stop_requested() || running == 0 || reported_late) return;
    const auto now = clock_();
    if (!reported_start) {
      reported_start = true;
      stop_seen = now;
      tell(0);
    } else if (const double waited = std::chrono::duration<double>(now - stop_seen).count();
               waited >= StopWait::kReport) {
      reported_late = true;
      tell(waited);
    }
  };

  // Prime every worker with one job, then (job ahead) a second one each, so that the first jobs
  // are spread over all workers before any worker gets two.
  for (int rank = 1; rank < size && next < requests.size(); ++rank)
    send_next(rank);
  for (int rank = 1; rank < size && !stop_requested() && queue_ahead(); ++rank)
    send_next(rank);
  // Wait for a reply in slices of 0.1 s at most (shorter than the timeout), so that a silent
  // worker is noticed within about one timeout and a stop request within 0.1 s, for its report:
  // mpirun kills every rank one second after its SIGTERM.
  const long slice_ms = std::clamp(static_cast<long>(options_.reply_timeout_s * 1000.0), 1L, 100L);
  while (done < requests.size()) {
    if (stop_requested() && running == 0) {
      result.outcome = BatchOutcome::Stopped;
      return result;
    }
    cancel_queued();
    report_stop_wait();
    std::optional<Message> m = transport_.receive(slice_ms);
    if (!m) {
      check_deadlines();
      continue;
    }
    const std::string from = "message from rank " + std::to_string(m->source);
    const bool skipped = m->tag == static_cast<int>(MessageTag::Skipped) && cancelled;
    if ((m->tag != static_cast<int>(MessageTag::Reply) && !skipped) || m->source <= 0 ||
        m->source >= size)
      throw RuntimeFailure(from + ": unexpected tag " + std::to_string(m->tag));
    Queue& q = queues[static_cast<std::size_t>(m->source)];
    // A malformed envelope is an InputError naming the rank.
    Envelope e = open(m->bytes, from);
    if (q.jobs.empty() || q.jobs.front().id != e.id) {
      const bool later = std::any_of(q.jobs.begin(), q.jobs.end(),
                                     [&](const InFlight& f) { return f.id == e.id; });
      throw RuntimeFailure(
          from + ": reply to job id " + std::to_string(e.id) +
          (later ? " before job id " + std::to_string(q.jobs.front().id) + " sent to it earlier"
                 : " that was not sent to it"));
    }
    if (e.sender_usage) usage_[static_cast<std::size_t>(m->source)] = e.sender_usage;
    if (!skipped) {
      result.replies[q.jobs.front().index] = std::move(e.payload);
      ++done;
    }
    q.jobs.pop_front();
    q.started = clock_();
    --running;
    feed(m->source);
    // Other workers' replies may keep coming while one of them is silent.
    check_deadlines();
  }
  return result;
}

TrialBatch DispatchEvaluator::evaluate(const std::vector<TrialJob>& jobs) {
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
