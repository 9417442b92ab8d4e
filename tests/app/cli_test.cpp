// The command line's mistakes: a misspelt option or command is exit code 2 with a suggestion;
// an experiment design given to evolve says so, and a run config given to experiment; a bad
// --seed is named as --seed; config mistakes name the --set and the fix; --help says defaults.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSource = SNAKEBOT_SOURCE_DIR;

// Only what helps is printed: the suggestion, or what is wrong and where the options are listed;
// never CLI11's "Run with --help" or "The following arguments were not expected".
TEST(Cli, AMisspeltOptionOrCommandGetsASuggestion) {
  const CommandResult option =
      run_command(snakebot_command("evolve --confg " + kSource + "/configs/smoke.toml --out y"));
  EXPECT_EQ(option.exit_code, 2) << option.output;
  EXPECT_EQ(option.output, "snakebot: error: --confg: did you mean --config?\n");
  const CommandResult valued = run_command(
      snakebot_command("eval " + kSource + "/configs/genomes/sidewinder.xml --trial-sed=3"));
  EXPECT_EQ(valued.exit_code, 2) << valued.output;
  EXPECT_EQ(valued.output, "snakebot: error: --trial-sed: did you mean --trial-seed?\n");
  const CommandResult command =
      run_command(snakebot_command("evolv --config " + kSource + "/configs/smoke.toml"));
  EXPECT_EQ(command.exit_code, 2) << command.output;
  EXPECT_EQ(command.output, "snakebot: error: evolv: did you mean evolve?\n");
  // Nothing near: no guess, but what is wrong and where the options are.
  const CommandResult far = run_command(snakebot_command("evolve --zzzzzzzz"));
  EXPECT_EQ(far.exit_code, 2) << far.output;
  EXPECT_EQ(far.output,
            "snakebot: error: evolve: unknown option --zzzzzzzz (snakebot evolve --help lists its "
            "options)\n");
  const CommandResult unknown = run_command(snakebot_command("zzz"));
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_THAT(unknown.output, ::testing::StartsWith("snakebot: error: unknown command zzz; the "
                                                    "commands are version, show, eval,"));
  const CommandResult missing = run_command(snakebot_command("seed --approach gt"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_EQ(missing.output, "snakebot: error: seed: --pool is required\n");
}

// Messages 1-4 of issue 25 end to end: each names the --set (or the file) and the fix.
TEST(Cli, ConfigMistakesNameTheSetAndTheFix) {
  const std::string smoke = kSource + "/configs/smoke.toml";
  const std::string out = scratch_dir("cli_config") + "/run";
  const CommandResult table = run_command(snakebot_command("evolve --config " + smoke + " --out " +
                                                           out + " --set phys.gravity_m_s2=1"));
  EXPECT_EQ(table.exit_code, 2) << table.output;
  EXPECT_EQ(table.output,
            "snakebot: error: --set phys.gravity_m_s2=1: unknown table \"phys\"; did you mean "
            "\"physics.gravity_m_s2\"?\n");
  const CommandResult ratio = run_command(snakebot_command("evolve --config " + smoke + " --out " +
                                                           out + " --set gp.selection_ratio=0.5"));
  EXPECT_EQ(ratio.exit_code, 2) << ratio.output;
  EXPECT_EQ(ratio.output,
            "snakebot: error: --set gp.selection_ratio=0.5: gp.selection_ratio + "
            "gp.reproduction_ratio must be 1 (the two ways of making an offspring), not 1.4: "
            "gp.selection_ratio = 0.5 (--set), gp.reproduction_ratio = 0.9 (default); add --set "
            "gp.reproduction_ratio=0.5\n");
  const std::string design = kSource + "/configs/smoke-experiment.toml";
  for (const std::string set : {"set.gp.population_size=20", "gp.population_size=20"}) {
    const CommandResult r = run_command(snakebot_command(
        "experiment --config " + design + " --out " + out + " --estimate --set " + set));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("--set 'set.\"gp.population_size\"=20'")) << set;
  }
  const CommandResult works =
      run_command(snakebot_command("experiment --config " + design + " --out " + out +
                                   " --estimate --set 'set.\"gp.population_size\"=20'"));
  EXPECT_EQ(works.exit_code, 0) << works.output;
  const CommandResult run_config =
      run_command(snakebot_command("experiment --config " + smoke + " --out " + out));
  EXPECT_EQ(run_config.exit_code, 2) << run_config.output;
  EXPECT_THAT(run_config.output, HasSubstr(smoke + " is a run config ("));
  EXPECT_THAT(run_config.output,
              HasSubstr("run it with `snakebot evolve --config " + smoke + " --out DIR`"));
}

// A negative seed or size is refused with the option's range, not wrapped to 2^64 minus it.
TEST(Cli, NegativeSeedsAndSizesAreRefused) {
  const std::string genome = kSource + "/configs/genomes/sidewinder.xml";
  for (const std::string& line :
       {"eval " + genome + " --trial-seed -1",
        "replay " + genome + " --trial-seed -1 --out /tmp/snakebot-cli-test-never.html",
        "eval " + genome + " --scene corridor --map-seed -5",
        std::string("report /tmp --report-seed -2"), std::string("report /tmp --population -3")}) {
    const CommandResult r = run_command(snakebot_command(line));
    EXPECT_EQ(r.exit_code, 2) << line << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr("not in range")) << line;
    EXPECT_THAT(r.output, Not(HasSubstr("0.000000"))) << line;
  }
}

