// The dispatch's cost: under mpirun, rank 0 dispatches jobs that each keep a worker busy for a
// fixed time (a stand-in for an 80 ms trial, sleeping so that many ranks fit on few cores), once
// per JobAhead mode, the modes interleaved `repeats` times. For each mode: the median wall time
// against the ideal (ceil(jobs / workers) × job_ms); the workers' busy share, the jobs' own
// measured durations (a loaded machine wakes sleepers late) over workers × wall, so what is left
// is the time workers wait for the dispatch; the idle time per job that leaves, and the part of it
// between two jobs of a worker (the rest is the start and end of the batch) and how much of that
// gap the worker was runnable but waiting for a CPU (/proc/self/schedstat: other load, not the
// dispatch); and the master's own CPU time as a share of the wall time.
//   mpirun -n W+1 --oversubscribe build/bench/dispatch_bench [jobs] [job_ms] [repeats] [poll_us]
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_support.hpp"
#include "common/base/process_usage.hpp"
#include "common/cluster/dispatch.hpp"
#include "common/cluster/mpi_env.hpp"
#include "common/cluster/mpi_transport.hpp"
#include "worker/serve.hpp"

namespace {

using snakebot::bench::median;

using snakebot::JobAhead;
using snakebot::process_cpu_seconds;

struct Mode {
  JobAhead ahead;
  const char* name;
};
constexpr std::array<Mode, 3> kModes{{{JobAhead::None, "none (before)"},
                                      {JobAhead::Always, "always"},
                                      {JobAhead::UntilTail, "until_tail (default)"}}};

// Nanoseconds this process's main thread has waited for a CPU while runnable (the kernel's
// schedstat run_delay), 0 where it cannot be read.
double run_delay_ns() {
  std::FILE* f = std::fopen("/proc/self/schedstat", "r");
  if (f == nullptr) return 0;
  double on_cpu = 0;
  double delay = 0;
  const int n = std::fscanf(f, "%lf %lf", &on_cpu, &delay);
  std::fclose(f);
  return n == 2 ? delay : 0;
}

}  // namespace

int main(int argc, char** argv) {
  snakebot::MpiEnvironment mpi(&argc, &argv);
  const int jobs = argc > 1 ? std::atoi(argv[1]) : 100;
  const int job_ms = argc > 2 ? std::atoi(argv[2]) : 80;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  const int poll_us = argc > 4 ? std::atoi(argv[4]) : 1000;
  if (mpi.size() < 2 || jobs < 1 || job_ms < 0 || repeats < 1 || poll_us < 1) {
    std::fprintf(stderr,
                 "usage: mpirun -n W+1 dispatch_bench [jobs >= 1] [job_ms >= 0] [repeats >= 1] "
                 "[poll_us >= 1]\n");
    return 2;
  }
  const int rounds = repeats * static_cast<int>(kModes.size());
  if (mpi.rank() != 0) {
    // One serve_jobs per round: each round's dispatcher ends it with Stop.
    using Clock = std::chrono::steady_clock;
    const auto us = [](Clock::duration d) {
      return std::chrono::duration_cast<std::chrono::microseconds>(d).count();
    };
    for (int round = 0; round < rounds; ++round) {
      snakebot::MpiTransport transport(poll_us);
      std::optional<Clock::time_point> last_end;
      double last_delay = 0;
      snakebot::serve_jobs(transport, [&](std::string_view) {
        const auto t0 = Clock::now();
        const double delay0 = run_delay_ns();
        std::this_thread::sleep_for(std::chrono::milliseconds(job_ms));
        const auto t1 = Clock::now();
        // The job's real duration, the time since this worker's previous job ended and how much
        // of that it waited for a CPU (a loaded machine), µs: the master sums them.
        const long long gap = last_end ? us(t0 - *last_end) : 0;
        const double cpu_wait = last_end ? (delay0 - last_delay) / 1000 : 0;
        last_end = t1;
        last_delay = run_delay_ns();
        return std::to_string(us(t1 - t0)) + " " + std::to_string(gap) + " " +
               std::to_string(cpu_wait);
      });
    }
    return 0;
  }
  const int workers = mpi.size() - 1;
  const double ideal = static_cast<double>((jobs + workers - 1) / workers) * job_ms / 1000.0;
  std::vector<std::vector<double>> walls(kModes.size());
  std::vector<std::vector<double>> cpus(kModes.size());
  std::vector<std::vector<double>> busy(kModes.size());
  std::vector<std::vector<double>> gaps(kModes.size());
  std::vector<std::vector<double>> waits(kModes.size());
  for (int round = 0; round < rounds; ++round) {
    const std::size_t m = static_cast<std::size_t>(round) % kModes.size();
    snakebot::MpiTransport transport(poll_us);
    snakebot::Dispatcher d(transport, snakebot::DispatchOptions{poll_us, 60, kModes[m].ahead});
    const std::vector<std::string> requests(static_cast<std::size_t>(jobs), "job");
    const double c0 = process_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const snakebot::DispatchResult r = d.run(requests);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    walls[m].push_back(wall);
    cpus[m].push_back(process_cpu_seconds() - c0);
    double job_s = 0;
    double gap_s = 0;
    double wait_s = 0;
    for (const std::string& reply : r.replies) {
      char* end = nullptr;
      job_s += std::strtod(reply.c_str(), &end) * 1e-6;
      gap_s += std::strtod(end, &end) * 1e-6;
      wait_s += std::strtod(end, nullptr) * 1e-6;
    }
    waits[m].push_back(1000.0 * wait_s / jobs);
    busy[m].push_back(100.0 * job_s / (workers * wall));
    gaps[m].push_back(1000.0 * gap_s / jobs);
    d.shutdown();
  }
  std::printf(
      "%d jobs of %d ms on %d workers, poll %d us, ideal %.3f s, medians of %d "
      "(modes interleaved)\n",
      jobs, job_ms, workers, poll_us, ideal, repeats);
  std::printf(
      "job ahead | wall s | wall / ideal | workers busy %% | idle ms per job | gap between jobs "
      "ms | of which waiting for a CPU | master CPU %% of a core\n");
  for (std::size_t m = 0; m < kModes.size(); ++m) {
    const double wall = median(walls[m]);
    std::vector<double> share;
    for (std::size_t k = 0; k < walls[m].size(); ++k)
      share.push_back(100.0 * cpus[m][k] / walls[m][k]);
    const double busy_share = median(busy[m]);
    std::printf("%s | %.3f | %.4f | %.2f%% | %.2f | %.2f | %.2f | %.1f%%\n", kModes[m].name, wall,
                wall / ideal, busy_share, 1000.0 * wall * (1 - busy_share / 100) * workers / jobs,
                median(gaps[m]), median(waits[m]), median(share));
  }
  return 0;
}
