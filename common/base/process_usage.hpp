// What this process has used: CPU time and peak memory. The master's log and summary.json report
// them for every rank (workers send theirs with each reply), and the benchmarks measure them.
#pragma once

namespace snakebot {

// User plus system CPU time of this process since it started, s (getrusage RUSAGE_SELF).
double process_cpu_seconds();

struct ProcessUsage {
  double cpu_seconds = 0;   // since the process started, s
  double peak_rss_mib = 0;  // peak resident set size since the process started, MiB
  bool operator==(const ProcessUsage&) const = default;
};

// Both figures at once (one getrusage call).
ProcessUsage process_usage();

}  // namespace snakebot
