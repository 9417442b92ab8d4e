// common/base/stop_signal.cpp: SIGTERM, SIGINT and SIGUSR1 only record a stop request (the process
// goes on), request_stop() records one without a signal, clear_stop_request() forgets it.
#include "common/base/stop_signal.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace snakebot {
namespace {

// Each test starts with no request and leaves the three signals' handling as it found it.
class StopSignalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int i = 0; i < 3; ++i)
      sigaction(kSignals[i], nullptr, &saved_[i]);
    clear_stop_request();
  }
  void TearDown() override {
    for (int i = 0; i < 3; ++i)
      sigaction(kSignals[i], &saved_[i], nullptr);
    clear_stop_request();
  }
  static constexpr int kSignals[3] = {SIGTERM, SIGINT, SIGUSR1};
  struct sigaction saved_[3]{};
};

TEST_F(StopSignalTest, NothingIsRequestedAtFirst) {
  EXPECT_FALSE(stop_requested());
  EXPECT_EQ(stop_signal_number(), 0);
}

TEST_F(StopSignalTest, RequestStopRecordsARequestWithoutASignal) {
  request_stop();
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(stop_signal_number(), 0);
  request_stop();
  EXPECT_TRUE(stop_requested());
  clear_stop_request();
  EXPECT_FALSE(stop_requested());
  EXPECT_EQ(stop_signal_number(), 0);
}

// Each signal, raised in this process, is recorded with its number and the process goes on.
TEST_F(StopSignalTest, EachStopSignalIsRecordedWithItsNumber) {
  install_stop_handlers();
  for (const int sig : kSignals) {
    clear_stop_request();
    ASSERT_EQ(std::raise(sig), 0);
    EXPECT_TRUE(stop_requested()) << "signal " << sig;
    EXPECT_EQ(stop_signal_number(), sig);
  }
  clear_stop_request();
  EXPECT_FALSE(stop_requested());
  EXPECT_EQ(stop_signal_number(), 0);
}

// The last signal is the one recorded; a request from code after it leaves its number.
TEST_F(StopSignalTest, TheLastSignalIsTheOneRecorded) {
  install_stop_handlers();
  ASSERT_EQ(std::raise(SIGUSR1), 0);
  ASSERT_EQ(std::raise(SIGTERM), 0);
  request_stop();
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(stop_signal_number(), SIGTERM);
}

// Installing twice changes nothing; the handlers restart interrupted system calls, so that a
// signal does not make a file write or an MPI call fail half-way.
TEST_F(StopSignalTest, InstallingIsIdempotentAndRestartsSystemCalls) {
  install_stop_handlers();
  struct sigaction first {};
  sigaction(SIGTERM, nullptr, &first);
  install_stop_handlers();
  for (const int sig : kSignals) {
    struct sigaction now {};
    sigaction(sig, nullptr, &now);
    EXPECT_EQ(now.sa_handler, first.sa_handler) << "signal " << sig;
    EXPECT_NE(now.sa_handler, SIG_DFL) << "signal " << sig;
    EXPECT_NE(now.sa_flags & SA_RESTART, 0) << "signal " << sig;
  }
  ASSERT_EQ(std::raise(SIGINT), 0);
  EXPECT_EQ(stop_signal_number(), SIGINT);
}

}  // namespace
}  // namespace snakebot
