// The run config: defaults, every [run] and [fitness] key read, the refusals (unknown key, wrong
// type, out of range, a pool with canonical GP), --set and --seed, the effective config written
// into a run folder, and the differences that make a resume refuse a config.
#include "master/run_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

RunConfig from_text(const std::string& text) {
  return read_run_config(parse_toml_text(text, "test.toml"), "test.toml");
}

// The InputError message of reading `text`, or "" if it was accepted.
std::string error_of(const std::string& text) {
  try {
    from_text(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunConfig, AnEmptyFileGivesThePaperDefaults) {
  const RunConfig c = from_text("");
  EXPECT_EQ(c.approach, Approach::Gt);
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.canonical_generations, 80u);
  EXPECT_EQ(c.stage1_generations, 40u);
  EXPECT_EQ(c.stage2_generations, 40u);
  EXPECT_EQ(c.target_fitness, 120.0);
  EXPECT_EQ(c.stage1_stop, Stage1Stop::Pool);
  EXPECT_TRUE(c.seed_pool.empty());
  EXPECT_EQ(c.hall_of_fame, 10u);
  EXPECT_EQ(c.trials, 1);
  EXPECT_EQ(c.aggregate, FitnessAggregate::Mean);
  EXPECT_EQ(c.trial_seeds, TrialSeedPolicy::Generation);
  EXPECT_EQ(c.map, MapPolicy::Generation);
  EXPECT_EQ(c.curriculum, Curriculum::RoughAfterThreshold);
  EXPECT_EQ(c.rough_threshold, 60.0);
  EXPECT_EQ(c.dispatch.poll_interval_us, 1000);
  EXPECT_EQ(c.dispatch.reply_timeout_s, 600.0);
  // Every key is in the effective config, defaults filled in.
  EXPECT_EQ(c.effective["run"]["approach"].value_or(std::string()), "gt");
  EXPECT_EQ(c.effective["fitness"]["trials"].value_or(0), 1);
  EXPECT_TRUE(c.effective["gp"].is_table());
  EXPECT_TRUE(c.effective["physics"].is_table());
}

TEST(RunConfig, ReadsEveryRunAndFitnessKey) {
  const RunConfig c = from_text(R"(
[run]
approach = "seeding"
seed = 42
canonical_generations = 7
stage1_generations = 5
stage2_generations = 6
target_fitness = 99.5
stage1_stop = "first"
seed_pool = "pool.xml"
hall_of_fame = 1000
[fitness]
trials = 3
aggregate = "median"
trial_seeds = "stage"
map = "fixed"
map_seed = 9
curriculum = "rough"
rough_threshold = 12.5
[dispatch]
poll_interval_us = 50
reply_timeout_s = 30
)");
  EXPECT_EQ(c.approach, Approach::Seeding);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.canonical_generations, 7u);
  EXPECT_EQ(c.stage1_generations, 5u);
  EXPECT_EQ(c.stage2_generations, 6u);
  EXPECT_EQ(c.target_fitness, 99.5);
  EXPECT_EQ(c.stage1_stop, Stage1Stop::First);
  // Recorded as an absolute path (relative to the working directory), so the run's config.toml
  // names the same file from any folder.
  EXPECT_EQ(c.seed_pool, (std::filesystem::current_path() / "pool.xml").string());
  EXPECT_THAT(format_toml(c.effective), ::testing::HasSubstr(c.seed_pool));
  EXPECT_EQ(c.hall_of_fame, 1000u);
  EXPECT_EQ(c.trials, 3);
  EXPECT_EQ(c.aggregate, FitnessAggregate::Median);
  EXPECT_EQ(c.trial_seeds, TrialSeedPolicy::Stage);
  EXPECT_EQ(c.map, MapPolicy::Fixed);
  EXPECT_EQ(c.map_seed, 9u);
  EXPECT_EQ(c.curriculum, Curriculum::AlwaysRough);
  EXPECT_EQ(c.rough_threshold, 12.5);
  EXPECT_EQ(c.dispatch.poll_interval_us, 50);
  EXPECT_EQ(c.dispatch.reply_timeout_s, 30.0);
  const TrialPolicy p = c.trial_policy();
  EXPECT_EQ(p.trial_seeds, TrialSeedPolicy::Stage);
  EXPECT_EQ(p.map, MapPolicy::Fixed);
  EXPECT_EQ(p.fixed_map_seed, 9u);
  EXPECT_EQ(p.trials, 3);
}

