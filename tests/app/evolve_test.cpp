// `snakebot evolve` end to end on configs/smoke.toml: the run folder and its files, the pinned
// results, identical for 1-4 ranks and each approach's stages, the errors (exit code 2) for bad
// configs, and the run folder's guards (a folder that is not a run, one process at a time).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "evolve_fixture.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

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

}  // namespace
}  // namespace snakebot::testing
