// The dispatcher without mpirun: rank 0 of an in-memory network runs a batch in a thread while
// the test plays the workers, step by step, so that the order of events is the test's. Priming,
// "next job to the first worker that replies", replies in request order, the reply timeout, the
// id, tag and send checks, and the stop request; then the same with a job ahead (JobAhead).
#include "common/cluster/dispatch.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <string>

#include "common/base/errors.hpp"
#include "common/base/stop_signal.hpp"
#include "common/cluster/envelope.hpp"
#include "common/cluster/protocol.hpp"
#include "common/genome/genome_xml.hpp"
#include "support/memory_transport.hpp"

namespace snakebot {
namespace {

using snakebot::testing::MemoryNetwork;
using std::chrono::milliseconds;
using ::testing::HasSubstr;

// How long a test waits for the dispatcher thread to do what it must (a failure past this).
constexpr milliseconds kPatience{10000};

// A DispatchClock the test moves by hand, so that a timeout is a matter of the test's steps,
// not of the machine's speed. The dispatcher reads it when it sends a job to an idle worker,
// takes a reply, checks its deadlines (each receive slice, 0.1 s of real time at most) and
// reports a stop wait: with no message waiting for it, its first reading after a move is a
// deadline check or a stop-wait report at the new time.
class ManualClock {
 public:
  DispatchClock source() {
    return [this] {
      std::lock_guard lock(m_);
      read_ = true;
      was_read_.notify_all();
      return now_;
    };
  }
  // Moves the time on by `by` (0: only forgets the readings so far, for read_since_move()).
  void move(milliseconds by) {
    std::lock_guard lock(m_);
    now_ += by;
    read_ = false;
  }
  // Waits until the dispatcher has read the time since the last move() (kPatience at most).
  [[nodiscard]] bool read_since_move() {
    std::unique_lock lock(m_);
    return was_read_.wait_for(lock, kPatience, [&] { return read_; });
  }

 private:
  std::mutex m_;
  std::condition_variable was_read_;
  std::chrono::steady_clock::time_point now_{};
  bool read_ = true;
};

// Waits until the dispatcher (rank 0 of `net`) has taken every message sent to it and read the
// clock since (its first reading after taking a reply is the reply's time): every reply sent so
// far counts from the clock's present time.
[[nodiscard]] bool settled(MemoryNetwork& net, ManualClock& clock) {
  if (!net.wait_until_drained(0, kPatience)) return false;
  clock.move(milliseconds(0));
  return clock.read_since_move();
}

std::vector<std::string> numbers(int from, int count) {
  std::vector<std::string> r;
  for (int k = from; k < from + count; ++k)
    r.push_back(std::to_string(k));
  return r;
}

// A job a worker endpoint received: its id and payload.
Envelope job_at(Transport& worker) {
  std::optional<Message> m = worker.receive(5000);
  if (!m) throw std::runtime_error("worker rank " + std::to_string(worker.rank()) + ": no job");
  EXPECT_EQ(m->source, 0);
  EXPECT_EQ(m->tag, static_cast<int>(MessageTag::Job));
  return open(m->bytes, "job");
}

void reply(Transport& worker, const Envelope& job, const std::string& text) {
  ASSERT_TRUE(worker.send(0, static_cast<int>(MessageTag::Reply), seal(job.id, text)));
}

Genome sidewinder() {
  return read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml");
}

// The squared number, as a worker would answer.
std::string square(const Envelope& job) {
  const long k = std::stol(job.payload);
  return std::to_string(k * k);
}

TEST(Dispatcher, PrimesEveryWorkerThenGivesTheNextJobToTheFirstThatReplies) {
  MemoryNetwork net(3);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60, JobAhead::None});
  EXPECT_EQ(d.workers(), 2);
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 5)); });
  Transport& w1 = net.endpoint(1);
  Transport& w2 = net.endpoint(2);
  // Priming: job 0 to rank 1, job 1 to rank 2.
  const Envelope j0 = job_at(w1);
  const Envelope j1 = job_at(w2);
  EXPECT_EQ(j0.payload, "0");
  EXPECT_EQ(j1.payload, "1");
  // Rank 2 answers first and gets jobs 2, 3 and 4 while rank 1 still works on job 0.
  reply(w2, j1, square(j1));
  const Envelope j2 = job_at(w2);
  EXPECT_EQ(j2.payload, "2");
  reply(w2, j2, square(j2));
  const Envelope j3 = job_at(w2);
  EXPECT_EQ(j3.payload, "3");
  reply(w2, j3, square(j3));
  const Envelope j4 = job_at(w2);
  EXPECT_EQ(j4.payload, "4");
  reply(w2, j4, square(j4));
  reply(w1, j0, square(j0));
  const DispatchResult r = batch.get();
  ASSERT_EQ(r.outcome, BatchOutcome::Complete);
  // In request order, not in the order of arrival.
  EXPECT_EQ(r.replies, (std::vector<std::string>{"0", "1", "4", "9", "16"}));
  // Job ids stay unique across batches.
  auto second = std::async(std::launch::async, [&] { return d.run(numbers(7, 1)); });
  const Envelope j5 = job_at(w1);
  EXPECT_EQ(j5.id, j4.id + 1);
  reply(w1, j5, square(j5));
  EXPECT_EQ(second.get().replies, (std::vector<std::string>{"49"}));
  EXPECT_FALSE(w2.receive(0).has_value()) << "rank 2 got no job of the one-job batch";
}