TEST(RunConfig, RefusalsNameTheKeyAndTheLine) {
  const std::string unknown = error_of("[gp]\npopulaton_size = 10\n");
  EXPECT_THAT(unknown, HasSubstr("test.toml"));
  EXPECT_THAT(unknown, HasSubstr("populaton_size"));
  EXPECT_THAT(unknown, HasSubstr("test.toml:2:"));
  EXPECT_THAT(error_of("[run]\napproach = \"greedy\"\n"), HasSubstr("approach"));
  EXPECT_THAT(error_of("[run]\nseed = \"one\"\n"), HasSubstr("seed"));
  EXPECT_THAT(error_of("[fitness]\ntrials = 0\n"), HasSubstr("trials"));
  EXPECT_THAT(error_of("[fitness]\ntrials = 1001\n"), HasSubstr("trials"));
  EXPECT_THAT(error_of("[fitness]\naggregate = \"max\"\n"), HasSubstr("aggregate"));
  EXPECT_THAT(error_of("[fitness]\nrough_threshold = -1\n"), HasSubstr("rough_threshold"));
  EXPECT_THAT(error_of("[run]\nstage1_generations = 0\n"), HasSubstr("stage1_generations"));
  for (const char* size : {"0", "1001", "2.5"})
    EXPECT_THAT(error_of(std::string("[run]\nhall_of_fame = ") + size + "\n"),
                HasSubstr("test.toml:2: key \"run.hall_of_fame\""));
  EXPECT_THAT(error_of("[dispatch]\npoll_interval_us = 1\n"), HasSubstr("poll_interval_us"));
  // Misspelt keys get a suggestion; keys far from any get the list of this table's keys.
  EXPECT_THAT(unknown, HasSubstr("did you mean \"gp.population_size\"?"));
  EXPECT_THAT(error_of("[fitness]\nzzzzzzzz = 1\n"), HasSubstr("the keys here are trials, "));
  // An experiment design given to evolve says what it is and what to run instead.
  for (const char* design : {"[experiment]\nruns = 3\n", "[arms.gt]\napproach = \"gt\"\n"}) {
    EXPECT_THAT(error_of(design), HasSubstr("belongs to an experiment design"));
    EXPECT_THAT(error_of(design), HasSubstr("snakebot experiment --config test.toml"));
  }
  // Canonical GP has no stage 1, so it has no pool to start from.
  EXPECT_THAT(error_of("[run]\napproach = \"canonical\"\nseed_pool = \"p.xml\"\n"),
              HasSubstr("canonical GP has no pool"));
  // A run of stage 1 alone has a stage 1, and makes the pool it would otherwise be given.
  EXPECT_THAT(error_of("[run]\napproach = \"canonical\"\nstages = \"stage1\"\n"),
              HasSubstr("\"run.stages\" = \"stage1\" needs approach \"seeding\" or \"gt\""));
  EXPECT_THAT(error_of("[run]\napproach = \"gt\"\nstages = \"stage1\"\nseed_pool = \"p.xml\"\n"),
              HasSubstr("run.seed_pool skips it: give one of them"));
  EXPECT_THAT(error_of("[run]\nstages = \"stage2\"\n"),
              HasSubstr("must be one of both, stage1, not \"stage2\""));
}

TEST(RunConfig, StagesDefaultToBoth) {
  EXPECT_EQ(from_text("").stages, RunStages::Both);
  EXPECT_EQ(from_text("[run]\nstages = \"stage1\"\n").stages, RunStages::Stage1);
  EXPECT_THAT(format_toml(from_text("").effective), HasSubstr("stages = 'both'"));
}

