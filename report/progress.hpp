// What the report says on stderr while it works: its informational lines ("report: figure 6 for
// gt run-02") and, for long work such as the robustness re-runs, a progress line with an
// estimate of the time left, redrawn in place every few seconds. The command decides: progress
// only on a terminal, nothing but errors with --quiet.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace snakebot::report {

enum class ProgressDisplay : std::uint8_t { Shown, Hidden };
enum class Messages : std::uint8_t { Normal, Quiet };

struct Feedback {
  ProgressDisplay progress = ProgressDisplay::Hidden;
  Messages messages = Messages::Normal;
};

// printf to stderr unless `f` is quiet.
void say(const Feedback& f, const char* format, ...) __attribute__((format(printf, 2, 3)));

// "0:07", "12:34", "1:02:03": seconds as a clock reads.
std::string clock_text(double seconds);

// A progress line for `total` units of work: "report: robustness: 120 of 1140 trials (11%),
// 0:14 elapsed, about 2:05 left" (`what` = "report: robustness", `unit` = "trials"). Drawn with a
// carriage return over itself, at most once every `interval_s` seconds and once at the end (then a
// newline); never when hidden.
class Progress {
 public:
  using Clock = std::function<double()>;  // seconds, from any fixed origin
  Progress(std::string what, std::string unit, std::size_t total, ProgressDisplay display,
           std::FILE* out = stderr, Clock clock = {}, double interval_s = 2.0);
  bool shown() const { return display_ == ProgressDisplay::Shown; }
  // `n` more units done.
  void advance(std::size_t n);
  // The line for `done` units after `elapsed_s` seconds (what advance() draws).
  std::string line(std::size_t done, double elapsed_s) const;

 private:
  std::string what_, unit_;
  std::size_t total_ = 0, done_ = 0;
  ProgressDisplay display_;
  std::FILE* out_;
  Clock clock_;
  double interval_s_;
  double start_s_ = 0.0, last_s_ = -1e300;
};

}  // namespace snakebot::report
