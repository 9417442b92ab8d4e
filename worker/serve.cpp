#include "worker/serve.hpp"

#include <deque>
#include <optional>

#include "common/base/errors.hpp"
#include "common/base/process_usage.hpp"
#include "common/cluster/envelope.hpp"

namespace snakebot {

namespace {

// A job's id and the reply it gets.
struct Answer {
  std::uint64_t id = 0;
  std::string reply;
};

// Opens the envelope of job message `m` and, when `handler` is given, answers its payload. The
// serve loop's one catch, as no exception may cross a transport call: a failure becomes the reply
// "error: <what>", and a malformed envelope gets id 0 (the master rejects that and names this
// rank).
Answer answer(const Message& m, const RequestHandler* handler) {
  Answer a;
  try {
    Envelope e = open(m.bytes, "job message");
    a.id = e.id;
    if (handler != nullptr) a.reply = (*handler)(e.payload);
  } catch (const std::exception& ex) {
    a.reply = std::string("error: ") + ex.what();
  }
  return a;
}

}  // namespace

ServeOutcome serve_jobs(Transport& transport, const RequestHandler& handler) {
  std::deque<Message> jobs;  // received, not started yet, in the order they came
  while (true) {
    // Wait only when there is nothing to run; otherwise take what has come meanwhile without
    // waiting, so that a Cancel sent while the last job ran is seen before the next starts.
    for (bool wait = jobs.empty();; wait = false) {
      std::optional<Message> m = transport.receive(wait ? -1 : 0);
      if (!m) {
        if (wait) return ServeOutcome::LostMaster;
        break;
      }
      if (m->tag == static_cast<int>(MessageTag::Stop)) return ServeOutcome::Stopped;
      if (m->tag == static_cast<int>(MessageTag::Cancel)) {
        for (const Message& j : jobs)
          if (!transport.send(0, static_cast<int>(MessageTag::Skipped),
                              seal(answer(j, nullptr).id, "", process_usage())))
            return ServeOutcome::LostMaster;
        jobs.clear();
      } else if (m->tag == static_cast<int>(MessageTag::Job)) {
        jobs.push_back(std::move(*m));
      }
    }
    if (jobs.empty()) continue;
    const Message m = std::move(jobs.front());
    jobs.pop_front();
    const Answer a = answer(m, &handler);
    if (!transport.send(0, static_cast<int>(MessageTag::Reply),
                        seal(a.id, a.reply, process_usage())))
      return ServeOutcome::LostMaster;
  }
}

}  // namespace snakebot
