// Faults injected into the real snakebot with strace, at every rename(2) and fsync(2) of a small
// run, not at a sample of them: a SIGKILL at the entry of each (the rename or the fsync never
// happens; every instant between two of them is one of these), and a full disk (ENOSPC) at each
// fsync. After each fault at least one valid checkpoint must be on disk, and the run, resumed
// (or started again when it had written no checkpoint yet), must end exactly as the run never
// interrupted: stats.csv (wall time aside), best.xml, pool.xml, hall_of_fame.xml, summary.json
// "finished", no temporary file left. The same walk covers a resume with --fallback-previous
// from a corrupt checkpoint.xml, which used to copy the corrupt file over the only good one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/base/text_file.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A single-rank run is an MPI singleton; without this Open MPI starts a daemon for each, which
// costs a third of a second per process here, and the walk starts about 160 processes. What
// snakebot does is the same either way.
const bool kNoSingletonDaemon = [] {
  setenv("OMPI_MCA_ess_singleton_isolated", "1", 1);
  return true;
}();

const std::string kSmoke = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke.toml";
// The smoke config cut down: two generations per stage, six genomes, half-second trials. Every
// kind of write still happens: config, best, stats, summary, pool, both checkpoints, the
// curriculum's switch, the stage hand-over and the end.
const std::string kTiny =
    "--set run.stage1_generations=2 run.stage2_generations=2 gp.population_size=6 "
    "gp.pool_size=2 physics.trial_duration_s=0.5";

std::string start_args(const std::string& dir) {
  return "evolve --config " + kSmoke + " --out " + dir + " " + kTiny;
}

// A scratch folder, on tmpfs where there is one: the walk writes about 4000 files, and fsync on a
// disk shared with other jobs costs more than the runs. The faults are injected at the system
// call, so they are the same on either. Removed when the test process ends (tmpfs is memory).
std::string scratch(const std::string& name) {
  struct Cleanup {
    std::vector<fs::path> dirs;
    ~Cleanup() {
      std::error_code ec;
      for (const fs::path& d : dirs)
        fs::remove_all(d, ec);
    }
  };
  static Cleanup cleanup;
  if (!fs::is_directory("/dev/shm")) return scratch_dir("faults_" + name);
  const fs::path dir =
      fs::path("/dev/shm") / ("snakebot_test_" + std::to_string(::getpid()) + "_faults_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  cleanup.dirs.push_back(dir);
  return dir.string();
}

// The command under strace: `inject` is an strace -e inject= expression, e.g.
// "rename:signal=KILL:when=3".
std::string under_strace(const std::string& args, const std::string& syscall,
                         const std::string& inject) {
  return "strace -f -qq -o /dev/null -e trace=" + syscall + " -e inject=" + inject + " " +
         snakebot_command(args);
}

// How many times the snakebot command `args` calls `syscall` (strace -c's count).
int count_calls(const std::string& args, const std::string& syscall) {
  const std::string table = scratch("count_" + syscall) + "/calls.txt";
  const CommandResult r = run_command("strace -f -qq -c -o " + table + " -e trace=" + syscall +
                                      " " + snakebot_command(args));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(slurp(table));
  for (std::string line; std::getline(in, line);) {
    std::istringstream cells(line);
    std::vector<std::string> words;
    for (std::string w; cells >> w;)
      words.push_back(w);
    // "% time  seconds  usecs/call  calls  [errors]  syscall"
    if (words.size() >= 5 && words.back() == syscall) return std::stoi(words[3]);
  }
  ADD_FAILURE() << "no count of " << syscall << " in " << slurp(table);
  return 0;
}

// The calls of a whole run started in the scratch folder `dir`.
int calls_of_a_run(const std::string& dir, const std::string& syscall) {
  fs::remove_all(dir);
  const int n = count_calls(start_args(dir), syscall);
  fs::remove_all(dir);
  return n;
}

// The calls of `command` + DIR run on a copy DIR of the run folder `from`.
int calls_on_a_copy(const std::string& from, const std::string& command, const std::string& dir,
                    const std::string& syscall) {
  fs::remove_all(dir);
  fs::copy(from, dir, fs::copy_options::recursive);
  const int n = count_calls(command + dir, syscall);
  fs::remove_all(dir);
  return n;
}

bool valid_checkpoint(const fs::path& file) {
  if (!fs::exists(file)) return false;
  try {
    read_checkpoint(file.string());
    return true;
  } catch (const InputError&) {
    return false;
  }
}

void expect_no_temporary_file(const std::string& dir, const std::string& label) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(temporary_file_target(e.path().filename().string()), std::nullopt)
        << label << ": " << e.path();
}

