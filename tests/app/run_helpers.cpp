#include "run_helpers.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "common/base/errors.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot::testing {

namespace {
// As root, Open MPI refuses to start without these two variables; every command these tests
// start inherits them.
const bool kMpiRootAllowed = [] {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return true;
}();
}  // namespace

CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0)
    r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

namespace {
// The folder under which each command started here has Open MPI's session directory of its own,
// removed when the test process ends.
const std::string& mpi_session_base() {
  struct Base {
    std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                ("snakebot_test_" + std::to_string(getpid()) + "_mpi_sessions");
    Base() { std::filesystem::create_directories(dir); }
    ~Base() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Base base;
  static const std::string text = base.dir.string();
  return text;
}
}  // namespace

std::string snakebot_command(const std::string& args, int ranks) {
  std::string cmd = std::string(SNAKEBOT_BINARY) + " " + args;
  if (ranks > 0)
    // SNAKEBOT_MPIEXEC_OVERSUBSCRIBE: "--oversubscribe" for Open MPI, "" for MPICH
    // (tests/CMakeLists.txt).
    cmd = std::string(SNAKEBOT_MPIEXEC) + " -n " + std::to_string(ranks) + " " +
          SNAKEBOT_MPIEXEC_OVERSUBSCRIBE + " " + cmd;
  // Open MPI 4.1 puts every singleton's session directory of a user at
  // TMP/ompi.HOST.UID/jf.0/1/0, made by a check then a mkdir and removed when the singleton
  // ends: two snakebots starting or ending at the same moment (CTest -j, anyone else's tests
  // under the same account) can make one's MPI_Init fail ("mkdir ... File exists", "orte_init
  // failed", exit 1). So each command gets a session base of its own: $$, the shell's pid.
  return "env OMPI_MCA_orte_tmpdir_base=" + mpi_session_base() + "/$$ " + cmd;
}

int start_background(const std::string& command, const std::string& log_file, bool own_group) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (own_group) ::setpgid(0, 0);
    const std::string line = "exec " + command + " >" + log_file + " 2>&1";
    execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Also here, so that the group exists before the caller can signal it.
  if (own_group && pid > 0) ::setpgid(pid, pid);
  return pid;
}

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point deadline_after(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// The pause between two looks at what a helper waits for.
void pause_before_next_look() {
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

// The state letter of /proc/PID/stat (R, S, D, T, Z, ...), or '-' when there is no such process.
char process_state(int pid) {
  const std::string stat = slurp("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  if (paren == std::string::npos || paren + 2 >= stat.size()) return '-';
  return stat[paren + 2];
}

// Whether `signal` is pending at process `pid` (its own or its thread group's pending set).
bool signal_pending(int pid, int signal) {
  std::istringstream lines(slurp("/proc/" + std::to_string(pid) + "/status"));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("SigPnd:", 0) != 0 && line.rfind("ShdPnd:", 0) != 0) continue;
    if ((std::strtoull(line.c_str() + 7, nullptr, 16) >> (signal - 1)) & 1ULL) return true;
  }
  return false;
}

}  // namespace

bool child_ended(int pid) {
  siginfo_t info{};
  if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0)
    return true;  // no such child: reaped already
  return info.si_pid == pid;
}

