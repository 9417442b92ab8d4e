// The run folder's lock: one process at a time, released when its holder ends however it ends,
// and a holder that is exiting waited for.
#include "common/run/run_lock.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::input_error_of;

class RunLock : public testing::ScratchDirTest {};

// One process at a time: a second lock is refused naming the holder; the kernel releases the
// lock when its holder ends, also by SIGKILL.
TEST_F(RunLock, TheLockAdmitsOneProcessAndDiesWithIt) {
  {
    const RunFolderLock first(dir_);
    const std::string e = input_error_of([&] { RunFolderLock second(dir_); });
    EXPECT_THAT(e, HasSubstr(dir_.string() + ": in use by snakebot process " +
                             std::to_string(::getpid()) + " on "));
    EXPECT_THAT(e, HasSubstr("kill -TERM " + std::to_string(::getpid())));
  }
  { const RunFolderLock again(dir_); }
  // A child takes the lock and is killed while holding it.
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const RunFolderLock held(dir_);
    if (::write(ready[1], "x", 1) != 1) _exit(1);
    ::pause();
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_THAT(input_error_of([&] { RunFolderLock busy(dir_); }),
              HasSubstr("in use by snakebot process " + std::to_string(child)));
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(input_error_of([&] { RunFolderLock free(dir_); }), "");
  ::close(ready[0]);
  ::close(ready[1]);
}

// A live holder is refused at once: with a wait of an hour for an exiting one, nothing is said
// and the refusal comes (a wait would hang the test until CTest's timeout).
TEST_F(RunLock, ALiveHolderIsRefusedAtOnceSayingNothing) {
  const RunFolderLock first(dir_);
  std::FILE* say = std::tmpfile();
  ASSERT_NE(say, nullptr);
  const std::string e = input_error_of([&] { RunFolderLock second(dir_, 3600.0, say); });
  EXPECT_THAT(e, HasSubstr(dir_.string() + ": in use by snakebot process " +
                           std::to_string(::getpid()) + " on "));
  EXPECT_THAT(e, ::testing::Not(HasSubstr("exiting")));
  EXPECT_EQ(std::ftell(say), 0L);
  std::fclose(say);
  EXPECT_FALSE(process_is_exiting(::getpid()));
}

// A process that is gone or a zombie is exiting; one that runs is not.
TEST(ProcessIsExiting, GoneAndZombieAreExitingARunningProcessIsNot) {
  int go[2];
  ASSERT_EQ(::pipe(go), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    char c = 0;
    _exit(::read(go[0], &c, 1) == 1 ? 0 : 1);
  }
  EXPECT_FALSE(process_is_exiting(child));
  ASSERT_EQ(::write(go[1], "x", 1), 1);
  // Ended but not reaped: a zombie.
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | WNOWAIT), 0);
  EXPECT_TRUE(process_is_exiting(child));
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  EXPECT_TRUE(process_is_exiting(child));
  ::close(go[0]);
  ::close(go[1]);
}

// The holder the lock file names has ended, but the lock is still held: by a grandchild that
// inherited its descriptor (what a killed process whose files the kernel is still closing
// looks like, made to last). Forks a child that takes the lock, forks that grandchild and
// exits; returns the child's pid (reaped when `reap`, else left a zombie). The grandchild
// writes what it reads from `said_fd` (one line) to `heard_fd` and then exits when
// `release_on_word`, else it exits once `go_fd` is readable.
pid_t dead_holder_with_a_living_lock(const fs::path& dir, bool reap, int said_fd, int heard_fd,
                                     int go_fd, bool release_on_word) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const pid_t child = ::fork();
  if (child == 0) {
    const RunFolderLock held(dir);
    if (::fork() == 0) {
      // Waits at most 30 s for its fd to be readable, so that a failed test leaves no process
      // behind for long.
      const auto readable = [](int fd) {
        pollfd p{fd, POLLIN, 0};
        return ::poll(&p, 1, 30'000) == 1;
      };
      char c = 0;
      if (release_on_word) {
        std::string line;
        while (readable(said_fd) && ::read(said_fd, &c, 1) == 1 && c != '\n')
          line.push_back(c);
        if (::write(heard_fd, line.data(), line.size()) < 0) _exit(1);
      } else if (!readable(go_fd)) {
        _exit(1);
      }
      // The last descriptor of the lock closes here: it is released.
      _exit(0);
    }
    _exit(::write(ready[1], "x", 1) == 1 ? 0 : 1);
  }
  char c = 0;
  const bool forked = ::read(ready[0], &c, 1) == 1;
  // The child has ended (or is ending): reaped, or a zombie once it has ended.
  siginfo_t info{};
  ::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | (reap ? 0 : WNOWAIT));
  ::close(ready[0]);
  ::close(ready[1]);
  return forked ? child : -1;
}

