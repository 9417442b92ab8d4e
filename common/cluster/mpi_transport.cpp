#include "common/cluster/mpi_transport.hpp"

#include <mpi.h>

#include <chrono>
#include <thread>

namespace snakebot {

namespace {
// Probes per poll before sleeping: Open MPI's first MPI_Iprobe after a while outside MPI can miss
// a message already delivered to this rank (its progress pulls it in; the next probe matches it).
// Measured with dispatch_bench on 1 worker: a job queued ahead waited 1.1-1.3 ms (a poll
// interval) with one probe, 0.15 ms with two; four did no better.
constexpr int kProbes = 2;
}  // namespace

MpiTransport::MpiTransport(int poll_interval_us) : poll_interval_us_(poll_interval_us) {
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiTransport::~MpiTransport() {
  complete_sends();
  if (pending_.empty()) return;
  // Only a send to a rank that never received it (it died) is left: MPI may still read its
  // buffer, so the buffers are left allocated (the process is about to end) and the requests
  // handed back to MPI.
  auto* abandoned = new std::list<PendingSend>(std::move(pending_));
  for (PendingSend& p : *abandoned)
    MPI_Request_free(&p.request);
}

void MpiTransport::complete_sends() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    int done = 0;
    if (MPI_Test(&it->request, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS && done != 0)
      it = pending_.erase(it);
    else
      ++it;
  }
}

bool MpiTransport::send(int dest, int tag, std::string_view bytes) {
  complete_sends();
  PendingSend& p = pending_.emplace_back();
  p.bytes.assign(bytes);
  if (MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_CHAR, dest, tag,
                MPI_COMM_WORLD, &p.request) != MPI_SUCCESS) {
    pending_.pop_back();
    return false;
  }
  // Eager messages complete at once; larger ones as the receiver takes them (receive() tests).
  complete_sends();
  return true;
}

std::optional<Message> MpiTransport::receive(long timeout_ms) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    int flag = 0;
    MPI_Status status;
    for (int probe = 0; probe < kProbes && flag == 0; ++probe)
      if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS)
        return std::nullopt;
    complete_sends();
    if (flag != 0) {
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      Message m;
      m.source = status.MPI_SOURCE;
      m.tag = status.MPI_TAG;
      m.bytes.resize(static_cast<std::size_t>(count));
      if (MPI_Recv(m.bytes.data(), count, MPI_CHAR, m.source, m.tag, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE) != MPI_SUCCESS)
        return std::nullopt;
      return m;
    }
    if (timeout_ms >= 0 &&
        std::chrono::steady_clock::now() - start > std::chrono::milliseconds(timeout_ms))
      return std::nullopt;
    std::this_thread::sleep_for(std::chrono::microseconds(poll_interval_us_));
  }
}

}  // namespace snakebot
