// Scratch folders for tests: a fresh folder under the temporary directory, unique to this
// process, and a fixture that gives every test one of its own and removes it after the test.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>

namespace snakebot::testing {

// TMP/snakebot_test_PID_NAME, emptied and created. The process id keeps concurrent test runs
// (two build folders, CTest -j, other checkouts on this machine) apart.
inline std::filesystem::path fresh_scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("snakebot_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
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
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::filesystem::path dir_;
};

}  // namespace snakebot::testing