int wait_for(int pid, double deadline_s) {
  const auto deadline = deadline_after(deadline_s);
  int status = 0;
  while (true) {
    const pid_t got = ::waitpid(pid, &status, WNOHANG);
    if (got == pid) break;
    if (got < 0) {
      ADD_FAILURE() << "process " << pid << ": not a child to wait for";
      return -1;
    }
    if (Clock::now() >= deadline) {
      ADD_FAILURE() << "process " << pid << " still running after " << deadline_s << " s: killed";
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    pause_before_next_look();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int signal_and_wait(int pid, int signal) {
  ::kill(pid, signal);
  return wait_for(pid);
}

::testing::AssertionResult wait_for_rows(const std::string& dir, int rows, int pid,
                                         double deadline_s) {
  const auto deadline = deadline_after(deadline_s);
  while (stats_rows(dir) < rows) {
    if (child_ended(pid))
      return ::testing::AssertionFailure()
             << "process " << pid << " ended with " << stats_rows(dir) << " row(s) in " << dir
             << "/stats.csv, before row " << rows << "; its log:\n"
             << slurp(dir + "/log.txt");
    if (Clock::now() >= deadline)
      return ::testing::AssertionFailure() << dir << "/stats.csv: " << stats_rows(dir)
                                           << " row(s) after " << deadline_s << " s, not " << rows;
    pause_before_next_look();
  }
  return ::testing::AssertionSuccess();
}

int find_rank_process(const std::string& marker, int rank) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = slurp(entry.path().string() + "/cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find("snakebot evolve") == std::string::npos ||
        cmdline.find(marker) == std::string::npos)
      continue;
    std::string env = slurp(entry.path().string() + "/environ");
    std::replace(env.begin(), env.end(), '\0', '\n');
    // Open MPI: OMPI_COMM_WORLD_RANK; MPICH's Hydra: PMI_RANK.
    std::string ompi("\nOMPI_COMM_WORLD_RANK=");
    std::string pmi("\nPMI_RANK=");
    ompi.append(std::to_string(rank)).push_back('\n');
    pmi.append(std::to_string(rank)).push_back('\n');
    if (env.find(ompi) != std::string::npos || env.find(pmi) != std::string::npos)
      return std::stoi(name);
  }
  return -1;
}

::testing::AssertionResult wait_for_ranks_to_end(const std::string& marker, int ranks,
                                                 double deadline_s) {
  const auto deadline = deadline_after(deadline_s);
  const auto left = [&] {
    std::string pids;
    for (int rank = 0; rank < ranks; ++rank)
      if (const int pid = find_rank_process(marker, rank); pid > 0)
        pids.append(" ").append(std::to_string(pid));
    return pids;
  };
  for (std::string pids = left(); !pids.empty(); pids = left()) {
    if (Clock::now() >= deadline)
      return ::testing::AssertionFailure()
             << "ranks of " << marker << " still running after " << deadline_s << " s:" << pids;
    pause_before_next_look();
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult signal_mid_run(int master, const std::string& dir, int total_rows,
                                          const MidRunSignal& what, int rows_left) {
  if (::kill(master, SIGSTOP) != 0)
    return ::testing::AssertionFailure() << "the master, process " << master << ", is gone";
  // SIGSTOP takes effect when the process next runs: until it shows 'T' it may still write.
  const auto deadline = deadline_after(kWaitDeadlineS);
  char state = process_state(master);
  while (state != 'T' && state != 'Z' && state != '-' && Clock::now() < deadline) {
    pause_before_next_look();
    state = process_state(master);
  }
  const auto fail = [&](const std::string& why) {
    ::kill(master, SIGCONT);
    return ::testing::AssertionFailure() << "no signal " << what.signal << " sent: " << why;
  };
  if (state != 'T')
    return fail("the master, process " + std::to_string(master) + ", did not stop (state " +
                std::string(1, state) + ")");
  const int rows = stats_rows(dir);
  std::optional<RunSummary> summary;
  try {
    summary = read_summary(dir);
  } catch (const InputError& e) {
    return fail(e.what());
  }
  if (!summary || summary->status != RunStatus::Running)
    return fail(dir + "/summary.json does not say \"running\"");
  if (slurp(dir + "/log.txt").find("finished: ") != std::string::npos)
    return fail(dir + "/log.txt says the run finished");
  if (rows > total_rows - rows_left)
    return fail(dir + "/stats.csv holds " + std::to_string(rows) + " of the run's " +
                std::to_string(total_rows) + " rows: too near its end (make the run longer)");
  for (const int target : what.targets)
    if (::kill(target, what.signal) != 0)
      return fail("kill " + std::to_string(target) + ": " + std::strerror(errno));
  // Open MPI's mpirun sends SIGCONT before it passes a TERM on: then the wait is over.
  while (what.until_pending && !signal_pending(master, what.signal) &&
         process_state(master) == 'T') {
    if (Clock::now() >= deadline)
      return fail("signal " + std::to_string(what.signal) + " not pending at the master after " +
                  std::to_string(kWaitDeadlineS) + " s");
    pause_before_next_look();
  }
  ::kill(master, SIGCONT);
  return ::testing::AssertionSuccess()
         << "signal " << what.signal << " at row " << rows << " of " << total_rows;
}

::testing::AssertionResult interrupted(const std::string& dir,
                                       std::optional<RunStatus> summary_status, int total_rows) {
  if (slurp(dir + "/log.txt").find("finished: ") != std::string::npos)
    return ::testing::AssertionFailure() << dir << "/log.txt says the run finished";
  try {
    const std::optional<RunSummary> summary = read_summary(dir);
    if (summary_status && (!summary || summary->status != *summary_status))
      return ::testing::AssertionFailure()
             << dir << "/summary.json does not say \"" << name(*summary_status) << "\"";
    const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
    const auto rows = std::count(cp.stats_rows.begin(), cp.stats_rows.end(), '\n');
    if (cp.status != RunStatus::Running || rows >= total_rows)
      return ::testing::AssertionFailure()
             << dir << "/checkpoint.xml: " << name(cp.status) << " at stage "
             << stage_number(cp.stage) << " generation " << cp.generation << " (" << rows << " of "
             << total_rows << " rows), not an interrupted run's";
    return ::testing::AssertionSuccess()
           << "interrupted at stage " << stage_number(cp.stage) << " generation " << cp.generation;
  } catch (const InputError& e) {
    return ::testing::AssertionFailure() << e.what();
  }
}

std::string results_digest(const std::string& run_dir) {
  // The result columns of stats.csv, found by name so that added columns leave the digest alone.
  static const std::vector<std::string> kColumns = {
      "stage", "generation", "evaluations", "simulations",    "best",
      "mean",  "median",     "std",         "mean_tree_size", "rough"};
  std::istringstream in(slurp(run_dir + "/stats.csv"));
  std::string line;
  std::vector<std::size_t> picked;
  std::string text;
  for (bool header = true; std::getline(in, line); header = false) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(cell);
    if (header) {
      for (const std::string& c : kColumns) {
        const auto it = std::find(cells.begin(), cells.end(), c);
        if (it == cells.end()) return "stats.csv has no column " + c;
        picked.push_back(static_cast<std::size_t>(it - cells.begin()));
      }
    }
    for (const std::size_t i : picked)
      text += (i < cells.size() ? cells[i] : std::string("?")) + ",";
    text += "\n";
  }
  text += slurp(run_dir + "/best.xml");
  text += slurp(run_dir + "/pool.xml");
  // FNV-1a, 64 bits: stable across compilers and runs, unlike std::hash.
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

int stats_rows(const std::string& run_dir) {
  if (!std::filesystem::exists(std::filesystem::path(run_dir) / kStatsFile)) return 0;
  try {
    return static_cast<int>(read_stats(run_dir).size());
  } catch (const InputError&) {
    // Removed between the two looks (a test's own clean-up): none.
    return 0;
  }
}

std::string scratch_dir(const std::string& name) {
  return fresh_scratch_dir(name).string();
}

}  // namespace snakebot::testing