// The named holder is a zombie, the lock is released once the waiter has said it waits: taken,
// having said so once.
TEST_F(RunLock, AnExitingHoldersLockIsWaitedForAndTaken) {
  int said[2];
  int heard[2];
  ASSERT_EQ(::pipe(said), 0);
  ASSERT_EQ(::pipe(heard), 0);
  const pid_t child = dead_holder_with_a_living_lock(dir_, false, said[0], heard[1], -1, true);
  // The grandchild's end only: its exit ends the read below.
  ::close(heard[1]);
  ASSERT_GT(child, 0);
  EXPECT_TRUE(process_is_exiting(child));
  std::FILE* say = ::fdopen(said[1], "w");
  ASSERT_NE(say, nullptr);
  EXPECT_EQ(input_error_of([&] { RunFolderLock lock(dir_, 60.0, say); }), "");
  std::fclose(say);
  std::string message(200, '\0');
  const ssize_t n = ::read(heard[0], message.data(), message.size());
  ASSERT_GT(n, 0);
  message.resize(static_cast<std::size_t>(n));
  EXPECT_THAT(message, HasSubstr("waiting for process " + std::to_string(child) + " to release " +
                                 dir_.string() + " (it is exiting; at most 60 s)"));
  ::waitpid(child, nullptr, 0);
  ::close(said[0]);
  ::close(heard[0]);
}

// The named holder is gone and the lock is never released: refused after the wait, naming the
// holder and the wait; said once. A holder named on another host is live: refused at once.
TEST_F(RunLock, AnExitingHolderThatKeepsTheLockIsRefusedAfterTheWait) {
  int go[2];
  ASSERT_EQ(::pipe(go), 0);
  const pid_t child = dead_holder_with_a_living_lock(dir_, true, -1, -1, go[0], false);
  ASSERT_GT(child, 0);
  std::FILE* say = std::tmpfile();
  ASSERT_NE(say, nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = input_error_of([&] { RunFolderLock lock(dir_, 0.3, say); });
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_THAT(e, HasSubstr(dir_.string() + ": in use by snakebot process " + std::to_string(child) +
                           " on "));
  EXPECT_THAT(e, HasSubstr("which is exiting but still held it after 0.3 s of waiting"));
  EXPECT_GE(waited, 0.3);
  std::rewind(say);
  std::string printed(400, '\0');
  printed.resize(std::fread(printed.data(), 1, printed.size(), say));
  EXPECT_EQ(printed, "snakebot: waiting for process " + std::to_string(child) + " to release " +
                         dir_.string() + " (it is exiting; at most 0.3 s)\n");
  // The same dead pid named on another host: taken as live, refused at once, nothing said.
  testing::spit(dir_ / kLockFile, std::to_string(child) + " some-other-host\n");
  std::FILE* quiet = std::tmpfile();
  ASSERT_NE(quiet, nullptr);
  EXPECT_THAT(input_error_of([&] { RunFolderLock lock(dir_, 3600.0, quiet); }),
              HasSubstr("in use by snakebot process " + std::to_string(child) +
                        " on some-other-host (it holds"));
  EXPECT_EQ(std::ftell(quiet), 0L);
  std::fclose(quiet);
  std::fclose(say);
  // Released: the lock is free again (waited for, the file still naming the dead child).
  testing::spit(
      dir_ / kLockFile, std::to_string(child) + " " + [] {
        char host[256] = "?";
        ::gethostname(host, sizeof host - 1);
        return std::string(host);
      }() + "\n");
  ASSERT_EQ(::write(go[1], "x", 1), 1);
  EXPECT_EQ(input_error_of([&] { RunFolderLock lock(dir_, 60.0, nullptr); }), "");
  ::close(go[0]);
  ::close(go[1]);
}

}  // namespace
}  // namespace snakebot
