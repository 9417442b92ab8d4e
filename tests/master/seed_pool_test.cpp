#include "master/seed_pool.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/genome/genome_xml.hpp"
#include "support/input_error.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;

const std::string kPoolExample = SNAKEBOT_SOURCE_DIR "/configs/genomes/pool-example.xml";

TEST(SeedPool, TheFirstPoolSizeGenomesInFileOrder) {
  const std::vector<Genome> all = read_genomes_file(kPoolExample);
  ASSERT_EQ(all.size(), 2u);
  GpDef gp;
  EXPECT_EQ(read_seed_pool(kPoolExample, gp), all);
  gp.pool_size = 1;
  EXPECT_EQ(read_seed_pool(kPoolExample, gp), std::vector<Genome>{all[0]});
}

TEST(SeedPool, ASingleGenomeFileIsAPoolOfOne) {
  const std::string sidewinder =
      std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml";
  const std::vector<Genome> pool = read_seed_pool(sidewinder, GpDef{});
  ASSERT_EQ(pool.size(), 1u);
  EXPECT_EQ(pool[0], read_genome_file(sidewinder));
}

TEST(SeedPool, EmptyMissingAndTooLargePoolsAreInputErrors) {
  const std::string dir = ::testing::TempDir() + "/snakebot-seed-pool-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/empty.xml") << "<genomes version=\"1\"/>\n";
  const GpDef gp;
  EXPECT_THAT(testing::input_error_of([&] { read_seed_pool(dir + "/empty.xml", gp); }),
              HasSubstr("empty.xml: the pool holds no genome"));
  EXPECT_THAT(testing::input_error_of([&] { read_seed_pool(dir + "/none.xml", gp); }),
              HasSubstr("none.xml: cannot open"));
  // The run's own limits: a pool genome larger than gp.max_size is refused, naming its line.
  GpDef small = gp;
  small.limits.max_size = 3;
  EXPECT_THAT(testing::input_error_of([&] { read_seed_pool(kPoolExample, small); }),
              HasSubstr("pool-example.xml:"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace snakebot