TEST(Dispatcher, FewerJobsThanWorkersPrimeOnlyAsManyAndAnEmptyBatchSendsNothing) {
  MemoryNetwork net(4);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
  EXPECT_EQ(d.run({}).outcome, BatchOutcome::Complete);
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(2, 2)); });
  const Envelope a = job_at(net.endpoint(1));
  const Envelope b = job_at(net.endpoint(2));
  reply(net.endpoint(2), b, square(b));
  reply(net.endpoint(1), a, square(a));
  EXPECT_EQ(batch.get().replies, (std::vector<std::string>{"4", "9"}));
  EXPECT_EQ(net.sent(3, static_cast<int>(MessageTag::Job)), 0);
  // Shutting down tells every worker to stop, once.
  d.shutdown();
  d.shutdown();
  for (int rank = 1; rank < 4; ++rank)
    EXPECT_EQ(net.sent(rank, static_cast<int>(MessageTag::Stop)), 1) << rank;
}

// Each reply's usage (serve_jobs sends the worker's) is kept per rank, the latest winning; a
// rank that never replied is left out, and a reply without usage leaves the last one.
TEST(Dispatcher, KeepsWhatEachWorkerLastReportedOfItsUsage) {
  MemoryNetwork net(4);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(1, 4)); });
  const Envelope a = job_at(net.endpoint(1));
  const Envelope b = job_at(net.endpoint(2));
  const Envelope c = job_at(net.endpoint(3));
  ASSERT_TRUE(net.endpoint(1).send(0, static_cast<int>(MessageTag::Reply),
                                   seal(a.id, square(a), ProcessUsage{1.5, 20.25})));
  const Envelope e = job_at(net.endpoint(1));
  ASSERT_TRUE(net.endpoint(1).send(0, static_cast<int>(MessageTag::Reply),
                                   seal(e.id, square(e), ProcessUsage{2.5, 21.0})));
  ASSERT_TRUE(net.endpoint(3).send(0, static_cast<int>(MessageTag::Reply),
                                   seal(c.id, square(c), ProcessUsage{0.5, 19.0})));
  reply(net.endpoint(2), b, square(b));
  EXPECT_EQ(batch.get().replies, (std::vector<std::string>{"1", "4", "9", "16"}));
  EXPECT_EQ(d.worker_usage(),
            (std::vector<RankUsage>{{1, ProcessUsage{2.5, 21.0}}, {3, ProcessUsage{0.5, 19.0}}}));
}

