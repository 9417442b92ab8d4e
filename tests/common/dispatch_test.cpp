// The dispatcher without mpirun: rank 0 of an in-memory network runs a batch in a thread while
// the test plays the workers, step by step, so that the order of events is the test's. Priming,
// "next job to the first worker that replies", replies in request order, the reply timeout, the
// id, tag and send checks, and the stop request.
#include "common/dispatch.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <future>
#include <mutex>
#include <string>
#include <thread>

#include "common/envelope.hpp"
#include "common/errors.hpp"
#include "common/genome_xml.hpp"
#include "common/protocol.hpp"
#include "common/stop_signal.hpp"
#include "support/memory_transport.hpp"

namespace snakebot {
namespace {

using snakebot::testing::MemoryNetwork;
using ::testing::HasSubstr;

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
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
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
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 0.5});
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 4)); });
  // Rank 2 keeps answering; rank 1 never does.
  job_at(net.endpoint(1));
  for (int k = 0; k < 3; ++k) {
    const Envelope j = job_at(net.endpoint(2));
    reply(net.endpoint(2), j, square(j));
  }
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
  Dispatcher d(net.endpoint(0), DispatchOptions{100, 60});
  std::mutex m;
  std::vector<StopWait> told;
  d.set_stop_wait_listener([&](const StopWait& w) {
    std::lock_guard lock(m);
    told.push_back(w);
  });
  request_stop();
  auto batch = std::async(std::launch::async, [&] { return d.run(numbers(0, 10)); });
  const Envelope first = job_at(net.endpoint(1));
  const Envelope second = job_at(net.endpoint(2));
  reply(net.endpoint(1), first, square(first));
  // Rank 2 stays silent past the second report, then answers.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard lock(m);
      if (told.size() == 2) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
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
