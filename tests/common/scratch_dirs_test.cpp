// The scratch folders every test binary makes (tests/support/scratch_dir.hpp) are gone when a
// test process exits, unless one of its tests failed or SNAKEBOT_KEEP_TEST_DIRS asks for them:
// a child process of this same binary runs the disabled test below and the parent looks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/files.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Run only as the child of the test after it: a scratch folder with a file in it, its path on
// stdout, and a failure when SNAKEBOT_SCRATCH_CHILD_FAILS is set.
TEST(ScratchDirsChild, DISABLED_MakesAFolder) {
  const fs::path dir = testing::fresh_scratch_dir("scratch_child");
  testing::spit(dir / "file.txt", "x");
  std::printf("SCRATCH=%s\n", dir.c_str());
  std::fflush(stdout);
  if (std::getenv("SNAKEBOT_SCRATCH_CHILD_FAILS") != nullptr) ADD_FAILURE() << "asked to fail";
}

struct ChildRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
  fs::path scratch;    // the folder the child named
};

ChildRun run_child(const std::string& env) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string cmd = env + " '" + self +
                          "' --gtest_also_run_disabled_tests "
                          "--gtest_filter=ScratchDirsChild.DISABLED_MakesAFolder 2>&1";
  ChildRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0)
    r.output.append(buf, n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::size_t at = r.output.find("SCRATCH=");
  if (at != std::string::npos)
    r.scratch = r.output.substr(at + 8, r.output.find('\n', at) - at - 8);
  return r;
}

TEST(ScratchDirs, AreRemovedAtExitUnlessATestFailedOrTheyAreAskedFor) {
  const ChildRun passed =
      run_child("env -u SNAKEBOT_KEEP_TEST_DIRS -u SNAKEBOT_SCRATCH_CHILD_FAILS");
  ASSERT_EQ(passed.exit_code, 0) << passed.output;
  ASSERT_FALSE(passed.scratch.empty()) << passed.output;
  EXPECT_FALSE(fs::exists(passed.scratch)) << passed.scratch;

  const ChildRun failed =
      run_child("env -u SNAKEBOT_KEEP_TEST_DIRS SNAKEBOT_SCRATCH_CHILD_FAILS=1");
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  ASSERT_FALSE(failed.scratch.empty()) << failed.output;
  EXPECT_TRUE(fs::exists(failed.scratch / "file.txt")) << failed.scratch;
  EXPECT_THAT(failed.output, HasSubstr("scratch folder kept: " + failed.scratch.string()));
  fs::remove_all(failed.scratch);

  const ChildRun kept = run_child("env -u SNAKEBOT_SCRATCH_CHILD_FAILS SNAKEBOT_KEEP_TEST_DIRS=1");
  ASSERT_EQ(kept.exit_code, 0) << kept.output;
  ASSERT_FALSE(kept.scratch.empty()) << kept.output;
  EXPECT_TRUE(fs::exists(kept.scratch / "file.txt")) << kept.scratch;
  fs::remove_all(kept.scratch);
}

}  // namespace
}  // namespace snakebot
