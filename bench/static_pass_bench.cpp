// CPU ms per 16 s trial of the shipped sidewinder with the snake collided against the static scene
// by ODE's dSpaceCollide2 (StaticPass::OdeSpace, before issue 16) and by StaticGrid
// (StaticPass::Grid, the default), interleaved trial by trial, medians and the ratio grid / ODE,
// on the plain, the corridor, the rough corridor (90 boxes) and a rough corridor of 300 boxes.
// Every pair of trials must end in the same pose hash, or the program fails (exit 1).
//   static_pass_bench [REPETITIONS]     (default 9; docs/results.md "Performance")
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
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

// CPU ms of one trial, and its result.
double cpu_ms(TrialRunner& runner, const Genome& g, const TrialSpec& spec, TrialResult& out) {
  const std::clock_t c0 = std::clock();
  out = runner.run(g, spec);
  return 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
  ensure_ode_initialised();
  const Genome gait = sidewinder();
  struct Case {
    const char* label;
    SceneSpec scene;
    int rough_boxes;
  };
  const Case cases[] = {
      {"plain", SceneSpec{SceneKind::Plain, Terrain::Smooth, 0}, 90},
      {"corridor", SceneSpec{SceneKind::Corridor, Terrain::Smooth, 0}, 90},
      {"corridor+rough", SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, 90},
      {"rough 300 boxes", SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, 300}};
  std::printf("static_pass_bench: %d repetitions, CPU ms per 16 s trial, sidewinder\n", reps);
  std::printf("%-16s %10s %10s %7s %10s\n", "scene", "ODE ms", "grid ms", "ratio", "hashes");
  bool identical = true;
  for (const Case& c : cases) {
    SimDef def = default_sim_def();
    def.scene.rough_box_count = c.rough_boxes;
    TrialRunner ode(def, StaticPass::OdeSpace);
    TrialRunner grid(def, StaticPass::Grid);
    std::vector<double> t_ode, t_grid;
    int same = 0;
    // Interleaved, alternating which goes first, so that the machine's load drifts over both alike.
    for (int r = 0; r < reps; ++r) {
      const TrialSpec spec{c.scene, static_cast<std::uint64_t>(r)};
      TrialResult a, b;
      if (r % 2 == 0) {
        t_ode.push_back(cpu_ms(ode, gait, spec, a));
        t_grid.push_back(cpu_ms(grid, gait, spec, b));
      } else {
        t_grid.push_back(cpu_ms(grid, gait, spec, b));
        t_ode.push_back(cpu_ms(ode, gait, spec, a));
      }
      if (a == b && a.pose_hash == b.pose_hash) ++same;
    }
    identical = identical && same == reps;
    const double mo = median(t_ode), mg = median(t_grid);
    std::printf("%-16s %10.1f %10.1f %7.2f %6d/%-3d\n", c.label, mo, mg, mg / mo, same, reps);
  }
  if (!identical) {
    std::fprintf(stderr, "static_pass_bench: the two passes gave different trials\n");
    return 1;
  }
  return 0;
}