TEST(Dispatcher, ASilentWorkerIsARuntimeFailureNamingItsRank) {
  MemoryNetwork net(3);
  ManualClock clock;
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 0.5, JobAhead::None}, clock.source());
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 4)); });
  // Rank 2 keeps answering; rank 1 never does.
  job_at(net.endpoint(1));
  for (int k = 0; k < 3; ++k) {
    const Envelope j = job_at(net.endpoint(2));
    reply(net.endpoint(2), j, square(j));
  }
  // 0.4 s on, rank 1 is still within its time: a deadline check passes, and the next one too.
  ASSERT_TRUE(settled(net, clock));
  clock.move(milliseconds(400));
  ASSERT_TRUE(clock.read_since_move());
  ASSERT_TRUE(settled(net, clock));
  EXPECT_EQ(batch.wait_for(milliseconds(0)), std::future_status::timeout);
  clock.move(milliseconds(200));
  try {
    batch.get();
    ADD_FAILURE() << "no failure";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("worker rank 1 sent no reply for 0.5 s (job 0)"));
  }
}

TEST(Dispatcher, AReplyWithAnotherJobsIdIsARuntimeFailure) {
  MemoryNetwork net(3);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 2)); });
  const Envelope j0 = job_at(net.endpoint(1));
  job_at(net.endpoint(2));
  // Rank 2 answers rank 1's job.
  reply(net.endpoint(2), j0, "0");
  try {
    batch.get();
    ADD_FAILURE() << "no failure";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("message from rank 2: reply to job id " +
                                    std::to_string(j0.id) + " that was not sent to it"));
  }
}

TEST(Dispatcher, AnUnexpectedTagOrAMalformedEnvelopeIsRefusedNamingTheRank) {
  {
    MemoryNetwork net(2);
    Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
    auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 1)); });
    const Envelope j = job_at(net.endpoint(1));
    net.endpoint(1).send(0, static_cast<int>(MessageTag::Job), seal(j.id, "0"));
    EXPECT_THROW(
        {
          try {
            batch.get();
          } catch (const RuntimeFailure& e) {
            EXPECT_THAT(e.what(), HasSubstr("message from rank 1: unexpected tag 1"));
            throw;
          }
        },
        RuntimeFailure);
  }
  {
    MemoryNetwork net(2);
    Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
    auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 1)); });
    job_at(net.endpoint(1));
    net.endpoint(1).send(0, static_cast<int>(MessageTag::Reply), "no id line");
    EXPECT_THROW(
        {
          try {
            batch.get();
          } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr("message from rank 1: malformed message"));
            throw;
          }
        },
        InputError);
  }
}

TEST(Dispatcher, AFailedSendIsARuntimeFailureNamingTheRank) {
  MemoryNetwork net(3);
  net.cut_off(2);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
  try {
    d.run(numbers(0, 3));
    ADD_FAILURE() << "no failure";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("sending a job to worker rank 2 failed"));
  }
}

TEST(Dispatcher, NeedsRankZeroAndAWorker) {
  MemoryNetwork one(1);
  EXPECT_THROW(Dispatcher(one.endpoint(0), DispatchOptions{}), RuntimeFailure);
  MemoryNetwork two(2);
  EXPECT_THROW(Dispatcher(two.endpoint(1), DispatchOptions{}), RuntimeFailure);
}

TEST(Dispatcher, AStopRequestSendsNoNewJobButWaitsForTheRunningOnes) {
  MemoryNetwork net(3);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
  request_stop();
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 10)); });
  // The two primed jobs are answered, nothing more is sent.
  for (int rank : {1, 2}) {
    const Envelope j = job_at(net.endpoint(rank));
    reply(net.endpoint(rank), j, square(j));
  }
  const DispatchResult r = batch.get();
  clear_stop_request();
  EXPECT_EQ(r.outcome, BatchOutcome::Stopped);
  EXPECT_EQ(r.replies[0], "0");
  EXPECT_EQ(r.replies[1], "1");
  EXPECT_EQ(net.sent(1, static_cast<int>(MessageTag::Job)) +
                net.sent(2, static_cast<int>(MessageTag::Job)),
            2);
}

