// `snakebot report` on a real (smoke) experiment: Figure 6 re-runs each approach's best genome in
// the very trial the evolution evaluated it in, so with one trial per genome it reproduces the
// run's best fitness; --figure6-map unseen moves it to unseen map 0; bad options exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

using ::testing::HasSubstr;

const std::string kSmokeExperiment =
    std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke-experiment.toml";

TEST(Report, Figure6ReproducesTheEvolutionFitnessOfEachBestRun) {
  const std::string out = scratch_dir("report_fig6") + "/exp";
  const CommandResult ran =
      run_command(snakebot_command("experiment --config " + kSmokeExperiment + " --out " + out, 2));
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  const CommandResult r =
      run_command(snakebot_command("report " + out + " --robustness 0 --no-render"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_file(out + "/report/report.md");
  // "**gt**: gt run-01: fitness 10.5 (ok), map seed 1, trial seed N (its evolution map, rough
  // terrain as at stage-2 generation 1; in evolution 10.5 over 1 trial(s))."
  const auto between = [](const std::string& line, const std::string& from, const std::string& to) {
    const std::size_t a = line.find(from);
    if (a == std::string::npos) return std::string("(no \"" + from + "\")");
    const std::size_t b = line.find(to, a + from.size());
    return line.substr(a + from.size(), b == std::string::npos ? b : b - a - from.size());
  };
  int captions = 0;
  std::istringstream lines(md);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("**", 0) != 0) continue;
    ++captions;
    EXPECT_THAT(line, HasSubstr("(ok), map seed 1, trial seed "));
    EXPECT_THAT(line, HasSubstr("(its evolution map, "));
    EXPECT_EQ(between(line, ": fitness ", " (ok)"), between(line, "in evolution ", " over 1 trial"))
        << line;
  }
  EXPECT_EQ(captions, 3) << md;

  const CommandResult unseen = run_command(
      snakebot_command("report " + out + " --robustness 0 --no-render --figure6-map unseen"));
  ASSERT_EQ(unseen.exit_code, 0) << unseen.output;
  EXPECT_THAT(read_file(out + "/report/report.md"), HasSubstr("(unseen map 0)."));

  const CommandResult bad =
      run_command(snakebot_command("report " + out + " --figure6-map sideways"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--figure6-map"));
}

}  // namespace
}  // namespace snakebot::testing
