// The process that writes a run folder: its lock, DIR/run.lock (RunFolderLock), which admits one
// snakebot process at a time.
#pragma once

#include <cstdio>
#include <filesystem>

#include "common/base/errors.hpp"

namespace snakebot {

// The lock of the process that writes the run folder (RunFolderLock).
inline constexpr const char* kLockFile = "run.lock";

// How long RunFolderLock waits, in seconds, for a holder that is exiting to release the lock
// before refusing the folder: a process killed with SIGKILL (a whole mpirun job, say) holds its
// flock until the kernel has closed its descriptors, a few milliseconds, longer on a loaded host.
inline constexpr double kExitingHolderWaitS = 10.0;

// Whether process `pid` on this host is exiting: its /proc/PID is gone, it is a zombie (or
// dead), its flags have PF_EXITING, or a SIGKILL is pending for it. False for a live process.
bool process_is_exiting(int pid);

// A run folder whose lock another live process holds (exit code 2, as any InputError): a caller
// that can wait for that process (an experiment's shared stage 1) catches this one.
class FolderInUse : public InputError {
 public:
  using InputError::InputError;
};

// The right of one process to write a run folder: an exclusive flock(2) on DIR/run.lock, which
// the kernel releases when the process ends, however it ends (SIGKILL included); the file stays.
// The holder's pid and host are written into it, for the message of a second process.
class RunFolderLock {
 public:
  // Takes the lock. When another process has it: a live holder (or one on another host) is
  // refused at once, FolderInUse naming it (the folder is in use); a holder on this host that is
  // exiting (process_is_exiting) is waited for, up to `exiting_wait_s` seconds, saying once on
  // `say` "waiting for process N to release DIR", and refused the same way if it has not
  // released the lock by then. RuntimeFailure when DIR/run.lock cannot be created or locked.
  explicit RunFolderLock(const std::filesystem::path& dir,
                         double exiting_wait_s = kExitingHolderWaitS, std::FILE* say = stderr);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace snakebot
