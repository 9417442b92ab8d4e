// Under mpirun -n 2 and -n 4: rank 0 dispatches batches of jobs to the workers; replies must
// come back in request order whatever the arrival order (workers take different times), over MPI
// itself (tests/common/cluster/dispatch_test.cpp tests the same dispatcher over an in-memory
// transport).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "common/base/stop_signal.hpp"
#include "common/cluster/dispatch.hpp"
#include "common/cluster/mpi_transport.hpp"
#include "mpi/mpi_main.hpp"
#include "worker/serve.hpp"

namespace snakebot {
namespace {

using snakebot::testing::g_mpi;

std::string square(std::string_view request) {
  const long k = std::stol(std::string(request));
  // Uneven job times so that replies arrive out of order.
  std::this_thread::sleep_for(std::chrono::milliseconds((k * 7) % 5));
  return std::to_string(k * k);
}

std::vector<std::string> numbers(int from, int count) {
  std::vector<std::string> r;
  for (int k = from; k < from + count; ++k)
    r.push_back(std::to_string(k));
  return r;
}

TEST(MpiDispatch, RepliesComeBackInRequestOrderOverSeveralBatches) {
  if (g_mpi->rank() != 0) {
    MpiTransport transport(200);
    EXPECT_EQ(serve_jobs(transport, square), ServeOutcome::Stopped);
    return;
  }
  MpiTransport transport(200);
  Dispatcher d(transport, DispatchOptions{200, 60});
  EXPECT_EQ(d.workers(), g_mpi->size() - 1);
  for (int batch = 0; batch < 3; ++batch) {
    const auto requests = numbers(batch * 100, 37);
    const DispatchResult r = d.run(requests);
    ASSERT_EQ(r.outcome, BatchOutcome::Complete);
    ASSERT_EQ(r.replies.size(), requests.size());
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const long k = batch * 100 + static_cast<long>(i);
      EXPECT_EQ(r.replies[i], std::to_string(k * k));
    }
  }
  // An empty batch is complete at once.
  EXPECT_EQ(d.run({}).outcome, BatchOutcome::Complete);
  d.shutdown();
}

TEST(MpiDispatch, AStopRequestEndsTheBatchEarlyAndWorkersStillExit) {
  if (g_mpi->rank() != 0) {
    MpiTransport transport(200);
    EXPECT_EQ(serve_jobs(transport, square), ServeOutcome::Stopped);
    return;
  }
  MpiTransport transport(200);
  Dispatcher d(transport, DispatchOptions{200, 60});
  request_stop();
  const DispatchResult r = d.run(numbers(0, 50));
  clear_stop_request();
  EXPECT_EQ(r.outcome, BatchOutcome::Stopped);
  // Only the jobs already handed out (one per worker) were run.
  std::size_t answered = 0;
  for (const auto& reply : r.replies)
    answered += reply.empty() ? 0 : 1;
  EXPECT_EQ(answered, static_cast<std::size_t>(g_mpi->size() - 1));
}

}  // namespace
}  // namespace snakebot

SNAKEBOT_MPI_TEST_MAIN()
