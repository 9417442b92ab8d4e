#include "common/base/process_usage.hpp"

#include <sys/resource.h>

namespace snakebot {

ProcessUsage process_usage() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  ProcessUsage p;
  p.cpu_seconds = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                  1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  // Linux counts ru_maxrss in KiB.
  p.peak_rss_mib = static_cast<double>(u.ru_maxrss) / 1024.0;
  return p;
}

double process_cpu_seconds() {
  return process_usage().cpu_seconds;
}

}  // namespace snakebot