TEST(Cli, CorridorOnlyOptionsOnThePlainAreRefused) {
  const std::string genome = kSource + "/configs/genomes/sidewinder.xml";
  for (const char* option : {"--rough", "--map-seed 3"}) {
    const CommandResult r = run_command(snakebot_command("eval " + genome + " " + option));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("shapes only the corridor: add --scene corridor"));
  }
}

TEST(Cli, ADesignGivenToEvolveAndABadSeedSayWhatToDo) {
  const std::string out = scratch_dir("cli") + "/run";
  const CommandResult design = run_command(
      snakebot_command("evolve --config " + kSource + "/configs/paper.toml --out " + out));
  EXPECT_EQ(design.exit_code, 2) << design.output;
  EXPECT_THAT(design.output, HasSubstr("belongs to an experiment design"));
  EXPECT_THAT(design.output, HasSubstr("snakebot experiment --config"));
  const CommandResult seed = run_command(snakebot_command(
      "evolve --config " + kSource + "/configs/smoke.toml --seed -3 --out " + out));
  EXPECT_EQ(seed.exit_code, 2) << seed.output;
  EXPECT_THAT(seed.output, HasSubstr("--seed -3: must be an integer"));
  const CommandResult key = run_command(snakebot_command(
      "evolve --config " + kSource + "/configs/smoke.toml --set gp.populaton_size=3 --out " + out));
  EXPECT_EQ(key.exit_code, 2) << key.output;
  EXPECT_THAT(key.output, HasSubstr("did you mean \"gp.population_size\"?"));
}

// Every option's --help line shows its default; a required option or one without a default shows
// none (no "=0" for --count, no "=-1" for --task).
TEST(Cli, HelpShowsTheDefaults) {
  const CommandResult eval = run_command(snakebot_command("eval --help"));
  EXPECT_EQ(eval.exit_code, 0);
  EXPECT_THAT(eval.output, HasSubstr("=plain"));
  EXPECT_THAT(eval.output, HasSubstr("in [1 - 1000000]=1"));
  const CommandResult experiment = run_command(snakebot_command("experiment --help"));
  EXPECT_THAT(experiment.output, HasSubstr("=0.106"));
  EXPECT_THAT(experiment.output, ::testing::Not(HasSubstr("=-1")));
  const CommandResult seed = run_command(snakebot_command("seed --help"));
  EXPECT_THAT(seed.output, ::testing::Not(HasSubstr("=0 REQUIRED")));
  const CommandResult evolve = run_command(snakebot_command("evolve --help"));
  EXPECT_THAT(evolve.output, HasSubstr("default: run.seed of the config"));
  // evolve's options have no CLI11 defaults: each says its own, what is required, and its type.
  EXPECT_THAT(evolve.output, HasSubstr("--seed UINT "));
  EXPECT_THAT(evolve.output, HasSubstr("--config FILE "));
  EXPECT_THAT(evolve.output, HasSubstr("--set KEY=VALUE ..."));
  EXPECT_THAT(evolve.output, HasSubstr("required to start a run"));
  EXPECT_THAT(evolve.output, HasSubstr("default: run.seed_pool of the config"));
  EXPECT_THAT(evolve.output, HasSubstr("Start:    snakebot evolve --config FILE --out DIR"));
  EXPECT_THAT(evolve.output, HasSubstr("Continue: snakebot evolve --resume DIR"));
  EXPECT_THAT(evolve.output, Not(HasSubstr("TEXT")));
  EXPECT_THAT(evolve.output, Not(HasSubstr("=[]")));
  EXPECT_THAT(experiment.output, Not(HasSubstr("=[]")));
}

}  // namespace
}  // namespace snakebot::testing
