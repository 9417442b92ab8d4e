// Under mpirun -n 2: rank 0 sends a message to rank 1, which sends it back changed; the waiting
// side polls (MpiTransport::receive), as the master and the workers do.
#include <gtest/gtest.h>
#include <mpi.h>

#include <chrono>
#include <string>
#include <thread>

#include "common/cluster/mpi_env.hpp"
#include "common/cluster/mpi_transport.hpp"
#include "mpi/mpi_main.hpp"

namespace {
using snakebot::testing::g_mpi;

TEST(MpiRoundTrip, MessageComesBackFromRankOne) {
  ASSERT_EQ(g_mpi->size(), 2) << "run with exactly 2 ranks";
  const std::string payload = "<genome version=\"2\"/>";
  snakebot::MpiTransport transport(500);
  EXPECT_EQ(transport.rank(), g_mpi->rank());
  EXPECT_EQ(transport.size(), 2);
  if (g_mpi->rank() == 0) {
    ASSERT_TRUE(transport.send(1, 7, payload));
    auto reply = transport.receive(30000);
    ASSERT_TRUE(reply.has_value());
    EXPECT_EQ(reply->source, 1);
    EXPECT_EQ(reply->tag, 8);
    EXPECT_EQ(std::string(reply->bytes.begin(), reply->bytes.end()), payload + "!");
  } else {
    auto msg = transport.receive(30000);
    ASSERT_TRUE(msg.has_value());
    EXPECT_EQ(msg->tag, 7);
    ASSERT_TRUE(transport.send(0, 8, std::string(msg->bytes.begin(), msg->bytes.end()) + "!"));
  }
}

// A message far above Open MPI's eager limit (4 KB on shared memory) to a rank that is not
// receiving yet: send() returns at once (a blocking send would wait for the receiver, and for a
// dead one for ever), and the message arrives once the receiver looks. Rank 1 starts receiving
// only when rank 0's send() has returned (a barrier, rank 0 entering it after the send); if that
// has not happened within 30 s, the send waits for the receiver: rank 1 says so and receives,
// which lets rank 0 go on, so that the test fails instead of hanging.
TEST(MpiRoundTrip, SendingALargeMessageDoesNotWaitForTheReceiver) {
  ASSERT_EQ(g_mpi->size(), 2) << "run with exactly 2 ranks";
  snakebot::MpiTransport transport(500);
  const std::string big(256 * 1024, 'g');
  MPI_Request barrier = MPI_REQUEST_NULL;
  if (g_mpi->rank() == 0) {
    ASSERT_TRUE(transport.send(1, 9, big));
    MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
    MPI_Wait(&barrier, MPI_STATUS_IGNORE);
    // Receiving drives the send; rank 1 answers once it has the whole message.
    auto ack = transport.receive(30000);
    ASSERT_TRUE(ack.has_value());
    EXPECT_EQ(std::string(ack->bytes.begin(), ack->bytes.end()), std::to_string(big.size()));
  } else {
    MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    int passed = 0;
    while (!passed && std::chrono::steady_clock::now() < deadline) {
      MPI_Test(&barrier, &passed, MPI_STATUS_IGNORE);
      if (!passed) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_TRUE(passed) << "rank 0's send() did not return within 30 s: it waits for the receiver";
    auto msg = transport.receive(30000);
    if (!passed) MPI_Wait(&barrier, MPI_STATUS_IGNORE);
    ASSERT_TRUE(msg.has_value());
    EXPECT_EQ(msg->tag, 9);
    ASSERT_TRUE(transport.send(0, 10, std::to_string(msg->bytes.size())));
  }
}

TEST(MpiRoundTrip, ReceiveGivesUpAfterItsTimeout) {
  // Nobody sends: both ranks must come back empty-handed, not hang.
  snakebot::MpiTransport transport(1000);
  EXPECT_FALSE(transport.receive(50).has_value());
}
}  // namespace

SNAKEBOT_MPI_TEST_MAIN()
