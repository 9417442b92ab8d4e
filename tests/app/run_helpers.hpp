// Helpers for tests that run the snakebot executable: run a command line, start one in the
// background, signal or kill it at a point of its run that is certain, wait for it with a
// deadline that fails the test, read run-folder files.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "common/run/run_status.hpp"
#include "support/files.hpp"
#include "support/run_folder_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the shell command, waits for it, captures its output.
CommandResult run_command(const std::string& command);

// "snakebot ARGS" with the built binary, with an Open MPI session directory of its own; with
// ranks > 0 under mpirun -n RANKS --oversubscribe.
std::string snakebot_command(const std::string& args, int ranks = 0);

// How long, in seconds, a helper below waits before it fails the test: far more than any run of
// these tests takes on a loaded machine, far less than CTest's timeout of a test.
inline constexpr double kWaitDeadlineS = 120.0;

// Starts the shell command in the background; returns its process id (the command is exec'ed,
// so the id is the process's own). With `own_group`, the process leads a process group of its
// own (its id is the group's), so that a test can kill the group without killing itself.
int start_background(const std::string& command, const std::string& log_file,
                     bool own_group = false);
// Sends a signal to the child process and waits for it (wait_for); returns its exit status.
int signal_and_wait(int pid, int signal);
// Waits for the child process to end; returns its exit status (or 128 + signal). Not ended after
// `deadline_s` seconds: a test failure naming it, the process killed (SIGKILL), and -1.
int wait_for(int pid, double deadline_s = kWaitDeadlineS);
// Whether the child process has ended (without reaping it: wait_for still gives its status).
bool child_ended(int pid);

// Waits until DIR/stats.csv holds at least `rows` rows. Fails when the child `pid` ends first
// (the run finished or failed before) or after `deadline_s` seconds.
::testing::AssertionResult wait_for_rows(const std::string& dir, int rows, int pid,
                                         double deadline_s = kWaitDeadlineS);

// The process id of the snakebot rank `rank` whose command line mentions `marker`, or -1.
int find_rank_process(const std::string& marker, int rank);
// Waits until no rank (0 to ranks - 1) of the job whose command line mentions `marker` is left;
// fails after `deadline_s` seconds.
::testing::AssertionResult wait_for_ranks_to_end(const std::string& marker, int ranks,
                                                 double deadline_s = kWaitDeadlineS);

// What signal_mid_run sends and to whom.
struct MidRunSignal {
  std::vector<int> targets;    // process ids, or -PGID for a process group; signalled at once
  int signal = 0;              // e.g. SIGTERM, SIGKILL
  bool until_pending = false;  // keep the master stopped until `signal` is pending at it
};

// Sends a signal at a point of the run in `dir` that is certainly not its end. Stops the
// process that runs the master (`master`: snakebot itself, or rank 0 under mpirun) with
// SIGSTOP and, while it cannot go on, checks that it is alive and its run mid-run: summary.json
// "running", log.txt not "finished", and stats.csv at most `total_rows - rows_left` of the
// run's `total_rows` rows. Then sends the signal (and, with until_pending, waits until it is
// pending at the master, which is then certain to see it before it writes another row) and
// lets the master go on (SIGCONT; with until_pending it waits only while the master stays
// stopped). Fails, having sent nothing, when the run is not mid-run.
::testing::AssertionResult signal_mid_run(int master, const std::string& dir, int total_rows,
                                          const MidRunSignal& what, int rows_left = 2);

// Whether the run in `dir` was interrupted before its end: log.txt does not say it finished,
// summary.json says `summary_status` if given (Stopped after a stop signal, Running after a
// kill), and checkpoint.xml is Running with fewer than `total_rows` of the run's rows.
::testing::AssertionResult interrupted(const std::string& dir,
                                       std::optional<RunStatus> summary_status, int total_rows);

// A 64-bit digest (16 hex digits) of a run's results: the result columns of stats.csv (not the
// wall time), best.xml and pool.xml. Pinned in tests so that results cannot change unnoticed.
std::string results_digest(const std::string& run_dir);
// Number of data rows in stats.csv (0 if absent).
int stats_rows(const std::string& run_dir);
// fresh_scratch_dir(name) (support/scratch_dir.hpp) as text: a fresh folder unique to this
// process, left for the next run of the test to remove.
std::string scratch_dir(const std::string& name);

}  // namespace snakebot::testing
