#include "worker/serve.hpp"

#include <optional>

#include "common/envelope.hpp"
#include "common/errors.hpp"
#include "common/process_usage.hpp"

namespace snakebot {

ServeOutcome serve_jobs(Transport& transport, const RequestHandler& handler) {
  while (true) {
    std::optional<Message> m = transport.receive(-1);
    if (!m) return ServeOutcome::LostMaster;
    if (m->tag == static_cast<int>(MessageTag::Stop)) return ServeOutcome::Stopped;
    if (m->tag != static_cast<int>(MessageTag::Job)) continue;
    std::string reply;
    std::uint64_t id = 0;
    try {
      Envelope e = open(m->bytes, "job message");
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