// An empty config would run every default (a paper-size run): refused, with or without --set.
TEST(RunConfig, AnEmptyConfigFileIsRefused) {
  const std::filesystem::path file = testing::fresh_scratch_dir("run_config_empty") / "empty.toml";
  for (const char* text : {"", "\n  \n", "# only a comment\n"}) {
    testing::spit(file, text);
    const std::string e = testing::input_error_of([&] { load_run_config(file.string(), {}, ""); });
    EXPECT_THAT(e, HasSubstr("empty.toml: the config holds no keys")) << text;
    EXPECT_THAT(
        testing::input_error_of([&] { load_run_config(file.string(), {"run.approach=gt"}, ""); }),
        HasSubstr("holds no keys"));
  }
}

TEST(RunConfig, SetAndSeedOverrideTheFile) {
  const std::filesystem::path file = testing::fresh_scratch_dir("run_config_set") / "run.toml";
  testing::spit(file, "[run]\nseed = 5\n[fitness]\ntrials = 2\n");
  const RunConfig plain = load_run_config(file.string(), {}, "");
  EXPECT_EQ(plain.seed, 5u);
  EXPECT_EQ(plain.trials, 2);
  const RunConfig c =
      load_run_config(file.string(), {"fitness.trials=4", "run.approach=\"canonical\""}, "17");
  EXPECT_EQ(c.seed, 17u);
  EXPECT_EQ(c.trials, 4);
  EXPECT_EQ(c.approach, Approach::Canonical);
  EXPECT_THROW(load_run_config(file.string(), {"fitness.trials=0"}, ""), InputError);
  // A bad --seed is named as --seed, not as the --set it becomes.
  for (const char* bad : {"-3", "one", "9223372036854775808", "1.5"}) {
    try {
      load_run_config(file.string(), {}, bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(std::string("--seed ") + bad + ": must be an integer"));
      EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("--set")));
    }
  }
  std::filesystem::remove_all(file.parent_path());
}

TEST(RunConfig, TheWrittenConfigReadsBackToTheSameEvolution) {
  const RunConfig c = from_text(
      "[run]\napproach = \"canonical\"\nseed = 3\n[gp]\n"
      "population_size = 12\n[fitness]\ntrials = 2\nmap = \"run\"\n");
  const std::string text = config_text(c);
  EXPECT_THAT(text, HasSubstr("# Effective configuration"));
  const RunConfig back = from_text(text);
  EXPECT_TRUE(evolution_differences(c.effective, back.effective).empty());
  EXPECT_EQ(back.gp.population_size, 12u);
  EXPECT_EQ(back.map, MapPolicy::Run);
}

// What makes `evolve --resume` refuse a config: any key that changes the evolution, named with
// its old and new value; [dispatch] changes nothing in the results and is ignored.
TEST(RunConfig, DifferencesNameEveryChangedKeyButIgnoreDispatch) {
  const RunConfig a = from_text("[run]\nseed = 3\n");
  EXPECT_TRUE(evolution_differences(a.effective, a.effective).empty());
  const RunConfig dispatch_only = from_text("[run]\nseed = 3\n[dispatch]\npoll_interval_us = 20\n");
  EXPECT_TRUE(evolution_differences(a.effective, dispatch_only.effective).empty());
  const RunConfig b = from_text("[run]\nseed = 4\n[fitness]\ntrials = 2\n");
  EXPECT_THAT(evolution_differences(a.effective, b.effective),
              ElementsAre("fitness.trials: 1 -> 2", "run.seed: 3 -> 4"));
  // A key present on one side only (e.g. written by another snakebot version).
  toml::table older = a.effective;
  older["run"].as_table()->erase("stage1_stop");
  EXPECT_THAT(evolution_differences(older, a.effective),
              ElementsAre("run.stage1_stop: (absent) -> 'pool'"));
  EXPECT_THAT(evolution_differences(a.effective, older),
              ElementsAre("run.stage1_stop: 'pool' -> (absent)"));
}

}  // namespace
}  // namespace snakebot
