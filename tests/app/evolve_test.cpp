// `snakebot evolve` end to end on configs/smoke.toml: the run folder, identical results for 1-4
// ranks, SIGKILL + resume and SIGTERM + resume identical to an uninterrupted run, and the
// errors (exit code 2) for bad configs and checkpoints.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <vector>

#include "common/genome/genome_key.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSmoke = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke.toml";

std::string evolve(const std::string& out, const std::string& extra = "") {
  return "evolve --config " + kSmoke + " --out " + out + " " + extra;
}

// The reference: an uninterrupted single-rank smoke run, computed once per test process (CTest
// runs each test in its own process, possibly in parallel, hence the folder per test).
const std::string& reference_run() {
  static const std::string dir = [] {
    const std::string d =
        scratch_dir(std::string("reference_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name()) +
        "/run";
    const CommandResult r = run_command(snakebot_command(evolve(d)));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

// Tests that signal or kill a run mid-run use a longer smoke run: stage 2 capped at 20
// generations instead of 3, 23 stats rows. A smoke generation costs about 0.08 s of CPU (the
// 2-core development VM, idle), so a run signalled after its second row has about 1.7 s to go
// on one rank: enough for the test to stop it (SIGSTOP) and check it is mid-run, which is what
// makes the point of the signal certain (signal_mid_run).
const std::string kLong = "--set run.stage2_generations=20";
constexpr int kLongRows = 23;

// The uninterrupted single-rank run with kLong, once per test process.
const std::string& long_reference_run() {
  static const std::string dir = [] {
    const std::string d =
        scratch_dir(std::string("long_reference_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name()) +
        "/run";
    const CommandResult r = run_command(snakebot_command(evolve(d, kLong)));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(stats_rows(d), kLongRows);
    return d;
  }();
  return dir;
}

void expect_same_run(const std::string& a, const std::string& b) {
  EXPECT_EQ(stats_without_wall(a), stats_without_wall(b));
  EXPECT_EQ(slurp(a + "/best.xml"), slurp(b + "/best.xml"));
  EXPECT_EQ(slurp(a + "/pool.xml"), slurp(b + "/pool.xml"));
  EXPECT_EQ(slurp(a + "/hall_of_fame.xml"), slurp(b + "/hall_of_fame.xml"));
}

TEST(Evolve, FinishesAndWritesTheRunFolder) {
  const std::string& dir = reference_run();
  for (const char* f :
       {"config.toml", "stats.csv", "best.xml", "best.txt", "pool.xml", "log.txt", "summary.json",
        "checkpoint.xml", "checkpoint.prev.xml", "hall_of_fame.xml"})
    EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
  const std::string summary = slurp(dir + "/summary.json");
  EXPECT_THAT(summary, HasSubstr("\"status\": \"finished\""));
  EXPECT_THAT(summary, HasSubstr("\"approach\": \"gt\""));
  // Stage 1 (3 generations) then stage 2: the header and the rows in order.
  const std::string stats = slurp(dir + "/stats.csv");
  EXPECT_THAT(stats, HasSubstr(std::string(kStatsHeader) + "\n1,0,"));
  EXPECT_THAT(stats, HasSubstr("\n1,2,"));
  EXPECT_THAT(stats, HasSubstr("\n2,0,"));
  // The operators' give-ups of each generation's breeding (none for a stage's generation 0, which
  // is not bred), summed in summary.json with the trial incidents.
  const std::vector<StatsRow> rows = read_stats(dir);
  ASSERT_FALSE(rows.empty());
  ASSERT_TRUE(rows[0].incidents.has_value());
  EXPECT_EQ(rows[0].incidents->crossover_give_ups + rows[0].incidents->mutation_give_ups, 0u);
  const std::optional<Incidents> total = total_incidents(rows);
  ASSERT_TRUE(total.has_value());
  const std::optional<RunSummary> parsed = read_summary(dir);
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->crossover_give_ups, total->crossover_give_ups);
  EXPECT_EQ(parsed->mutation_give_ups, total->mutation_give_ups);
  EXPECT_EQ(parsed->unstable_trials, total->unstable_trials);
  EXPECT_THAT(slurp(dir + "/log.txt"), HasSubstr("stage 2 gen"));
}

// The smoke run's results, pinned: a change of results anywhere (operators, physics, trials,
// seeding) shows here and must be explained in its commit. Issue 21 changed them (the paper scene
// preset, the pool re-run from the hall of fame; then run.pool_trials 5 -> 1 by its measurement);
// the run of before is pinned too, under the settings that give it back (kEasyV1).
const char* const kSmokeDigest = "d0a841a8327329a7";
const char* const kEasyV1 = "--set scene.preset=\"easy-v1\" run.pool_from=\"last_generation\"";
const char* const kEasyV1SmokeDigest = "e8bb6527bd6288b3";

TEST(Evolve, TheEasyV1SceneAndLastGenerationPoolGiveTheRunOfBefore) {
  const std::string dir = scratch_dir("easy_v1") + "/run";
  const CommandResult r = run_command(snakebot_command(evolve(dir, kEasyV1)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(results_digest(dir), kEasyV1SmokeDigest);
}

TEST(Evolve, IdenticalForOneTwoThreeAndFourRanks) {
  EXPECT_EQ(results_digest(reference_run()), kSmokeDigest);
  const std::string base = scratch_dir("ranks");
  for (int ranks : {2, 3, 4}) {
    const std::string dir = base + "/np" + std::to_string(ranks);
    const CommandResult r = run_command(snakebot_command(evolve(dir), ranks));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    expect_same_run(reference_run(), dir);
    EXPECT_EQ(results_digest(dir), kSmokeDigest) << ranks << " ranks";
  }
}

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

// summary.json and the log give the memory and CPU time of every process, to size jobs: the
// master's alone when it runs the trials itself, each worker rank's under mpirun.
TEST(Evolve, TheSummaryGivesEveryRanksPeakMemoryAndCpuTime) {
  const std::optional<RunSummary> one = read_summary(reference_run());
  ASSERT_TRUE(one.has_value());
  ASSERT_TRUE(one->master_peak_rss_mib.has_value());
  EXPECT_GT(*one->master_peak_rss_mib, 1.0);
  EXPECT_LT(*one->master_peak_rss_mib, 1000.0);
  EXPECT_TRUE(one->worker_peak_rss_mib.empty());
  const std::string dir = scratch_dir("usage") + "/run";
  const CommandResult r = run_command(snakebot_command(evolve(dir), 3));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("worker ranks (2 of 2 reported): peak memory "));
  const std::optional<RunSummary> three = read_summary(dir);
  ASSERT_TRUE(three.has_value());
  ASSERT_EQ(three->worker_peak_rss_mib.size(), 2u);
  ASSERT_EQ(three->worker_cpu_seconds.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_TRUE(three->worker_peak_rss_mib[k].has_value()) << "rank " << k + 1;
    EXPECT_GT(*three->worker_peak_rss_mib[k], 1.0);
    EXPECT_LT(*three->worker_peak_rss_mib[k], 1000.0);
    ASSERT_TRUE(three->worker_cpu_seconds[k].has_value());
    // Each worker ran some of the trials (a few ms of CPU each at least).
    EXPECT_GT(*three->worker_cpu_seconds[k], 0.01);
  }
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

TEST(Evolve, EachApproachHasItsStages) {
  const std::string base = scratch_dir("approaches");
  const CommandResult c =
      run_command(snakebot_command(evolve(base + "/canonical", "--set run.approach=canonical")));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const std::string stats = slurp(base + "/canonical/stats.csv");
  EXPECT_THAT(stats, HasSubstr("\n2,0,"));
  EXPECT_THAT(stats, HasSubstr("\n2,3,"));  // canonical_generations = 4 in smoke.toml
  EXPECT_THAT(stats, ::testing::Not(HasSubstr("\n1,")));
  EXPECT_FALSE(fs::exists(base + "/canonical/pool.xml"));
  const CommandResult s =
      run_command(snakebot_command(evolve(base + "/seeding", "--set run.approach=seeding")));
  ASSERT_EQ(s.exit_code, 0) << s.output;
  // Stage 1 is the same for seeding and GT (same seed): the same pool.
  EXPECT_EQ(slurp(base + "/seeding/pool.xml"), slurp(reference_run() + "/pool.xml"));
  // Stage 2 from a pool file skips stage 1.
  const CommandResult p = run_command(snakebot_command(
      evolve(base + "/from_pool", "--seed-pool " + reference_run() + "/pool.xml")));
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_THAT(slurp(base + "/from_pool/stats.csv"), ::testing::Not(HasSubstr("\n1,")));
}

// Trials in which a segment gets over the walls score 0 and are counted, in summary.json and the
// log: with 5 cm walls the random genomes' bends lift segments over them; with the default walls
// none of the smoke run's trials escapes.
TEST(Evolve, EscapedTrialsAreCountedInTheSummaryAndTheLog) {
  const std::string dir = scratch_dir("escaped") + "/run";
  const CommandResult r = run_command(snakebot_command(evolve(
      dir, "--set run.approach=canonical --set scene.wall_height_m=0.05 --set scene.lid=open")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Every generation's counts in stats.csv, their sums in summary.json.
  const std::vector<StatsRow> rows = read_stats(dir);
  const std::optional<Incidents> total = total_incidents(rows);
  ASSERT_TRUE(total.has_value());
  EXPECT_GT(total->escaped_trials, 0u);
  const std::optional<RunSummary> summary = read_summary(dir);
  ASSERT_TRUE(summary.has_value());
  EXPECT_EQ(summary->escaped_trials, total->escaped_trials);
  EXPECT_EQ(summary->unstable_trials, total->unstable_trials);
  EXPECT_THAT(slurp(dir + "/log.txt"), HasSubstr(" escaped of "));
  EXPECT_EQ(read_summary(reference_run())->escaped_trials, 0u);
}

TEST(Evolve, BadConfigsAreExitCodeTwoNamingKeyAndLine) {
  const std::string base = scratch_dir("badconfig");
  const auto with_config = [&](const std::string& text) {
    std::ofstream(base + "/bad.toml") << text;
    return run_command(
        snakebot_command("evolve --config " + base + "/bad.toml --out " + base + "/run"));
  };
  CommandResult r = with_config("[run]\napproach = \"gt\"\nsed = 3\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.toml:3: unknown key \"run.sed\""));
  r = with_config("[gp]\npopulation_size = \"many\"\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.toml:2: key \"gp.population_size\" must be an integer"));
  r = with_config("[gp]\nmutation_rate = 1.5\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("\"gp.mutation_rate\" = 1.5 is out of range"));
  r = with_config("[run\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.toml:1"));
  r = run_command(snakebot_command("evolve --config /nonexistent.toml --out " + base + "/run"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(base + "/run/checkpoint.xml"));
  // A folder, a device and an empty file are no config (each would have started a paper-size run
  // with every default).
  for (const std::string& config : {base, std::string("/dev/null")}) {
    r = run_command(snakebot_command("evolve --config " + config + " --out " + base + "/run"));
    EXPECT_EQ(r.exit_code, 2) << config;
    EXPECT_THAT(r.output, HasSubstr(config + ": not a regular file"));
  }
  r = with_config("# nothing but a comment\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.toml: the config holds no keys"));
  EXPECT_FALSE(fs::exists(base + "/run"));
  // A 2 MB value is quoted in a line of readable length.
  r = with_config("[run]\napproach = \"" + std::string(2'000'000, 'x') + "\"\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.toml:2: key \"run.approach\" must be one of"));
  EXPECT_LT(r.output.size(), 400u) << r.output.substr(0, 400);
}

TEST(Evolve, BadCheckpointsAreExitCodeTwoAndFallbackIsOnlyOnRequest) {
  const std::string dir = scratch_dir("badcheckpoint") + "/run";
  const int pid = start_background(snakebot_command(evolve(dir, kLong)), dir + ".log");
  ASSERT_TRUE(wait_for_rows(dir, 3, pid));
  ASSERT_TRUE(signal_mid_run(pid, dir, kLongRows, {{pid}, SIGKILL}));
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  ASSERT_TRUE(interrupted(dir, RunStatus::Running, kLongRows));
  // Truncate the current checkpoint.
  const std::string text = slurp(dir + "/checkpoint.xml");
  std::ofstream(dir + "/checkpoint.xml", std::ios::trunc) << text.substr(0, text.size() / 2);
  CommandResult r = run_command(snakebot_command("evolve --resume " + dir));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr(dir + "/checkpoint.xml"));
  EXPECT_THAT(r.output, HasSubstr("--fallback-previous"));
  // A config change that alters the evolution is refused, naming the key.
  r = run_command(snakebot_command("evolve --resume " + dir +
                                   " --fallback-previous --set gp.mutation_rate=0.5"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("gp.mutation_rate"));
  r = run_command(snakebot_command("evolve --resume " + dir + " --fallback-previous"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("falling back to"));
  expect_same_run(long_reference_run(), dir);
}

// The names in a folder, sorted.
std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// --out into a folder of the user's: refused, and nothing in it changed or added (no lock file).
TEST(Evolve, OutIntoAFolderThatIsNotARunIsRefusedAndLeftAlone) {
  const std::string dir = scratch_dir("userfolder") + "/mine";
  fs::create_directories(dir);
  std::ofstream(dir + "/stats.csv") << "my,own,table\n";
  std::ofstream(dir + "/config.toml") << "[run]\nseed = 3\n";
  std::ofstream(dir + "/log.txt") << "my log\n";
  const std::vector<std::string> before = names_in(dir);
  const CommandResult r = run_command(snakebot_command(evolve(dir)));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--out " + dir + ": exists and is not a run folder"));
  EXPECT_EQ(names_in(dir), before);
  EXPECT_EQ(slurp(dir + "/stats.csv"), "my,own,table\n");
  EXPECT_EQ(slurp(dir + "/config.toml"), "[run]\nseed = 3\n");
  EXPECT_EQ(slurp(dir + "/log.txt"), "my log\n");
  std::ofstream(dir + "/file") << "x";
  const CommandResult f = run_command(snakebot_command(evolve(dir + "/file")));
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_THAT(f.output, HasSubstr("exists and is not a folder"));
}

// A second process on a running run folder (--resume, --out, or an experiment's task) is refused
// naming the first; the first goes on.
TEST(Evolve, ARunFolderTakesOneProcessAtATime) {
  const std::string dir = scratch_dir("lock") + "/run";
  const int total_rows = 40 + 3;
  const int pid = start_background(
      snakebot_command(evolve(dir, "--set run.stage1_generations=40 run.stage1_stop=generations")),
      dir + ".log");
  ASSERT_TRUE(wait_for_rows(dir, 1, pid));
  const CommandResult resume = run_command(snakebot_command("evolve --resume " + dir));
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_THAT(resume.output,
              HasSubstr(dir + ": in use by snakebot process " + std::to_string(pid) + " on "));
  EXPECT_THAT(resume.output, HasSubstr("kill -TERM " + std::to_string(pid)));
  const CommandResult again = run_command(snakebot_command(
      evolve(dir, "--set run.stage1_generations=40 run.stage1_stop=generations"), 2));
  EXPECT_EQ(again.exit_code, 2);
  // Still mid-run now, so it held the folder throughout the two attempts.
  ASSERT_TRUE(signal_mid_run(pid, dir, total_rows, {{pid}, SIGTERM, true}));
  EXPECT_EQ(wait_for(pid), 0);
  EXPECT_TRUE(interrupted(dir, RunStatus::Stopped, total_rows));
  // The first wrote the log alone.
  EXPECT_THAT(slurp(dir + "/log.txt"), ::testing::Not(HasSubstr("resuming run")));
  const CommandResult after = run_command(snakebot_command("evolve --resume " + dir));
  EXPECT_EQ(after.exit_code, 0) << after.output;
}

TEST(Evolve, ResumeOfAFolderThatHoldsNoRunSaysWhatItIs) {
  const std::string base = scratch_dir("resumewhat");
  CommandResult r = run_command(snakebot_command("evolve --resume " + base + "/nonexist"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr(base + "/nonexist: no such folder; --resume takes the folder"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("could not be opened")));
  std::ofstream(base + "/file") << "x";
  r = run_command(snakebot_command("evolve --resume " + base + "/file"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr(base + "/file: not a folder"));
  fs::create_directories(base + "/empty");
  r = run_command(snakebot_command("evolve --resume " + base + "/empty --config " + kSmoke));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr(base + "/empty: not a run folder (no checkpoint.xml)"));
  // A run stopped before its first checkpoint: the message gives the command that starts it
  // again, and that command works in the same folder.
  const std::string dir = base + "/early";
  // What a run killed in its first generation leaves: its config.toml, its log, its lock.
  fs::create_directories(dir);
  fs::copy_file(reference_run() + "/config.toml", dir + "/config.toml");
  std::ofstream(dir + "/log.txt") << "[2026-12-16 10:00:00] run " << dir << ": approach gt\n";
  std::ofstream(dir + "/run.lock") << "1 vm\n";
  r = run_command(snakebot_command("evolve --resume " + dir));
  EXPECT_EQ(r.exit_code, 2);
  const std::string again = "snakebot evolve --config " + dir + "/config.toml --out " + dir;
  EXPECT_THAT(r.output, HasSubstr("nothing to resume; start it again with: " + again));
  r = run_command(snakebot_command("evolve --config " + dir + "/config.toml --out " + dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_run(reference_run(), dir);
}

// config.toml deleted: the resume reads the checkpoint's copy, says so, writes config.toml again,
// and ends as the uninterrupted run. hall_of_fame.xml deleted or damaged: written again from the
// checkpoint's hall. Temporary files of killed writes are removed.
TEST(Evolve, ResumeRepairsTheFolderFromTheCheckpoint) {
  const std::string dir = scratch_dir("repair") + "/run";
  const int pid = start_background(snakebot_command(evolve(dir, kLong)), dir + ".log");
  ASSERT_TRUE(wait_for_rows(dir, 3, pid));
  ASSERT_TRUE(signal_mid_run(pid, dir, kLongRows, {{pid}, SIGKILL}));
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  ASSERT_TRUE(interrupted(dir, RunStatus::Running, kLongRows));
  const std::string config = slurp(dir + "/config.toml");
  fs::remove(dir + "/config.toml");
  std::ofstream(dir + "/hall_of_fame.xml", std::ios::trunc) << "<hall_of_fame";
  std::ofstream(dir + "/checkpoint.xml.tmp.99999999.3") << "<checkpoint";
  std::ofstream(dir + "/stats.csv.tmp.99999999.4") << "stage";
  const CommandResult r = run_command(snakebot_command("evolve --resume " + dir, 2));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("config.toml was missing: resumed with the checkpoint's copy"));
  // These two, and any the SIGKILL left.
  EXPECT_THAT(r.output, HasSubstr("temporary file(s) of writes that were interrupted: "));
  EXPECT_THAT(r.output, HasSubstr("checkpoint.xml.tmp.99999999.3"));
  EXPECT_THAT(r.output, HasSubstr("stats.csv.tmp.99999999.4"));
  for (const std::string& name : names_in(dir))
    EXPECT_EQ(temporary_file_target(name), std::nullopt) << name;
  EXPECT_EQ(slurp(dir + "/config.toml"), config);
  expect_same_run(long_reference_run(), dir);
}

// Killed between its final checkpoint and its final summary.json, a run stayed "running" for
// ever: resume said "already finished" and `report` left it out. Resume repairs summary.json.
TEST(Evolve, AFinishedRunWhoseSummaryWasNotWrittenIsRepairedByResume) {
  const std::string dir = scratch_dir("finalsummary") + "/run";
  fs::create_directories(dir);
  fs::copy(reference_run(), dir, fs::copy_options::recursive);
  const std::string finished = slurp(dir + "/summary.json");
  RunSummary running = *read_summary(dir);
  running.status = RunStatus::Running;
  write_summary(dir, running);
  CommandResult r = run_command(snakebot_command("evolve --resume " + dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("the run had finished, but summary.json said \"running\""));
  EXPECT_EQ(slurp(dir + "/summary.json"), finished);
  expect_same_run(reference_run(), dir);
  // Then it is a finished run like any other.
  r = run_command(snakebot_command("evolve --resume " + dir));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("the run has already finished; nothing to resume"));
  // No summary at all (deleted, or killed before the first): written too.
  fs::remove(dir + "/summary.json");
  r = run_command(snakebot_command("evolve --resume " + dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_summary(dir)->status, RunStatus::Finished);
}

// Hand edits with the digest recomputed: the digest shows the file is whole, the checks against
// the config that it is a state of this run. Each is exit 2 naming the file, at once.
TEST(Evolve, HandEditedCheckpointsAreRefusedAgainstTheirConfig) {
  const std::string dir = scratch_dir("handedited") + "/run";
  fs::create_directories(dir);
  fs::copy(reference_run(), dir, fs::copy_options::recursive);
  // The last checkpoint of the run before it finished: stage 2, generation 2, running.
  const CheckpointState good = read_checkpoint(dir + "/checkpoint.prev.xml");
  ASSERT_EQ(good.status, RunStatus::Running);
  fs::remove(dir + "/checkpoint.prev.xml");
  const auto resume_with = [&](const std::string& text) {
    std::ofstream(dir + "/checkpoint.xml", std::ios::trunc | std::ios::binary) << text;
    return run_command(snakebot_command("evolve --resume " + dir));
  };
  const auto edited = [&](const std::function<void(CheckpointState&)>& edit) {
    CheckpointState s = good;
    edit(s);
    return checkpoint_to_text(s);
  };
  struct Case {
    std::string text;
    std::string says;
  };
  const std::vector<Case> cases = {
      {edited([](CheckpointState& s) { s.population.resize(3), s.fitness.resize(3); }),
       "<population> holds 3 genomes, and gp.population_size is 10"},
      {edited([](CheckpointState& s) {
         s.population.resize(11, s.population[0]);
         s.fitness.resize(11, 1.0);
       }),
       "<population> holds 11 genomes"},
      {edited([](CheckpointState& s) { s.population.clear(), s.fitness.clear(); }),
       "<population> holds 0 genomes"},
      {edited([](CheckpointState& s) { s.generation = 4294967295u; }),
       "<state> generation 4294967295 is past the stage 2 cap"},
  };
  for (const Case& c : cases) {
    const CommandResult r = resume_with(c.text);
    EXPECT_EQ(r.exit_code, 2) << c.says << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(dir + "/checkpoint.xml: " + c.says));
  }
  // A tree nested 300 000 deep, digest recomputed: refused while it is read, naming the line.
  std::string text = checkpoint_to_text(good);
  text = text.substr(0, text.rfind("<!-- snakebot-checkpoint-digest "));
  const auto best = text.find("<horizontal>", text.find("<best>"));
  const auto end = text.find("</horizontal>", best);
  std::string deep = "<horizontal>";
  for (int i = 0; i < 300000; ++i)
    deep += "<sin>";
  deep += "<time />";
  for (int i = 0; i < 300000; ++i)
    deep += "</sin>";
  text.replace(best, end - best, deep);
  char digest[96];
  std::snprintf(digest, sizeof digest, "bytes=%zu fnv1a64=%016llx -->\n", text.size(),
                static_cast<unsigned long long>(fnv1a64(text)));
  const auto t0 = std::chrono::steady_clock::now();
  const CommandResult r = resume_with(text + "<!-- snakebot-checkpoint-digest " + digest);
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 2000);
  EXPECT_THAT(r.output, HasSubstr(dir + "/checkpoint.xml:"));
  EXPECT_THAT(r.output, HasSubstr("200 levels"));
  EXPECT_LT(r.output.size(), 1000u);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  // The untouched checkpoint resumes (the run is at its last generation: it finishes).
  const CommandResult fine = resume_with(checkpoint_to_text(good));
  EXPECT_EQ(fine.exit_code, 0) << fine.output;
  expect_same_run(reference_run(), dir);
}

}  // namespace
}  // namespace snakebot::testing