// A stop that waits says so at once, naming the ranks whose job is out, and again after
// StopWait::kReport naming those still silent (a dead worker never answers).
TEST(Dispatcher, AStopThatWaitsNamesTheRanksStillOutAtOnceAndAgainLater) {
  MemoryNetwork net(3);
  ManualClock clock;
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60}, clock.source());
  std::mutex m;
  std::condition_variable changed;
  std::vector<StopWait> told;
  d.set_stop_wait_listener([&](const StopWait& w) {
    std::lock_guard lock(m);
    told.push_back(w);
    changed.notify_all();
  });
  const auto reports = [&](std::size_t n) {
    std::unique_lock lock(m);
    return changed.wait_for(lock, kPatience, [&] { return told.size() >= n; });
  };
  request_stop();
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 10)); });
  const Envelope first = job_at(net.endpoint(1));
  const Envelope second = job_at(net.endpoint(2));
  ASSERT_TRUE(reports(1));
  reply(net.endpoint(1), first, square(first));
  ASSERT_TRUE(settled(net, clock));
  // Just short of StopWait::kReport nothing more is said; at kReport, rank 2 (silent) is named.
  // Each turn of the dispatcher's loop reads the time for the report, then for the deadlines:
  // two readings after the move include a report check at the new time.
  clock.move(milliseconds(static_cast<long>(StopWait::kReport * 1000)) - milliseconds(1));
  ASSERT_TRUE(settled(net, clock));
  ASSERT_TRUE(settled(net, clock));
  {
    std::lock_guard lock(m);
    EXPECT_EQ(told.size(), 1u);
  }
  clock.move(milliseconds(1));
  ASSERT_TRUE(reports(2));
  reply(net.endpoint(2), second, square(second));
  const DispatchResult r = batch.get();
  clear_stop_request();
  EXPECT_EQ(r.outcome, BatchOutcome::Stopped);
  ASSERT_EQ(told.size(), 2u);
  EXPECT_EQ(told[0].waited_s, 0);
  EXPECT_THAT(told[0].ranks, ::testing::ElementsAre(1, 2));
  EXPECT_GE(told[1].waited_s, StopWait::kReport);
  EXPECT_THAT(told[1].ranks, ::testing::ElementsAre(2));
}

// A message of `tag` (no job) a worker endpoint received.
void expect_message(Transport& worker, MessageTag tag) {
  std::optional<Message> m = worker.receive(5000);
  ASSERT_TRUE(m.has_value()) << "worker rank " << worker.rank() << ": nothing received";
  EXPECT_EQ(m->tag, static_cast<int>(tag));
}

// UntilTail: two jobs per worker while at least as many jobs are left to send as there are
// workers, then a job only to a worker that has none.
TEST(DispatcherJobAhead, KeepsAJobQueuedOnEveryWorkerUntilTheTailThenFeedsOnlyIdleOnes) {
  MemoryNetwork net(3);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60, JobAhead::UntilTail});
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 8)); });
  Transport& w1 = net.endpoint(1);
  Transport& w2 = net.endpoint(2);
  // One job to each worker first, then a second one each.
  const Envelope j0 = job_at(w1);
  const Envelope j2 = job_at(w1);
  const Envelope j1 = job_at(w2);
  const Envelope j3 = job_at(w2);
  EXPECT_EQ(j0.payload + j1.payload + j2.payload + j3.payload, "0123");
  // Rank 2 answers; each reply while 4, 3 and 2 jobs are left brings it one more.
  reply(w2, j1, square(j1));
  const Envelope j4 = job_at(w2);
  reply(w2, j3, square(j3));
  const Envelope j5 = job_at(w2);
  reply(w2, j4, square(j4));
  const Envelope j6 = job_at(w2);
  EXPECT_EQ(j4.payload + j5.payload + j6.payload, "456");
  // One job left, two workers: rank 2, still running job 6, gets nothing more; job 7 goes to the
  // first worker with nothing to do.
  reply(w2, j5, square(j5));
  reply(w1, j0, square(j0));
  reply(w1, j2, square(j2));
  const Envelope j7 = job_at(w1);
  EXPECT_EQ(j7.payload, "7");
  // Job 7 went out after the dispatcher took rank 2's reply (replies are taken in order).
  EXPECT_FALSE(w2.receive(0).has_value()) << "job 7 was queued behind job 6";
  reply(w1, j7, square(j7));
  reply(w2, j6, square(j6));
  const DispatchResult r = batch.get();
  ASSERT_EQ(r.outcome, BatchOutcome::Complete);
  EXPECT_EQ(r.replies, (std::vector<std::string>{"0", "1", "4", "9", "16", "25", "36", "49"}));
  EXPECT_EQ(net.sent(1, static_cast<int>(MessageTag::Job)), 3);
  EXPECT_EQ(net.sent(2, static_cast<int>(MessageTag::Job)), 5);
}

