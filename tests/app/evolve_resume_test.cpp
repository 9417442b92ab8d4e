// `snakebot evolve --resume` of a folder that is not as the run left it: damaged or hand-edited
// checkpoints (exit code 2, the fallback only on request), no run to resume, and the files the
// resume repairs from the checkpoint (config.toml, hall_of_fame.xml, summary.json).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/base/text_file.hpp"
#include "common/genome/genome_key.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/run_summary.hpp"
#include "evolve_fixture.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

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
