// `snakebot seed` run as a process: the population it writes is, genome for genome, the stage-2
// initial population `evolve` builds for the same pool, config and run seed (read back from the
// run's checkpoint), and every bad option is an error (exit 2) that writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/genome/genome_xml.hpp"
#include "common/run/checkpoint.hpp"
#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSmoke = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke.toml";
const std::string kPoolExample =
    std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/pool-example.xml";

std::vector<Genome> population_file(const std::string& path) {
  return read_genomes_file(path, GenomeRules{Sensing::On, TreeLimits{}});
}

// The population of the run's last checkpoint: with one generation per stage, stage 2's first.
std::vector<Genome> checkpoint_population(const std::string& run) {
  const CheckpointState s = read_checkpoint(run + "/checkpoint.xml");
  EXPECT_EQ(s.stage, Stage::Sensing);
  EXPECT_EQ(s.generation, 0u);
  return s.population;
}

class SeedMatchesEvolve : public ::testing::TestWithParam<const char*> {};

// Stage 1 evolves the pool (pool.xml), stage 2 starts from it: `seed` on that pool.xml with the
// run's config.toml builds the population the run evaluated.
TEST_P(SeedMatchesEvolve, FromTheRunsOwnStage1Pool) {
  const std::string approach = GetParam();
  const std::string dir = scratch_dir(std::string("seed_stage1_") + approach);
  const std::string run = dir + "/run";
  const CommandResult evolved = run_command(snakebot_command(
      "evolve --config " + kSmoke + " --out " + run + " --set run.approach=" + approach +
      " run.stage1_generations=1 run.stage2_generations=1"));
  ASSERT_EQ(evolved.exit_code, 0) << evolved.output;
  const std::string out = dir + "/population.xml";
  const CommandResult seeded = run_command(
      snakebot_command("seed --approach " + approach + " --pool " + run +
                       "/pool.xml --count 10 --config " + run + "/config.toml --out " + out));
  ASSERT_EQ(seeded.exit_code, 0) << seeded.output;
  EXPECT_THAT(seeded.output, HasSubstr("10 of the 10 stage-2 initial individuals of run seed 7"));
  const std::vector<Genome> expected = checkpoint_population(run);
  const std::vector<Genome> got = population_file(out);
  ASSERT_EQ(got.size(), 10u);
  EXPECT_TRUE(got == expected);
  // The pool (3 genomes in smoke.toml) comes first, unchanged.
  const std::vector<Genome> pool = population_file(run + "/pool.xml");
  ASSERT_EQ(pool.size(), 3u);
  EXPECT_TRUE(std::equal(pool.begin(), pool.end(), got.begin()));
}

// A pool file given to evolve (--seed-pool) and another run seed (--seed): the same again, and
// --count N writes the first N.
TEST_P(SeedMatchesEvolve, FromAPoolFileWithAnotherSeed) {
  const std::string approach = GetParam();
  const std::string dir = scratch_dir(std::string("seed_pool_") + approach);
  const std::string run = dir + "/run";
  const CommandResult evolved = run_command(snakebot_command(
      "evolve --config " + kSmoke + " --out " + run + " --seed 99 --seed-pool " + kPoolExample +
      " --set run.approach=" + approach + " run.stage2_generations=1"));
  ASSERT_EQ(evolved.exit_code, 0) << evolved.output;
  const std::vector<Genome> expected = checkpoint_population(run);
  const std::string common =
      "seed --approach " + approach + " --pool " + kPoolExample + " --config " + kSmoke;
  const CommandResult all =
      run_command(snakebot_command(common + " --seed 99 --count 10 --out " + dir + "/all.xml"));
  ASSERT_EQ(all.exit_code, 0) << all.output;
  EXPECT_TRUE(population_file(dir + "/all.xml") == expected);
  const CommandResult four =
      run_command(snakebot_command(common + " --seed 99 --count 4 --out " + dir + "/four.xml"));
  ASSERT_EQ(four.exit_code, 0) << four.output;
  EXPECT_TRUE(population_file(dir + "/four.xml") ==
              std::vector<Genome>(expected.begin(), expected.begin() + 4));
  // The run seed matters: --seed 100 builds other individuals after the pool's two copies.
  const CommandResult other =
      run_command(snakebot_command(common + " --seed 100 --count 10 --out " + dir + "/other.xml"));
  ASSERT_EQ(other.exit_code, 0) << other.output;
  const std::vector<Genome> different = population_file(dir + "/other.xml");
  ASSERT_EQ(different.size(), 10u);
  EXPECT_TRUE(different[0] == expected[0] && different[1] == expected[1]);
  EXPECT_FALSE(different[2] == expected[2]);
}

