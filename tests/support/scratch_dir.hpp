// Scratch folders for tests: a fresh folder under the temporary directory, unique to this
// process and removed when it exits, and a fixture that gives every test one of its own and
// removes it after the test. A failed test's folders are kept (and named) for a look.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace snakebot::testing {

// The folders fresh_scratch_dir made in this process: at exit they are removed, so that a test
// run leaves nothing in the temporary directory, unless a test failed or SNAKEBOT_KEEP_TEST_DIRS
// is set (then they are listed on stderr). Forked children leave with _exit and remove nothing.
class ScratchDirs {
 public:
  ScratchDirs(const ScratchDirs&) = delete;
  ScratchDirs& operator=(const ScratchDirs&) = delete;
  static ScratchDirs& instance() {
    // gtest's UnitTest first, so that it outlives this registry (statics die in reverse order).
    ::testing::UnitTest::GetInstance();
    static ScratchDirs dirs;
    return dirs;
  }
  void add(const std::filesystem::path& dir) {
    if (std::find(dirs_.begin(), dirs_.end(), dir) == dirs_.end()) dirs_.push_back(dir);
  }
  ~ScratchDirs() {
    const bool keep = std::getenv("SNAKEBOT_KEEP_TEST_DIRS") != nullptr ||
                      ::testing::UnitTest::GetInstance()->Failed();
    std::error_code ignored;
    for (const std::filesystem::path& dir : dirs_) {
      if (!keep)
        std::filesystem::remove_all(dir, ignored);
      else if (std::filesystem::exists(dir, ignored))
        std::fprintf(stderr, "scratch folder kept: %s\n", dir.c_str());
    }
  }

 private:
  ScratchDirs() = default;
  std::vector<std::filesystem::path> dirs_;
};

// TMP/snakebot_test_PID_NAME, emptied and created, and removed when the process exits. The process
// id keeps concurrent test runs (two build folders, CTest -j, other checkouts on this machine)
// apart.
inline std::filesystem::path fresh_scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("snakebot_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ScratchDirs::instance().add(dir);
  return dir;
}

// A fresh scratch folder `dir_` for each test, named after the test, removed when it ends.
class ScratchDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    // Parameterised tests have a '/' in their names.
    std::string name = std::string(test->test_suite_name()) + "_" + test->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fresh_scratch_dir(name);
  }
  void TearDown() override {
    if (HasFailure()) return;  // ScratchDirs keeps and names it
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::filesystem::path dir_;
};

}  // namespace snakebot::testing
