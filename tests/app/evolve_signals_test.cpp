// `snakebot evolve` stopped or killed mid-run, on one rank and under mpirun (SIGKILL, SIGTERM,
// SIGUSR1, a dead worker, a killed job, signals to mpirun itself), and resumed: identical to an
// uninterrupted run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/run/checkpoint.hpp"
#include "common/run/run_summary.hpp"
#include "evolve_fixture.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(Evolve, KilledAtSeveralPointsAndResumedEndsIdentical) {
  const std::string dir = scratch_dir("sigkill") + "/run";
  int pid = start_background(snakebot_command(evolve(dir, kLong)), dir + ".log0");
  ASSERT_TRUE(wait_for_rows(dir, 2, pid));
  ASSERT_TRUE(signal_mid_run(pid, dir, kLongRows, {{pid}, SIGKILL}));
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  EXPECT_TRUE(interrupted(dir, RunStatus::Running, kLongRows));
  // Resume and kill again further on, then resume to the end.
  for (int rows : {8, 15}) {
    pid = start_background(snakebot_command("evolve --resume " + dir),
                           dir + ".log" + std::to_string(rows));
    ASSERT_TRUE(wait_for_rows(dir, rows, pid));
    ASSERT_TRUE(signal_mid_run(pid, dir, kLongRows, {{pid}, SIGKILL}));
    EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
    EXPECT_TRUE(interrupted(dir, RunStatus::Running, kLongRows));
  }
  const CommandResult r = run_command(snakebot_command("evolve --resume " + dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_run(long_reference_run(), dir);
}

// The helpers that make a signal's point certain fail, sending nothing, when there is no run to
// interrupt: a finished run, a process that has ended; and a finished run is not interrupted.
TEST(Evolve, SignalMidRunRefusesWhatIsNotARunMidRun) {
  const std::string& dir = reference_run();
  EXPECT_FALSE(interrupted(dir, std::nullopt, 6));
  EXPECT_FALSE(interrupted(dir, RunStatus::Finished, 6));
  // A live process beside a finished run: stopped, checked, let go, and not signalled.
  const int sleeper = start_background("sleep 60", dir + ".sleep.log");
  const ::testing::AssertionResult finished = signal_mid_run(sleeper, dir, 6, {{sleeper}, SIGTERM});
  EXPECT_FALSE(finished);
  // Refused by the check that comes before the kill.
  EXPECT_THAT(finished.message(), HasSubstr("summary.json does not say \"running\""));
  EXPECT_FALSE(child_ended(sleeper));
  EXPECT_EQ(signal_and_wait(sleeper, SIGKILL), 128 + SIGKILL);
  // An ended process (reaped: no such process any more).
  const ::testing::AssertionResult gone = signal_mid_run(sleeper, dir, 6, {{sleeper}, SIGTERM});
  EXPECT_FALSE(gone);
  EXPECT_THAT(gone.message(), HasSubstr("is gone"));
}

TEST(Evolve, SigtermStopsWithAValidCheckpointAndExitZero) {
  const std::string dir = scratch_dir("sigterm") + "/run";
  const int pid = start_background(snakebot_command(evolve(dir, kLong)), dir + ".log");
  ASSERT_TRUE(wait_for_rows(dir, 2, pid));
  ASSERT_TRUE(signal_mid_run(pid, dir, kLongRows, {{pid}, SIGTERM, true}));
  EXPECT_EQ(wait_for(pid), 0);
  EXPECT_THAT(slurp(dir + ".log"), HasSubstr("resume with: snakebot evolve --resume " + dir));
  EXPECT_TRUE(interrupted(dir, RunStatus::Stopped, kLongRows));
  const CommandResult r = run_command(snakebot_command("evolve --resume " + dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_run(long_reference_run(), dir);
}

TEST(Evolve, SigtermUnderMpirunStopsEveryRankCleanly) {
  const std::string dir = scratch_dir("sigterm_mpi") + "/run";
  // USR1 is what Slurm's --signal=B:USR1 delivers to mpirun, which passes it on to the ranks.
  const int pid = start_background(snakebot_command(evolve(dir, kLong), 3), dir + ".log");
  ASSERT_TRUE(wait_for_rows(dir, 2, pid));
  const int master = find_rank_process(dir, 0);
  ASSERT_GT(master, 0);
  ASSERT_TRUE(signal_mid_run(master, dir, kLongRows, {{pid}, SIGUSR1, true}));
  EXPECT_EQ(wait_for(pid), 0) << slurp(dir + ".log");
  EXPECT_TRUE(interrupted(dir, RunStatus::Stopped, kLongRows));
  const CommandResult r = run_command(snakebot_command("evolve --resume " + dir, 2));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_run(long_reference_run(), dir);
}

// With fresh trial seeds and maps every generation and the pool stop, a run killed on 3 ranks
// and resumed on 2 is the uninterrupted single-rank run. Only mpirun is killed: its ranks go on
// until they notice it is gone (about a second; docs/manual.md), so the run must last longer:
// 60 stage-2 generations, at least 40 of them to go at the kill (about 1.8 s on 3 ranks, idle).
TEST(Evolve, GenerationPoliciesResumeIdenticallyOnAnyRankCount) {
  const std::string base = scratch_dir("generation_policies");
  const std::string set =
      "--set fitness.trial_seeds=generation fitness.map=generation run.stage1_stop=pool "
      "run.stage2_generations=60";
  const int total_rows = 3 + 60;
  const CommandResult whole = run_command(snakebot_command(evolve(base + "/whole", set)));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  ASSERT_EQ(stats_rows(base + "/whole"), total_rows);
  const std::string dir = base + "/killed";
  const int pid = start_background(snakebot_command(evolve(dir, set), 3), dir + ".log");
  ASSERT_TRUE(wait_for_rows(dir, 3, pid));
  const int master = find_rank_process(dir, 0);
  ASSERT_GT(master, 0);
  ASSERT_TRUE(signal_mid_run(master, dir, total_rows, {{pid}, SIGKILL}, 40));
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  ASSERT_TRUE(wait_for_ranks_to_end(dir, 3));
  EXPECT_TRUE(interrupted(dir, std::nullopt, total_rows));
  const CommandResult r = run_command(snakebot_command("evolve --resume " + dir, 2));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_run(base + "/whole", dir);
  EXPECT_EQ(format_summary(testing::summary_without_processes(dir)),
            format_summary(testing::summary_without_processes(base + "/whole")));
  // The policies are part of the evolution: resuming with another one is refused.
  const CommandResult other =
      run_command(snakebot_command("evolve --resume " + dir + " --set fitness.map=run"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("fitness.map: 'generation' -> 'run'"));
}

TEST(Evolve, AWorkerThatDiesEndsTheJobNamingItAndResumeContinues) {
  const std::string dir = scratch_dir("deadworker") + "/run";
  const int pid = start_background(snakebot_command(evolve(dir, kLong), 3), dir + ".log");
  ASSERT_TRUE(wait_for_rows(dir, 2, pid));
  const int master = find_rank_process(dir, 0);
  const int worker = find_rank_process(dir, 2);
  ASSERT_GT(master, 0);
  ASSERT_GT(worker, 0);
  ASSERT_TRUE(signal_mid_run(master, dir, kLongRows, {{worker}, SIGKILL}));
  // mpirun notices the dead rank and ends the job (SIGTERM to every rank, SIGKILL a second
  // later); no hang. Before the end the master names the silent rank, leaves summary.json
  // "stopped" at the last checkpoint and says how to resume.
  EXPECT_NE(wait_for(pid), 0);
  if (!SNAKEBOT_MPIEXEC_OPENMPI) {
    // MPICH's mpiexec (Hydra) kills every rank at once, the master too, and says so: the
    // master has no time to write anything, and the last checkpoint is what a resume continues.
    EXPECT_THAT(slurp(dir + ".log"), HasSubstr("BAD TERMINATION"));
    EXPECT_TRUE(interrupted(dir, std::nullopt, kLongRows));
    const CommandResult r = run_command(snakebot_command("evolve --resume " + dir, 2));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    expect_same_run(long_reference_run(), dir);
    return;
  }
  EXPECT_THAT(slurp(dir + ".log"), ::testing::ContainsRegex("rank 2|process rank 2"));
  const std::string log = slurp(dir + "/log.txt");
  EXPECT_THAT(log, HasSubstr("worker rank(s) 2 still silent"));
  EXPECT_THAT(log, HasSubstr("resume with: snakebot evolve --resume " + dir));
  const std::optional<RunSummary> summary = read_summary(dir);
  ASSERT_TRUE(summary.has_value());
  EXPECT_EQ(summary->status, RunStatus::Stopped);
  EXPECT_TRUE(interrupted(dir, RunStatus::Stopped, kLongRows));
  const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
  EXPECT_EQ(summary->generation, cp.generation);
  EXPECT_EQ(summary->stage, cp.stage);
  const CommandResult r = run_command(snakebot_command("evolve --resume " + dir, 2));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_run(long_reference_run(), dir);
}

// kill -9 of a whole job, then at once a resume, as a user's wrapper script does: the master may
// still be exiting, holding the folder's lock, when the resume starts; the resume waits for it
// (RunFolderLock) and ends as the uninterrupted run. The job is mpirun's process group and every
// rank: Open MPI puts each rank in a process group of its own, and a rank that outlives mpirun
// is live (it is refused at once, as GenerationPoliciesResumeIdenticallyOnAnyRankCount waits).
TEST(Evolve, AWholeJobKilledWithSigkillIsResumedAtOnce) {
  const std::string dir = scratch_dir("killedjob") + "/run";
  const int pid =
      start_background(snakebot_command(evolve(dir, kLong), 3), dir + ".log", /*own_group=*/true);
  ASSERT_TRUE(wait_for_rows(dir, 2, pid));
  std::vector<int> job = {-pid};
  for (int rank = 0; rank < 3; ++rank) {
    job.push_back(find_rank_process(dir, rank));
    ASSERT_GT(job.back(), 0) << "rank " << rank;
  }
  ASSERT_TRUE(signal_mid_run(job[1], dir, kLongRows, {job, SIGKILL}));
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  const CommandResult r = run_command(snakebot_command("evolve --resume " + dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // A resume, not a finished run: the kill came mid-run.
  EXPECT_THAT(r.output, HasSubstr("resuming run " + dir + " at stage "));
  expect_same_run(long_reference_run(), dir);
}

// SIGTERM or SIGINT to mpirun itself (Ctrl-C in its terminal): Open MPI's mpirun does not pass
// them on; it ends the job (SIGCONT, a second later SIGTERM to every rank, a second after that
// SIGKILL) and exits 1 whatever the ranks did (docs/manual.md, "Checkpoints, signals and
// resume"). The ranks' SIGTERM is a stop like any other: the master stops at a safe point with a
// valid checkpoint that log, summary.json and checkpoint name alike, and the resume is the
// uninterrupted run. A signal to rank 0 instead ends the job with exit 0.
//
// Open MPI's mpirun passes the stop on about a second after its own signal, so the run lasts
// longer: 12 + 60 generations, at least 40 of them to go when mpirun gets the signal (about
// 1.8 s on 3 ranks on the idle development VM; a generation there costs about 45 ms).
TEST(Evolve, SigtermOrSigintToMpirunStopsAtASafePointThoughMpirunExitsOne) {
  const std::string base = scratch_dir("mpirun_signals");
  const std::string set =
      "--set run.stage1_generations=12 run.stage1_stop=generations run.stage2_generations=60";
  const int total_rows = 12 + 60;
  // On 3 ranks, the uninterrupted run the others are compared with (the same on any count).
  const CommandResult whole = run_command(snakebot_command(evolve(base + "/whole", set), 3));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  ASSERT_EQ(stats_rows(base + "/whole"), total_rows);
  for (const int sig : {SIGTERM, SIGINT, 0}) {
    const std::string dir = base + "/run" + std::to_string(sig);
    const int pid = start_background(snakebot_command(evolve(dir, set), 3), dir + ".log");
    ASSERT_TRUE(wait_for_rows(dir, 2, pid));
    const int master = find_rank_process(dir, 0);
    ASSERT_GT(master, 0);
    const auto t0 = std::chrono::steady_clock::now();
    if (sig != 0)
      ASSERT_TRUE(signal_mid_run(master, dir, total_rows, {{pid}, sig}, 40));
    else
      ASSERT_TRUE(signal_mid_run(master, dir, total_rows, {{master}, SIGTERM, true}));
    const int exit_code = wait_for(pid);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Open MPI's mpirun exits 1 after a TERM or INT of its own; MPICH's passes the signal on to
    // the ranks and exits with theirs, 0.
    EXPECT_EQ(exit_code, sig != 0 && SNAKEBOT_MPIEXEC_OPENMPI ? 1 : 0) << "signal " << sig << "\n"
                                                                       << slurp(dir + ".log");
    EXPECT_LT(seconds, 30) << sig;
    EXPECT_TRUE(interrupted(dir, RunStatus::Stopped, total_rows)) << "signal " << sig;
    const std::string log = slurp(dir + "/log.txt");
    // Open MPI's mpirun sends the ranks TERM whatever it got; MPICH's passes the signal itself.
    const int got = SNAKEBOT_MPIEXEC_OPENMPI || sig == 0 ? SIGTERM : sig;
    EXPECT_THAT(log, HasSubstr("stopped by signal " + std::to_string(got) +
                               " at a safe point; the checkpoint of stage "));
    EXPECT_THAT(log, HasSubstr("resume with: snakebot evolve --resume " + dir));
    const std::optional<RunSummary> summary = read_summary(dir);
    ASSERT_TRUE(summary.has_value());
    const CheckpointState cp = read_checkpoint(dir + "/checkpoint.xml");
    EXPECT_EQ(summary->generation, cp.generation);
    EXPECT_THAT(log, HasSubstr("checkpoint of stage " + std::to_string(stage_number(cp.stage)) +
                               " generation " + std::to_string(cp.generation) + " is valid"));
    const CommandResult r = run_command(snakebot_command("evolve --resume " + dir, 3));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    expect_same_run(base + "/whole", dir);
  }
}

}  // namespace
}  // namespace snakebot::testing
