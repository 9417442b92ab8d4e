// RAII around MPI's lifetime (part of the snakebot_mpi library, with
// common/cluster/mpi_transport.hpp, the messages between ranks). No exception crosses an MPI call.
#pragma once

#include <string>

namespace snakebot {

// Initialises MPI on construction (if not yet) and finalises it on destruction.
class MpiEnvironment {
 public:
  MpiEnvironment(int* argc, char*** argv);
  ~MpiEnvironment();
  MpiEnvironment(const MpiEnvironment&) = delete;
  MpiEnvironment& operator=(const MpiEnvironment&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Open MPI's version string, e.g. "Open MPI v4.1.4".
  static std::string library_version();

 private:
  int rank_ = 0;
  int size_ = 1;
  bool owns_ = false;
};

// Ends every rank of the job at once (MPI_Abort) with `code`: for failures after which the
// other ranks cannot be told to stop (a worker that died or hangs).
[[noreturn]] void abort_all_ranks(int code);

}  // namespace snakebot