INSTANTIATE_TEST_SUITE_P(Approaches, SeedMatchesEvolve, ::testing::Values("seeding", "gt"));

TEST(Seed, WithoutConfigItUsesEvolvesDefaults) {
  const std::string dir = scratch_dir("seed_defaults");
  const CommandResult r = run_command(snakebot_command("seed --approach gt --pool " + kPoolExample +
                                                       " --count 200 --out " + dir + "/p.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Population 200 and run seed 1 of the defaults; the pool's 2 genomes, then 198 C(A, B).
  EXPECT_THAT(r.output, HasSubstr("200 of the 200 stage-2 initial individuals of run seed 1 (gt): "
                                  "0..1 the pool's genomes unchanged, 2..199 built by GT, "
                                  "C(A, B)\n"));
  EXPECT_EQ(population_file(dir + "/p.xml").size(), 200u);
  const CommandResult over = run_command(snakebot_command(
      "seed --approach gt --pool " + kPoolExample + " --count 201 --out " + dir + "/q.xml"));
  EXPECT_EQ(over.exit_code, 2) << over.output;
  EXPECT_THAT(over.output, HasSubstr("--count 201 is out of range: it must be 1..200"));
}

TEST(Seed, BadOptionsAreErrorsThatWriteNothing) {
  const std::string dir = scratch_dir("seed_errors");
  const std::string out = dir + "/p.xml";
  const std::string empty_pool = dir + "/empty.xml";
  std::ofstream(empty_pool) << "<genomes version=\"1\"/>\n";
  const std::string bad_pool = dir + "/bad.xml";
  std::ofstream(bad_pool) << "<genomes version=\"1\">\n<genome>\n</genomes>\n";
  const std::string bad_config = dir + "/bad.toml";
  std::ofstream(bad_config) << "[gp]\npopulation = 3\n";
  const std::string ok = " --pool " + kPoolExample + " --config " + kSmoke;
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"--approach gt --pool " + kPoolExample + " --count 3", "--out is required"},
      {"--approach gt" + ok + " --out " + out, "--count is required"},
      {"--count 3" + ok + " --out " + out, "--approach is required"},
      {"--approach gt --count 3 --out " + out, "--pool is required"},
      {"--approach canonical --count 3" + ok + " --out " + out, "canonical not in {seeding,gt}"},
      {"--approach gt --count 0" + ok + " --out " + out,
       "--count 0 is out of range: it must be 1..10"},
      {"--approach gt --count 11" + ok + " --out " + out, "gp.population_size of " + kSmoke},
      {"--approach gt --count three" + ok + " --out " + out, "--count"},
      {"--approach gt --count 3 --seed -1" + ok + " --out " + out, "--seed"},
      {"--approach gt --count 3 --pool " + dir + "/none.xml --out " + out, "none.xml: cannot open"},
      {"--approach gt --count 3 --pool " + empty_pool + " --out " + out,
       "empty.xml: the pool holds no genome"},
      {"--approach gt --count 3 --pool " + bad_pool + " --out " + out, "bad.xml:"},
      {"--approach gt --count 3 --pool " + kPoolExample + " --config " + bad_config + " --out " +
           out,
       "bad.toml:2"},
      {"--approach gt --count 3 --pool " + kPoolExample + " --config " + dir + "/none.toml --out " +
           out,
       "none.toml"},
      {"--approach gt --count 3" + ok + " --out " + dir + "/no/such/folder/p.xml",
       "does not exist; create it first"},
      {"--approach gt --count 3" + ok + " --out " + dir, "is a folder"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_command(snakebot_command("seed " + c.args));
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.message)) << c.args;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

TEST(Seed, AnExistingFileIsKeptUnlessForce) {
  const std::string dir = scratch_dir("seed_force");
  const std::string out = dir + "/p.xml";
  std::ofstream(out) << "keep me\n";
  const std::string args = "seed --approach seeding --pool " + kPoolExample + " --config " +
                           kSmoke + " --count 5 --out " + out;
  const CommandResult refused = run_command(snakebot_command(args));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("exists; pass --force to overwrite it"));
  EXPECT_EQ(slurp(out), "keep me\n");
  const CommandResult forced = run_command(snakebot_command(args + " --force"));
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(population_file(out).size(), 5u);
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  const CommandResult help = run_command(snakebot_command("seed --help"));
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.output, HasSubstr("--force"));
  EXPECT_THAT(help.output, HasSubstr("an existing file is refused unless --force"));
}

}  // namespace
}  // namespace snakebot::testing
