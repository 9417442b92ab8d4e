#include "worker/serve.hpp"

#include <deque>
#include <optional>

#include "common/envelope.hpp"
#include "common/errors.hpp"
#include "common/process_usage.hpp"

namespace snakebot {

namespace {

// The id of a job message, 0 when its envelope is malformed (the master rejects that and names
// this rank).
std::uint64_t job_id(const Message& m) {
  try {
    return open(m.bytes, "job message").id;
  } catch (const std::exception&) {
    return 0;
  }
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
                              seal(job_id(j), "", process_usage())))
            return ServeOutcome::LostMaster;
        jobs.clear();
      } else if (m->tag == static_cast<int>(MessageTag::Job)) {
        jobs.push_back(std::move(*m));
      }
    }
    if (jobs.empty()) continue;
    const Message m = std::move(jobs.front());
    jobs.pop_front();
    std::string reply;
    std::uint64_t id = 0;
    try {
      Envelope e = open(m.bytes, "job message");
      id = e.id;
      reply = handler(e.payload);
    } catch (const std::exception& ex) {
      // A malformed envelope cannot be answered by id 0 meaningfully; the master rejects it
      // and names this rank.
      reply = std::string("error: ") + ex.what();
    }
    if (!transport.send(0, static_cast<int>(MessageTag::Reply), seal(id, reply, process_usage())))
      return ServeOutcome::LostMaster;
  }
}

}  // namespace snakebot
