// The smoke runs that the tests of `snakebot evolve` (tests/app/evolve*_test.cpp) start and compare
// with: the command line, the uninterrupted reference runs, and what two runs must agree on.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "run_helpers.hpp"

namespace snakebot::testing {

// configs/smoke.toml of this checkout: a run of a few seconds.
inline const std::string kSmoke = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke.toml";

// "evolve" arguments for a smoke run into `out`, with `extra` arguments.
inline std::string evolve(const std::string& out, const std::string& extra = "") {
  return "evolve --config " + kSmoke + " --out " + out + " " + extra;
}

// The reference: an uninterrupted single-rank smoke run, computed once per test process (CTest
// runs each test in its own process, possibly in parallel, hence the folder per test).
inline const std::string& reference_run() {
  static const std::string dir = [] {
    const std::string d =
        scratch_dir(std::string("reference_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name()) +
        "/run";
    const CommandResult r = run_command(snakebot_command(evolve(d)));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

// Tests that signal or kill a run mid-run use a longer smoke run: stage 2 capped at 20
// generations instead of 3, 23 stats rows. A smoke generation costs about 0.08 s of CPU (the
// 2-core development VM, idle), so a run signalled after its second row has about 1.7 s to go
// on one rank: enough for the test to stop it (SIGSTOP) and check it is mid-run, which is what
// makes the point of the signal certain (signal_mid_run).
inline const std::string kLong = "--set run.stage2_generations=20";
inline constexpr int kLongRows = 23;

// The uninterrupted single-rank run with kLong, once per test process.
inline const std::string& long_reference_run() {
  static const std::string dir = [] {
    const std::string d =
        scratch_dir(std::string("long_reference_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name()) +
        "/run";
    const CommandResult r = run_command(snakebot_command(evolve(d, kLong)));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(stats_rows(d), kLongRows);
    return d;
  }();
  return dir;
}

// Expects the runs in the folders `a` and `b` to have the same results: stats.csv (but the wall
// times), best.xml, pool.xml and hall_of_fame.xml.
inline void expect_same_run(const std::string& a, const std::string& b) {
  EXPECT_EQ(stats_without_wall(a), stats_without_wall(b));
  EXPECT_EQ(slurp(a + "/best.xml"), slurp(b + "/best.xml"));
  EXPECT_EQ(slurp(a + "/pool.xml"), slurp(b + "/pool.xml"));
  EXPECT_EQ(slurp(a + "/hall_of_fame.xml"), slurp(b + "/hall_of_fame.xml"));
}

// The names in a folder, sorted.
inline std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace snakebot::testing
