// The master's CPU use while workers are busy: under mpirun, rank 0 dispatches jobs that each
// keep a worker busy for a fixed time (a stand-in for an 80 ms trial, sleeping so the cores stay
// free), and reports its own CPU time against the wall time, for two polling intervals.
//   mpirun -n 3 --oversubscribe build/bench/dispatch_bench [jobs] [job_ms]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "common/dispatch.hpp"
#include "common/mpi_env.hpp"
#include "common/mpi_transport.hpp"
#include "common/process_usage.hpp"
#include "worker/serve.hpp"

using snakebot::process_cpu_seconds;

int main(int argc, char** argv) {
  snakebot::MpiEnvironment mpi(&argc, &argv);
  const int jobs = argc > 1 ? std::atoi(argv[1]) : 100;
  const int job_ms = argc > 2 ? std::atoi(argv[2]) : 80;
  if (mpi.size() < 2) {
    std::fprintf(stderr, "run under mpirun with at least 2 ranks\n");
    return 2;
  }
  if (mpi.rank() != 0) {
    const double c0 = process_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    // Two batches of work (one per polling interval) with idle waits in between.
    for (int round = 0; round < 2; ++round) {
      snakebot::MpiTransport transport(round == 0 ? 1000 : 200);
      snakebot::serve_jobs(transport, [&](std::string_view) {
        std::this_thread::sleep_for(std::chrono::milliseconds(job_ms));
        return std::string("ok");
      });
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "worker rank %d: %.3f s CPU over %.2f s (excluding its jobs' own work)\n",
                 mpi.rank(), process_cpu_seconds() - c0, wall);
    return 0;
  }
  std::printf("%d jobs of %d ms on %d workers\n", jobs, job_ms, mpi.size() - 1);
  std::printf("poll interval | wall s | master CPU s | master CPU %% of a core\n");
  for (int poll_us : {1000, 200}) {
    snakebot::MpiTransport transport(poll_us);
    snakebot::Dispatcher d(transport, snakebot::DispatchOptions{poll_us, 60});
    std::vector<std::string> requests(static_cast<std::size_t>(jobs), "job");
    const double c0 = process_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    d.run(requests);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = process_cpu_seconds() - c0;
    std::printf("%6d us | %6.2f | %6.3f | %5.1f%%\n", poll_us, wall, cpu, 100.0 * cpu / wall);
    d.shutdown();
  }
  return 0;
}
