// RAII around MPI's lifetime and the few calls snakebot makes. No exception crosses an MPI call:
// every function here checks the return code and reports through its own return value.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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

// A received message: who sent it, with which tag, and its bytes.
struct Message {
  int source = -1;
  int tag = 0;
  std::vector<char> bytes;
};

// Sends bytes to `dest` with `tag` (blocking until the buffer may be reused). False on failure.
bool send_bytes(int dest, int tag, const std::string& bytes);

// Waits for a message from any source with any tag without busy-polling a core: tests for one,
// then sleeps `poll_interval_us` between tests (Open MPI's blocking receive spins a whole core).
// Gives up after `timeout_ms` (< 0: never) and returns nothing; also returns nothing on failure.
std::optional<Message> receive_polling(int poll_interval_us, long timeout_ms = -1);

}  // namespace snakebot
