// ms per 16 s trial, medians over repetitions, for the plain and the rough corridor: the shipped
// sidewinder (controller, no LRF terminal so no rays), the same gait reading its LRF (15 rays per
// control step), and the same scene stepped with no controller and no sensors. The ratio is
// controlled / uncontrolled: what the genome and the sensors add to the physics' own cost.
//   trial_bench [REPETITIONS]     (default 9; docs/results.md "Performance")
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"
#include "common/genome/genome.hpp"
#include "common/trial/sim_def.hpp"
#include "worker/ode_handles.hpp"
#include "worker/trial.hpp"

namespace {

using namespace snakebot;
using bench::median;
using bench::sidewinder;

// Wall and CPU time of one call, ms. CPU time is the honest cost on a shared, loaded machine.
struct Times {
  std::vector<double> wall, cpu;
  void measure(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    const std::clock_t c1 = std::clock();
    wall.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(1000.0 * static_cast<double>(c1 - c0) / CLOCKS_PER_SEC);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
  ensure_ode_initialised();
  const SimDef def = default_sim_def();
  TrialRunner runner(def);
  const Genome plain_gait = sidewinder(false);
  const Genome sensing_gait = sidewinder(true);
  std::printf(
      "trial_bench: %d repetitions, %.0f s trials, %d sub-steps of %.3g ms, %d iterations\n", reps,
      def.physics.trial_duration_s, def.physics.substeps_per_control,
      1000.0 * def.physics.substep_s(), def.physics.solver_iterations);
  std::printf("%-16s %-5s %12s %14s %16s %7s %9s\n", "scene", "clock", "genome ms", "genome+LRF ms",
              "no controller ms", "ratio", "ratio LRF");
  struct Case {
    const char* label;
    SceneSpec scene;
  };
  const Case cases[] = {{"plain", SceneSpec{SceneKind::Plain, Terrain::Smooth, 0}},
                        {"corridor+rough", SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}}};
  for (const Case& c : cases) {
    Times genome, lrf, bare;
    int activations = 0;
    // Interleaved, so that the machine's load drifts over all three alike.
    for (int r = 0; r < reps; ++r) {
      const TrialSpec spec{c.scene, static_cast<std::uint64_t>(r)};
      genome.measure([&] { runner.run(plain_gait, spec); });
      lrf.measure([&] { activations = runner.run(sensing_gait, spec).sensor_activations; });
      bare.measure([&] { runner.run_uncontrolled(spec); });
    }
    const auto row = [&](const char* clock, const std::vector<double>& g,
                         const std::vector<double>& l, const std::vector<double>& b) {
      const double mg = median(g), ml = median(l), mb = median(b);
      std::printf("%-16s %-5s %12.1f %14.1f %16.1f %7.2f %9.2f\n", c.label, clock, mg, ml, mb,
                  mg / mb, ml / mb);
    };
    row("cpu", genome.cpu, lrf.cpu, bare.cpu);
    row("wall", genome.wall, lrf.wall, bare.wall);
    std::printf("%-16s LRF hits (active sensor seeing something) in the last trial: %d\n", "",
                activations);
  }
  return 0;
}
