#include "common/run/run_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <thread>

#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"

namespace snakebot {

namespace fs = std::filesystem;

namespace {

// The pause between two attempts at the lock of an exiting holder.
constexpr std::chrono::milliseconds kLockPoll{5};
// PF_EXITING in /proc/PID/stat's flags (include/linux/sched.h): the process is in do_exit().
constexpr unsigned long long kPfExiting = 0x4;
// SIGKILL's bit in /proc/PID/status's signal masks (bit N-1 for signal N).
constexpr unsigned long long kSigkillBit = 1ULL << (SIGKILL - 1);

// The holder named in DIR/run.lock ("PID HOST"); pid empty when the file names none.
struct LockHolder {
  std::string pid;
  std::string host;
};

LockHolder read_lock_holder(const std::string& path) {
  LockHolder h;
  try {
    std::istringstream text(read_text_file(path));
    // At most 9 digits: a number an int holds, as every pid does.
    if (text >> h.pid >> h.host && !h.pid.empty() && h.pid.size() <= 9 &&
        h.pid.find_first_not_of("0123456789") == std::string::npos)
      return h;
  } catch (const InputError&) {
    // Names no holder.
  }
  return {};
}

std::string this_host() {
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = '\0';
  return host;
}

// A holder on another host is taken as live: its /proc is not ours to read.
bool holder_exiting(const LockHolder& h) {
  return !h.pid.empty() && h.host == this_host() && process_is_exiting(std::stoi(h.pid));
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

FolderInUse folder_in_use(const fs::path& dir, const std::string& path, const LockHolder& h,
                          const std::string& exiting_note) {
  const std::string holder = h.pid.empty() ? "another snakebot process"
                                           : "snakebot process " + h.pid + " on " + excerpt(h.host);
  return FolderInUse(dir.string() + ": in use by " + holder + " (it holds " + path + ")" +
                     exiting_note +
                     "; a run folder takes one snakebot process at a time: wait for it to end, "
                     "or stop it (kill -TERM " +
                     (h.pid.empty() ? std::string("PID") : h.pid) + ") and resume");
}

}  // namespace

bool process_is_exiting(int pid) {
  const std::string proc = "/proc/" + std::to_string(pid);
  std::string stat;
  try {
    stat = read_text_file(proc + "/stat");
  } catch (const InputError&) {
    // No such process (any more).
    return !fs::exists(proc);
  }
  // "PID (COMM) STATE PPID PGRP SESSION TTY TPGID FLAGS ...": COMM may hold spaces and ')'.
  std::istringstream after(stat.substr(std::min(stat.rfind(')') + 1, stat.size())));
  std::string state;
  long long skip = 0;
  unsigned long long flags = 0;
  // Unreadable: it ended while being read, or the text is not what this reads (then live).
  if (!(after >> state >> skip >> skip >> skip >> skip >> skip >> flags)) return !fs::exists(proc);
  if (state == "Z" || state == "X" || (flags & kPfExiting) != 0) return true;
  std::string status;
  try {
    status = read_text_file(proc + "/status");
  } catch (const InputError&) {
    return !fs::exists(proc);
  }
  std::istringstream lines(status);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("SigPnd:", 0) != 0 && line.rfind("ShdPnd:", 0) != 0) continue;
    if ((std::strtoull(line.c_str() + 7, nullptr, 16) & kSigkillBit) != 0) return true;
  }
  return false;
}

RunFolderLock::RunFolderLock(const fs::path& dir, double exiting_wait_s, std::FILE* say) {
  const std::string path = (dir / kLockFile).string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw RuntimeFailure(path + ": cannot create the run folder's lock: " + std::strerror(errno));
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(exiting_wait_s));
  bool said = false;
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    if (why != EWOULDBLOCK) {
      ::close(fd_);
      fd_ = -1;
      throw RuntimeFailure(path + ": cannot lock the run folder: " + std::strerror(why));
    }
    // The holder wrote "PID HOST" into the file; read again at each attempt, since the holder
    // waited for may have been followed by another.
    const LockHolder holder = read_lock_holder(path);
    const bool exiting = holder_exiting(holder);
    if (!exiting || std::chrono::steady_clock::now() >= deadline) {
      ::close(fd_);
      fd_ = -1;
      throw folder_in_use(dir, path, holder,
                          exiting ? ", which is exiting but still held it after " +
                                        seconds_text(exiting_wait_s) + " of waiting"
                                  : "");
    }
    if (!said && say != nullptr) {
      std::fprintf(say,
                   "snakebot: waiting for process %s to release %s (it is exiting; at most %s)\n",
                   holder.pid.c_str(), dir.string().c_str(), seconds_text(exiting_wait_s).c_str());
      std::fflush(say);
      said = true;
    }
    std::this_thread::sleep_for(kLockPoll);
  }
  const std::string holder = std::to_string(::getpid()) + " " + this_host() + "\n";
  // Best effort: the flock is the lock; the text only names its holder to a second process.
  [[maybe_unused]] const bool named =
      ::ftruncate(fd_, 0) == 0 &&
      ::pwrite(fd_, holder.data(), holder.size(), 0) == static_cast<ssize_t>(holder.size());
}

RunFolderLock::~RunFolderLock() {
  // Closing the descriptor releases the lock.
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace snakebot
