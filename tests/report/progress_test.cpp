// The report's progress line: drawn in place at most every interval and at the end, with the
// time left at the pace so far; nothing when hidden; informational lines silenced by Quiet.
#include "report/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace snakebot::report {
namespace {

// What was written to a temporary file.
std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;)
    s += static_cast<char>(c);
  return s;
}

TEST(Progress, DrawsEveryIntervalAndAtTheEndWithTheTimeLeft) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  double now = 100.0;
  Progress p(
      "report: robustness", "trials", 10, ProgressDisplay::Shown, out, [&] { return now; }, 2.0);
  p.advance(0);
  now = 101.0;
  p.advance(1);  // within 2 s of the last line: not drawn
  now = 102.5;
  p.advance(1);
  now = 103.0;
  p.advance(8);  // the end: drawn whatever the interval
  EXPECT_EQ(contents(out),
            "\rreport: robustness: 0 of 10 trials (0%), 0:00 elapsed\033[K"
            "\rreport: robustness: 2 of 10 trials (20%), 0:03 elapsed, about 0:10 left\033[K"
            "\rreport: robustness: 10 of 10 trials (100%), 0:03 elapsed, done\033[K\n");
  std::fclose(out);
}

TEST(Progress, HiddenDrawsNothing) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  Progress p("report: robustness", "trials", 3, ProgressDisplay::Hidden, out, [] { return 0.0; });
  p.advance(0);
  p.advance(3);
  EXPECT_EQ(contents(out), "");
  EXPECT_FALSE(p.shown());
  std::fclose(out);
}

TEST(Progress, ClockText) {
  EXPECT_EQ(clock_text(7.2), "0:07");
  EXPECT_EQ(clock_text(754), "12:34");
  EXPECT_EQ(clock_text(3723), "1:02:03");
  EXPECT_EQ(clock_text(-5), "0:00");
  const Progress p("report: x", "trials", 4, ProgressDisplay::Hidden, nullptr, [] { return 0.0; });
  EXPECT_EQ(p.line(1, 30.0), "report: x: 1 of 4 trials (25%), 0:30 elapsed, about 1:30 left");
}

}  // namespace
}  // namespace snakebot::report
