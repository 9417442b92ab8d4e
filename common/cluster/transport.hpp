// How master and workers exchange bytes: send to a rank, receive from any rank with a time limit.
// One interface with two implementations: MPI's (common/cluster/mpi_transport.hpp, the snakebot_mpi
// library) and an in-memory fake for tests (tests/support/memory_transport.hpp), so that the
// dispatcher and the worker loop are tested without mpirun. No exception crosses a transport
// call: failures come back as return values.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace snakebot {

// A received message: who sent it, with which tag (common/cluster/envelope.hpp's MessageTag), its
// bytes.
struct Message {
  int source = -1;
  int tag = 0;
  std::vector<char> bytes;
};

class Transport {
 public:
  virtual ~Transport() = default;
  // This process's rank (0 = the master) and the number of ranks.
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Sends `bytes` (copied) to rank `dest` with `tag` and returns without waiting for the
  // receiver: a rank that died or stopped receiving never blocks the sender. False on failure.
  virtual bool send(int dest, int tag, std::string_view bytes) = 0;
  // The next message from any rank, waiting up to `timeout_ms` ms (< 0: for ever) without
  // spinning a core. Nothing when the time is up, and nothing on failure.
  virtual std::optional<Message> receive(long timeout_ms) = 0;
};

}  // namespace snakebot
