#include "common/mpi_env.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace snakebot {

MpiEnvironment::MpiEnvironment(int* argc, char*** argv) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised == 0) {
    MPI_Init(argc, argv);
    owns_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiEnvironment::~MpiEnvironment() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (owns_ && finalised == 0) MPI_Finalize();
}

std::string MpiEnvironment::library_version() {
  char buf[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(buf, &len);
  std::string s(buf, static_cast<std::size_t>(len));
  const auto comma = s.find(',');
  return comma == std::string::npos ? s : s.substr(0, comma);
}

void abort_all_ranks(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

bool send_bytes(int dest, int tag, const std::string& bytes) {
  return MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, dest, tag,
                  MPI_COMM_WORLD) == MPI_SUCCESS;
}

std::optional<Message> receive_polling(int poll_interval_us, long timeout_ms) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    int flag = 0;
    MPI_Status status;
    if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS)
      return std::nullopt;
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
    std::this_thread::sleep_for(std::chrono::microseconds(poll_interval_us));
  }
}

}  // namespace snakebot