// Always: a job queued ahead until the batch runs out, the last ones included.
TEST(DispatcherJobAhead, AlwaysQueuesTheLastJobsToo) {
  MemoryNetwork net(3);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60, JobAhead::Always});
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 5)); });
  Transport& w1 = net.endpoint(1);
  Transport& w2 = net.endpoint(2);
  const Envelope j0 = job_at(w1);
  const Envelope j2 = job_at(w1);
  const Envelope j1 = job_at(w2);
  const Envelope j3 = job_at(w2);
  reply(w2, j1, square(j1));
  // One job left and rank 2 still has job 3: job 4 is queued behind it all the same.
  const Envelope j4 = job_at(w2);
  EXPECT_EQ(j4.payload, "4");
  for (const Envelope* j : {&j3, &j4})
    reply(w2, *j, square(*j));
  for (const Envelope* j : {&j0, &j2})
    reply(w1, *j, square(*j));
  EXPECT_EQ(batch.get().replies, (std::vector<std::string>{"0", "1", "4", "9", "16"}));
}

// One worker gets both jobs at once; the second may run from the first reply on, so its reply
// timeout counts from there: 0.6 s per job is within a 1 s timeout though the batch takes 1.2 s,
// and the third job (sent at 0.6 s) times out 1 s after the second reply, not after its sending.
TEST(DispatcherJobAhead, AQueuedJobsReplyTimeoutCountsFromThePreviousReply) {
  MemoryNetwork net(2);
  ManualClock clock;
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 1.0, JobAhead::UntilTail}, clock.source());
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(2, 3)); });
  Transport& w = net.endpoint(1);
  const Envelope a = job_at(w);
  const Envelope b = job_at(w);
  // t = 0.6 s: a deadline check passes (job 0 has run 0.6 s).
  clock.move(milliseconds(600));
  ASSERT_TRUE(clock.read_since_move());
  reply(w, a, square(a));
  const Envelope c = job_at(w);
  EXPECT_EQ(c.payload, "4");
  // t = 1.2 s: job 1 was sent 1.2 s ago but could start only at the reply, 0.6 s ago.
  clock.move(milliseconds(600));
  ASSERT_TRUE(clock.read_since_move());
  ASSERT_TRUE(settled(net, clock)) << "the dispatcher stopped at t = 1.2 s";
  reply(w, b, square(b));
  ASSERT_TRUE(settled(net, clock));
  // t = 2.1 s: job 2 was sent 1.5 s ago, 0.9 s after the reply before it: still in time.
  clock.move(milliseconds(900));
  ASSERT_TRUE(clock.read_since_move());
  ASSERT_TRUE(settled(net, clock)) << "the dispatcher stopped at t = 2.1 s";
  EXPECT_EQ(batch.wait_for(milliseconds(0)), std::future_status::timeout);
  // t = 2.3 s: job 2 (the third) is never answered: the timeout names it.
  clock.move(milliseconds(200));
  try {
    batch.get();
    ADD_FAILURE() << "no failure";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("worker rank 1 sent no reply for 1 s (job 2)"));
  }
}

TEST(DispatcherJobAhead, AReplyOutOfTheOrderOfSendingIsARuntimeFailure) {
  MemoryNetwork net(2);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60, JobAhead::UntilTail});
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 2)); });
  const Envelope a = job_at(net.endpoint(1));
  const Envelope b = job_at(net.endpoint(1));
  reply(net.endpoint(1), b, "1");
  try {
    batch.get();
    ADD_FAILURE() << "no failure";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("message from rank 1: reply to job id " + std::to_string(b.id) +
                          " before job id " + std::to_string(a.id) + " sent to it earlier"));
  }
}

