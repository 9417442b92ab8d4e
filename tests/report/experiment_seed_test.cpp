// The run seeds slurm/lib.sh derives for array tasks (bash arithmetic) are common/random.hpp's
// derive_seed(experiment seed, 0, approach code, run, Experiment), bit for bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "common/random.hpp"

namespace snakebot {
namespace {

std::string bash_seed(std::uint64_t seed, const char* approach, int run) {
  const std::string cmd = std::string("bash -c 'source ") + SNAKEBOT_SOURCE_DIR +
                          "/slurm/lib.sh && snakebot_run_seed " + std::to_string(seed) + " " +
                          approach + " " + std::to_string(run) + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return "popen failed";
  char buf[64] = {};
  const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
  pclose(p);
  std::string out = got ? buf : "";
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

TEST(ExperimentSeeds, SlurmArrayTasksDeriveTheSameSeedsAsDeriveSeed) {
  const std::pair<const char*, std::uint32_t> approaches[] = {
      {"canonical", 0}, {"seeding", 1}, {"gt", 2}};
  for (const std::uint64_t seed : {0ULL, 1ULL, 42ULL, 18446744073709551615ULL})
    for (const auto& [name, code] : approaches)
      for (const int run : {0, 1, 37})
        EXPECT_EQ(bash_seed(seed, name, run),
                  std::to_string(derive_seed(seed, 0, code, static_cast<std::uint64_t>(run),
                                             StreamPurpose::Experiment)))
            << name << " run " << run << " seed " << seed;
  EXPECT_EQ(bash_seed(1, "nonsense", 0), "");
}

}  // namespace
}  // namespace snakebot