void expect_same_finished_run(const std::string& ref, const std::string& dir,
                              const std::string& label) {
  EXPECT_EQ(stats_without_wall(dir), stats_without_wall(ref)) << label;
  EXPECT_EQ(slurp(dir + "/best.xml"), slurp(ref + "/best.xml")) << label;
  EXPECT_EQ(slurp(dir + "/pool.xml"), slurp(ref + "/pool.xml")) << label;
  EXPECT_EQ(slurp(dir + "/hall_of_fame.xml"), slurp(ref + "/hall_of_fame.xml")) << label;
  const std::optional<RunSummary> s = read_summary(dir);
  ASSERT_TRUE(s.has_value()) << label;
  EXPECT_EQ(s->status, RunStatus::Finished) << label;
  expect_no_temporary_file(dir, label);
}

// strace must be there: a fault test that skips would prove nothing.
void require_strace() {
  const CommandResult r = run_command("strace -V");
  ASSERT_EQ(r.exit_code, 0) << "strace is needed for the fault tests: apt-get install strace "
                               "(scripts/install-deps.sh installs it)";
}

// The uninterrupted tiny run.
const std::string& reference() {
  static const std::string dir = [] {
    const std::string d = scratch("reference") + "/run";
    const CommandResult r = run_command(snakebot_command(start_args(d)));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

// Kills the tiny run at every call of `syscall`, one run per call, and checks each as the file
// comment says. Returns the number of kill points that came before the first checkpoint.
int kill_at_every(const std::string& syscall) {
  const std::string base = scratch("kill_" + syscall);
  const int calls = calls_of_a_run(base + "/count", syscall);
  EXPECT_GT(calls, 20) << syscall;
  int before_first_checkpoint = 0;
  for (int k = 1; k <= calls; ++k) {
    const std::string label = syscall + " " + std::to_string(k) + " of " + std::to_string(calls);
    const std::string dir = base + "/run";
    fs::remove_all(dir);
    const CommandResult killed = run_command(
        under_strace(start_args(dir), syscall, syscall + ":signal=KILL:when=" + std::to_string(k)));
    EXPECT_EQ(killed.exit_code, 128 + 9) << label << "\n" << killed.output;
    // The rule: from the first checkpoint on, checkpoint.xml is always a valid one.
    const bool any =
        fs::exists(dir + "/checkpoint.xml") || fs::exists(dir + "/checkpoint.prev.xml");
    if (any)
      EXPECT_TRUE(valid_checkpoint(dir + "/checkpoint.xml")) << label;
    else
      ++before_first_checkpoint;
    // Resumed, or started again in the same folder when nothing was checkpointed yet.
    const CommandResult rest =
        run_command(snakebot_command(any ? "evolve --resume " + dir : start_args(dir)));
    EXPECT_EQ(rest.exit_code, 0) << label << "\n" << rest.output;
    if (rest.exit_code == 0) expect_same_finished_run(reference(), dir, label);
  }
  // Some kill points fall before the first checkpoint, most after it.
  EXPECT_GT(before_first_checkpoint, 0) << syscall;
  EXPECT_LT(before_first_checkpoint, calls / 2) << syscall;
  std::printf("faults: %d kills at %s, %d before the first checkpoint\n", calls, syscall.c_str(),
              before_first_checkpoint);
  return before_first_checkpoint;
}

TEST(Faults, KilledAtEveryRenameOfARunItResumesIdentical) {
  require_strace();
  kill_at_every("rename");
}

TEST(Faults, KilledAtEveryFsyncOfARunItResumesIdentical) {
  require_strace();
  kill_at_every("fsync");
}

// A run killed in stage 2 whose checkpoint.xml then had one byte flipped: only
// checkpoint.prev.xml is good.
std::string corrupt_run(const std::string& base) {
  const std::string dir = base + "/corrupt";
  const int renames = calls_of_a_run(base + "/count", "rename");
  // Killed at the rename three before the last: the final checkpoint and summary not written.
  const CommandResult killed = run_command(under_strace(
      start_args(dir), "rename", "rename:signal=KILL:when=" + std::to_string(renames - 3)));
  EXPECT_EQ(killed.exit_code, 128 + 9) << killed.output;
  EXPECT_TRUE(valid_checkpoint(dir + "/checkpoint.prev.xml"));
  std::string text = slurp(dir + "/checkpoint.xml");
  text[text.size() / 2] ^= 1;
  std::ofstream(dir + "/checkpoint.xml", std::ios::trunc | std::ios::binary) << text;
  EXPECT_FALSE(valid_checkpoint(dir + "/checkpoint.xml"));
  return dir;
}

TEST(Faults, AFallbackResumeKilledAtEveryRenameAndFsyncKeepsAValidCheckpoint) {
  require_strace();
  const std::string base = scratch("fallback");
  const std::string corrupt = corrupt_run(base);
  const std::string resume = "evolve --fallback-previous --resume ";
  for (const std::string syscall : {"rename", "fsync"}) {
    const int calls = calls_on_a_copy(corrupt, resume, base + "/count", syscall);
    EXPECT_GE(calls, 5) << syscall;
    for (int k = 1; k <= calls; ++k) {
      const std::string label =
          "fallback, " + syscall + " " + std::to_string(k) + " of " + std::to_string(calls);
      const std::string dir = base + "/run";
      fs::remove_all(dir);
      fs::copy(corrupt, dir, fs::copy_options::recursive);
      const CommandResult killed = run_command(
          under_strace(resume + dir, syscall, syscall + ":signal=KILL:when=" + std::to_string(k)));
      EXPECT_EQ(killed.exit_code, 128 + 9) << label << "\n" << killed.output;
      EXPECT_TRUE(valid_checkpoint(dir + "/checkpoint.xml") ||
                  valid_checkpoint(dir + "/checkpoint.prev.xml"))
          << label << ": no valid checkpoint left";
      const CommandResult rest = run_command(snakebot_command(resume + dir));
      ASSERT_EQ(rest.exit_code, 0) << label << "\n" << rest.output;
      expect_same_finished_run(reference(), dir, label);
    }
    std::printf("faults: %d kills at %s of a --fallback-previous resume\n", calls, syscall.c_str());
  }
}

TEST(Faults, ADiskFullAtEveryFsyncOfAFallbackResumeLosesNoCheckpoint) {
  require_strace();
  const std::string base = scratch("enospc");
  const std::string corrupt = corrupt_run(base);
  const std::string resume = "evolve --fallback-previous --resume ";
  const int calls = calls_on_a_copy(corrupt, resume, base + "/count", "fsync");
  for (int k = 1; k <= calls; ++k) {
    const std::string label =
        "ENOSPC at fsync " + std::to_string(k) + " of " + std::to_string(calls);
    const std::string dir = base + "/run";
    fs::remove_all(dir);
    fs::copy(corrupt, dir, fs::copy_options::recursive);
    const CommandResult full = run_command(
        under_strace(resume + dir, "fsync", "fsync:error=ENOSPC:when=" + std::to_string(k)));
    EXPECT_EQ(full.exit_code, 1) << label << "\n" << full.output;
    EXPECT_THAT(full.output, HasSubstr("No space left on device")) << label;
    EXPECT_TRUE(valid_checkpoint(dir + "/checkpoint.xml") ||
                valid_checkpoint(dir + "/checkpoint.prev.xml"))
        << label << ": no valid checkpoint left";
    expect_no_temporary_file(dir, label);
    const CommandResult rest = run_command(snakebot_command(resume + dir));
    ASSERT_EQ(rest.exit_code, 0) << label << "\n" << rest.output;
    expect_same_finished_run(reference(), dir, label);
  }
  std::printf("faults: ENOSPC at %d fsyncs of a --fallback-previous resume\n", calls);
}

}  // namespace
}  // namespace snakebot::testing
