// The Transport over MPI_COMM_WORLD (part of the snakebot_mpi library, the only one that links
// MPI). Receiving tests for a message, then sleeps between tests: Open MPI's blocking receive
// spins a whole core. Sending never blocks: a message above Open MPI's eager limit (4 KB on
// shared memory) waits for its receiver, and a receiver that died would hold the master for
// ever, deaf to the stop signals and the reply timeout.
#pragma once

#include <mpi.h>

#include <list>
#include <string>

#include "common/cluster/transport.hpp"

namespace snakebot {

class MpiTransport final : public Transport {
 public:
  // `poll_interval_us`: the sleep between two tests for a message (µs). MPI must be initialised
  // (common/cluster/mpi_env.hpp's MpiEnvironment) for the object's whole life.
  explicit MpiTransport(int poll_interval_us);
  // Sends still on their way (to a rank that died) are abandoned, their buffers left to MPI.
  ~MpiTransport() override;
  MpiTransport(const MpiTransport&) = delete;
  MpiTransport& operator=(const MpiTransport&) = delete;
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  bool send(int dest, int tag, std::string_view bytes) override;
  std::optional<Message> receive(long timeout_ms) override;

 private:
  // A message on its way: MPI reads `bytes` until `request` completes.
  struct PendingSend {
    MPI_Request request = MPI_REQUEST_NULL;
    std::string bytes;
  };
  // Forgets the sends that have completed.
  void complete_sends();

  int poll_interval_us_;
  int rank_ = 0;
  int size_ = 1;
  std::list<PendingSend> pending_;  // a list: MPI holds the buffers' addresses
};

}  // namespace snakebot
