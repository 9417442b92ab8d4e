#include "report/progress.hpp"

#include <chrono>
#include <cstdarg>
#include <utility>

namespace snakebot::report {

void say(const Feedback& f, const char* format, ...) {
  if (f.messages == Messages::Quiet) return;
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
}

std::string clock_text(double seconds) {
  const long s = seconds < 0 ? 0 : static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

Progress::Progress(std::string what, std::string unit, std::size_t total, ProgressDisplay display,
                   std::FILE* out, Clock clock, double interval_s)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      display_(display),
      out_(out),
      clock_(clock ? std::move(clock) : Clock([] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      })),
      interval_s_(interval_s) {
  start_s_ = clock_();
}

std::string Progress::line(std::size_t done, double elapsed_s) const {
  const double share = total_ == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total_);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %zu of %zu %s (%.0f%%), %s elapsed", what_.c_str(), done,
                total_, unit_.c_str(), 100.0 * share, clock_text(elapsed_s).c_str());
  std::string s = buf;
  if (done >= total_)
    s += ", done";
  else if (done > 0)
    // The rest at the pace so far.
    s += ", about " + clock_text(elapsed_s / share - elapsed_s) + " left";
  return s;
}

void Progress::advance(std::size_t n) {
  done_ += n;
  if (display_ == ProgressDisplay::Hidden) return;
  const double now = clock_();
  const bool end = done_ >= total_;
  if (!end && now - last_s_ < interval_s_) return;
  last_s_ = now;
  // Over the previous line: back to the start of the line, the text, then clear to its end.
  std::fprintf(out_, "\r%s\033[K%s", line(done_, now - start_s_).c_str(), end ? "\n" : "");
  std::fflush(out_);
}

}  // namespace snakebot::report