// A stop request cancels the jobs queued ahead (each worker answers Skipped for those it has not
// started) and waits only for the running ones; a Skipped is refused when nothing was cancelled.
TEST(DispatcherJobAhead, AStopCancelsTheQueuedJobsAndWaitsForTheRunningOnes) {
  MemoryNetwork net(3);
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60, JobAhead::UntilTail});
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 10)); });
  std::vector<Envelope> running;
  std::vector<Envelope> queued;
  for (int rank : {1, 2}) {
    running.push_back(job_at(net.endpoint(rank)));
    queued.push_back(job_at(net.endpoint(rank)));
  }
  request_stop();
  for (int rank : {1, 2}) {
    expect_message(net.endpoint(rank), MessageTag::Cancel);
    Transport& w = net.endpoint(rank);
    const Envelope& j = running[static_cast<std::size_t>(rank - 1)];
    reply(w, j, square(j));
    ASSERT_TRUE(w.send(0, static_cast<int>(MessageTag::Skipped),
                       seal(queued[static_cast<std::size_t>(rank - 1)].id, "")));
  }
  const DispatchResult r = batch.get();
  clear_stop_request();
  EXPECT_EQ(r.outcome, BatchOutcome::Stopped);
  EXPECT_EQ(r.replies[0], "0");
  EXPECT_EQ(r.replies[1], "1");
  EXPECT_EQ(r.replies[2], "");
  EXPECT_EQ(r.replies[3], "");
  for (int rank : {1, 2}) {
    EXPECT_EQ(net.sent(rank, static_cast<int>(MessageTag::Job)), 2) << rank;
    EXPECT_EQ(net.sent(rank, static_cast<int>(MessageTag::Cancel)), 1) << rank;
  }
  // The next batch starts afresh; a Skipped nobody asked for is an unexpected tag.
  auto next = std::async(std::launch::async, [&] { return d.run(numbers(0, 1)); });
  const Envelope j = job_at(net.endpoint(1));
  ASSERT_TRUE(net.endpoint(1).send(0, static_cast<int>(MessageTag::Skipped), seal(j.id, "")));
  try {
    next.get();
    ADD_FAILURE() << "no failure";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("message from rank 1: unexpected tag 5"));
  }
}

TEST(DispatchEvaluator, EncodesJobsAndDecodesResultsInJobOrder) {
  MemoryNetwork net(2);
  DispatchEvaluator evaluator(net.endpoint(0), DispatchOptions{100, 60});
  EXPECT_EQ(evaluator.parallelism(), 1);
  EXPECT_EQ(evaluator.ranks(), 2);
  const Genome g = sidewinder();
  const std::vector<TrialJob> jobs = {
      {&g, TrialSpec{SceneSpec{SceneKind::Plain, Terrain::Smooth, 1}, 5}},
      {&g, TrialSpec{SceneSpec{SceneKind::Corridor, Terrain::Rough, 9}, 6}}};
  auto batch = std::async(std::launch::async, [&] { return evaluator.evaluate(jobs); });
  for (int k = 0; k < 2; ++k) {
    const Envelope j = job_at(net.endpoint(1));
    const TrialRequest q = decode_request(j.payload, "job");
    TrialResult r;
    r.fitness = static_cast<double>(q.spec.trial_seed) + 0.25;
    r.status = q.spec.scene.kind == SceneKind::Corridor ? TrialStatus::Escaped : TrialStatus::Ok;
    reply(net.endpoint(1), j, encode_result(r));
  }
  const TrialBatch out = batch.get();
  ASSERT_EQ(out.results.size(), 2u);
  EXPECT_EQ(out.results[0].fitness, 5.25);
  EXPECT_EQ(out.results[1].fitness, 6.25);
  EXPECT_EQ(out.results[1].status, TrialStatus::Escaped);
}

TEST(DispatchEvaluator, AMalformedResultIsAnInputErrorNamingTheTrial) {
  MemoryNetwork net(2);
  DispatchEvaluator evaluator(net.endpoint(0), DispatchOptions{100, 60});
  const Genome g = sidewinder();
  auto batch = std::async(std::launch::async, [&] {
    return evaluator.evaluate({TrialJob{&g, TrialSpec{}}});
  });
  const Envelope j = job_at(net.endpoint(1));
  reply(net.endpoint(1), j, "result status=ok");
  try {
    batch.get();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("reply to trial 0"));
  }
}

}  // namespace
}  // namespace snakebot
