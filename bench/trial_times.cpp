// CPU time per trial of real populations of the paper's size, for the scheduling benchmark
// (bench/schedule_bench.cpp replays them): the generation-0 populations that a run of
// configs/gt.toml and configs/canonical.toml builds (random ramped on the plain for stage 1 and
// for canonical GP in the corridor; GT seeded from a pool in the corridor, smooth and rough), each
// distinct genome once as the master simulates it, one trial each in this process. Prints CSV:
// population, index, the trees' node counts, scene, status, simulated time, CPU ms.
// Run from the repository root (it reads configs/gt.toml and configs/canonical.toml):
//   build/bench/trial_times POOL.xml [count] > bench/data/trial-times.csv
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/trial/evolution_trials.hpp"
#include "master/run_config.hpp"
#include "master/seed_pool.hpp"
#include "master/seeding.hpp"
#include "worker/trial.hpp"

namespace {

using namespace snakebot;

// This process's CPU time, ms (the trial runs in this thread only).
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

struct Population {
  std::string name;
  std::vector<Genome> genomes;
  GenerationTrials trials;
};

void measure(const Population& p, const SimDef& sim, std::size_t count) {
  TrialRunner runner(sim);
  std::set<GenomeKey> seen;
  const std::size_t n = std::min(count, p.genomes.size());
  for (std::size_t i = 0; i < n; ++i) {
    // Identical genomes are simulated once (PopulationEvaluator reuses the first one's result).
    if (!seen.insert(genome_key(genome_to_xml(p.genomes[i]))).second) continue;
    for (std::uint64_t seed : p.trials.trial_seeds) {
      const double t0 = cpu_ms();
      const TrialResult r = runner.run(p.genomes[i], TrialSpec{p.trials.scene, seed});
      const double ms = cpu_ms() - t0;
      std::printf("%s,%zu,%zu,%zu,%s,%s,%s,%.3f,%.2f\n", p.name.c_str(), i,
                  p.genomes[i].horizontal.size(), p.genomes[i].vertical.size(),
                  std::string(name(p.trials.scene.kind)).c_str(),
                  std::string(name(p.trials.scene.terrain)).c_str(),
                  std::string(name(r.status)).c_str(), r.simulated_s, ms);
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: trial_times POOL.xml [count]\n");
    return 2;
  }
  const std::size_t count = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 200;
  const RunConfig gt = load_run_config("configs/gt.toml", {}, "");
  const RunConfig canonical = load_run_config("configs/canonical.toml", {}, "");
  const std::vector<Genome> pool = read_seed_pool(argv[1], gt.gp);
  const std::vector<Genome> seeded =
      initial_population(Approach::Gt, pool, gt.gp, Sensing::On, gt.seed, Stage::Sensing);
  std::vector<Population> populations;
  populations.push_back(Population{
      "stage1-random",
      initial_population(Approach::Canonical, {}, gt.gp, Sensing::Off, gt.seed, Stage::Locomotion),
      generation_trials(gt.seed, gt.trial_policy(), Stage::Locomotion, 0, Terrain::Smooth)});
  populations.push_back(Population{"canonical-random",
                                   initial_population(Approach::Canonical, {}, canonical.gp,
                                                      Sensing::On, canonical.seed, Stage::Sensing),
                                   generation_trials(canonical.seed, canonical.trial_policy(),
                                                     Stage::Sensing, 0, Terrain::Smooth)});
  populations.push_back(Population{
      "gt-seeded-smooth", seeded,
      generation_trials(gt.seed, gt.trial_policy(), Stage::Sensing, 0, Terrain::Smooth)});
  populations.push_back(
      Population{"gt-seeded-rough", seeded,
                 generation_trials(gt.seed, gt.trial_policy(), Stage::Sensing, 1, Terrain::Rough)});
  std::printf(
      "population,index,nodes_horizontal,nodes_vertical,scene,terrain,status,simulated_s,"
      "cpu_ms\n");
  for (const Population& p : populations)
    measure(p, gt.sim, count);
  return 0;
}
