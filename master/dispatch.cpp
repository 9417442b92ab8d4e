#include "master/dispatch.hpp"

#include <optional>
#include <sstream>

#include "common/envelope.hpp"
#include "common/errors.hpp"
#include "common/mpi_env.hpp"
#include "common/stop_signal.hpp"

namespace snakebot {

BatchResult InProcessRunner::run(const std::vector<std::string>& requests) {
  BatchResult result;
  result.replies.reserve(requests.size());
  for (const std::string& r : requests) {
    if (stop_requested()) {
      result.outcome = BatchOutcome::Stopped;
      return result;
    }
    result.replies.push_back(handler_(r));
  }
  return result;
}

MpiDispatcher::MpiDispatcher(int world_size, DispatchOptions options)
    : world_size_(world_size), options_(options) {
  if (world_size_ < 2) throw RuntimeFailure("MpiDispatcher needs at least one worker rank");
}

MpiDispatcher::~MpiDispatcher() {
  shutdown();
}

void MpiDispatcher::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  for (int rank = 1; rank < world_size_; ++rank)
    send_bytes(rank, static_cast<int>(MessageTag::Stop), "");
}

BatchResult MpiDispatcher::run(const std::vector<std::string>& requests) {
  using Clock = std::chrono::steady_clock;
  struct InFlight {
    std::size_t index;
    std::uint64_t id;
    Clock::time_point sent;
  };
  BatchResult result;
  result.replies.assign(requests.size(), std::string());
  std::vector<std::optional<InFlight>> busy(static_cast<std::size_t>(world_size_));
  std::size_t next = 0;
  std::size_t done = 0;
  std::size_t running = 0;

  const auto send_next = [&](int rank) {
    const std::uint64_t id = next_id_++;
    if (!send_bytes(rank, static_cast<int>(MessageTag::Job), seal(id, requests[next])))
      throw RuntimeFailure("sending a job to worker rank " + std::to_string(rank) + " failed");
    busy[static_cast<std::size_t>(rank)] = InFlight{next, id, Clock::now()};
    ++next;
    ++running;
  };

  // Prime every worker with one job, then give the next job to whichever replies.
  for (int rank = 1; rank < world_size_ && next < requests.size(); ++rank)
    send_next(rank);
  const long slice_ms = 1000;
  while (done < requests.size()) {
    if (stop_requested() && running == 0) {
      result.outcome = BatchOutcome::Stopped;
      return result;
    }
    std::optional<Message> m = receive_polling(options_.poll_interval_us, slice_ms);
    if (!m) {
      // No reply in this slice: check that every busy worker is within its time limit.
      const auto now = Clock::now();
      for (int rank = 1; rank < world_size_; ++rank) {
        const auto& f = busy[static_cast<std::size_t>(rank)];
        if (f && std::chrono::duration<double>(now - f->sent).count() > options_.reply_timeout_s) {
          std::ostringstream os;
          os << "worker rank " << rank << " sent no reply for " << options_.reply_timeout_s
             << " s (job " << f->index << "); it has died or hangs";
          throw RuntimeFailure(os.str());
        }
      }
      continue;
    }
    const std::string from = "message from rank " + std::to_string(m->source);
    if (m->tag != static_cast<int>(MessageTag::Reply) || m->source <= 0 || m->source >= world_size_)
      throw RuntimeFailure(from + ": unexpected tag " + std::to_string(m->tag));
    auto& slot = busy[static_cast<std::size_t>(m->source)];
    Envelope e = open(m->bytes, from);
    if (!slot || slot->id != e.id)
      throw RuntimeFailure(from + ": reply to job id " + std::to_string(e.id) +
                           " that was not sent to it");
    result.replies[slot->index] = std::move(e.payload);
    slot.reset();
    --running;
    ++done;
    if (next < requests.size() && !stop_requested()) send_next(m->source);
  }
  return result;
}

}  // namespace snakebot
