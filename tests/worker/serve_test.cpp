// The worker loop over an in-memory transport: it answers jobs with the job's id, ignores other
// tags, skips the jobs not started on Cancel, ends on Stop, and ends when the master is
// unreachable.
#include "worker/serve.hpp"

#include <gtest/gtest.h>

#include <future>
#include <string>

#include "common/base/errors.hpp"
#include "common/cluster/envelope.hpp"
#include "support/memory_transport.hpp"

namespace snakebot {
namespace {

using snakebot::testing::MemoryNetwork;

std::string echo(std::string_view r) {
  return "re:" + std::string(r);
}

Envelope reply_at(Transport& master, MessageTag tag = MessageTag::Reply) {
  std::optional<Message> m = master.receive(5000);
  if (!m) throw std::runtime_error("no reply");
  EXPECT_EQ(m->tag, static_cast<int>(tag));
  EXPECT_EQ(m->source, 1);
  return open(m->bytes, "reply");
}

TEST(ServeJobs, AnswersEachJobWithItsIdUntilStop) {
  MemoryNetwork net(2);
  auto worker = std::async(std::launch::async, [&] { return serve_jobs(net.endpoint(1), echo); });
  Transport& master = net.endpoint(0);
  master.send(1, static_cast<int>(MessageTag::Job), seal(41, "a"));
  master.send(1, 99, "ignored");  // another tag: not a job, no reply
  master.send(1, static_cast<int>(MessageTag::Job), seal(42, "b"));
  const Envelope a = reply_at(master);
  const Envelope b = reply_at(master);
  EXPECT_EQ(a.id, 41u);
  EXPECT_EQ(a.payload, "re:a");
  EXPECT_EQ(b.id, 42u);
  EXPECT_EQ(b.payload, "re:b");
  // A malformed envelope is answered with id 0 and the reason, and the worker goes on.
  master.send(1, static_cast<int>(MessageTag::Job), "no id line");
  const Envelope bad = reply_at(master);
  EXPECT_EQ(bad.id, 0u);
  EXPECT_NE(bad.payload.find("error: job message: malformed message"), std::string::npos);
  master.send(1, static_cast<int>(MessageTag::Stop), "");
  EXPECT_EQ(worker.get(), ServeOutcome::Stopped);
}

// A handler that throws (a bug) is answered with the reason under the job's id: no exception
// leaves the loop, and the worker goes on.
TEST(ServeJobs, AHandlerThatThrowsIsAnsweredWithTheReasonAndTheWorkerGoesOn) {
  MemoryNetwork net(2);
  const RequestHandler broken = [](std::string_view r) -> std::string {
    if (r == "bad") throw InternalError("broken invariant");
    return echo(r);
  };
  auto worker = std::async(std::launch::async, [&] { return serve_jobs(net.endpoint(1), broken); });
  Transport& master = net.endpoint(0);
  master.send(1, static_cast<int>(MessageTag::Job), seal(7, "bad"));
  master.send(1, static_cast<int>(MessageTag::Job), seal(8, "good"));
  const Envelope bad = reply_at(master);
  EXPECT_EQ(bad.id, 7u);
  EXPECT_EQ(bad.payload, "error: broken invariant");
  const Envelope good = reply_at(master);
  EXPECT_EQ(good.id, 8u);
  EXPECT_EQ(good.payload, "re:good");
  master.send(1, static_cast<int>(MessageTag::Stop), "");
  EXPECT_EQ(worker.get(), ServeOutcome::Stopped);
}

// Jobs sent while one runs wait in order; a Cancel then skips those received before it (answered
// Skipped with their id and the worker's usage), not those sent after it.
TEST(ServeJobs, ACancelSkipsTheJobsReceivedAndNotStarted) {
  MemoryNetwork net(2);
  std::promise<void> started;
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  auto worker = std::async(std::launch::async, [&] {
    return serve_jobs(net.endpoint(1), [&](std::string_view r) {
      if (r == "a") {
        started.set_value();
        released.wait();
      }
      return echo(r);
    });
  });
  Transport& master = net.endpoint(0);
  master.send(1, static_cast<int>(MessageTag::Job), seal(1, "a"));
  // Job a runs (the worker's inbox is empty again) before b, the Cancel and c are sent.
  ASSERT_EQ(started.get_future().wait_for(std::chrono::seconds(5)), std::future_status::ready);
  master.send(1, static_cast<int>(MessageTag::Job), seal(2, "b"));
  master.send(1, static_cast<int>(MessageTag::Cancel), "");
  master.send(1, static_cast<int>(MessageTag::Job), seal(3, "c"));
  release.set_value();
  const Envelope a = reply_at(master);
  const Envelope b = reply_at(master, MessageTag::Skipped);
  const Envelope c = reply_at(master);
  EXPECT_EQ(a.payload, "re:a");
  EXPECT_EQ(b.id, 2u);
  EXPECT_EQ(b.payload, "");
  EXPECT_TRUE(b.sender_usage.has_value());
  EXPECT_EQ(c.id, 3u);
  EXPECT_EQ(c.payload, "re:c");
  master.send(1, static_cast<int>(MessageTag::Stop), "");
  EXPECT_EQ(worker.get(), ServeOutcome::Stopped);
}

TEST(ServeJobs, EndsWhenItCannotReply) {
  MemoryNetwork net(2);
  auto worker = std::async(std::launch::async, [&] { return serve_jobs(net.endpoint(1), echo); });
  net.endpoint(0).send(1, static_cast<int>(MessageTag::Job), seal(1, "a"));
  reply_at(net.endpoint(0));
  // The next reply cannot be sent.
  net.mute(1);
  net.endpoint(0).send(1, static_cast<int>(MessageTag::Job), seal(2, "b"));
  EXPECT_EQ(worker.get(), ServeOutcome::LostMaster);
}

}  // namespace
}  // namespace snakebot
