// How far cheaper physics settings stray from today's (6 sub-steps x 20 solver iterations): for
// sub-steps 4/5/6 and iterations 10/15/20, 200 random genomes drawn as evolution initialises them
// (100 sensorless of stage 1, 100 sensing of stage 2) plus the shipped single genomes, each in the
// plain and in the rough corridor (trial seed 0), and the shipped sidewinder over a few trial
// seeds. Per setting and scene: Spearman's rho of fitness against today's setting, fitness
// quantiles, the unstable and escaped shares, mean CPU ms per trial, the sidewinder's progress;
// and, as the yardstick, today's setting against itself on the next trial seed ("6x20 s1").
// Settings are interleaved genome by genome, so the machine's load drifts over all alike.
//   fidelity_bench [RANDOM_GENOMES] [SIDEWINDER_SEEDS]   (default 200 5; docs/results.md
//   "Sub-steps and iterations"). Run from the source folder (reads configs/genomes/*.xml).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/genome/stage.hpp"
#include "common/trial/sim_def.hpp"
#include "master/gp_def.hpp"
#include "master/initialisation.hpp"
#include "worker/ode_handles.hpp"
#include "worker/trial.hpp"

namespace {

using namespace snakebot;

// A physics setting, and the trial seed its trials use (0 but for the chaos row).
struct Setting {
  int substeps, iterations;
  std::uint64_t seed_offset = 0;
};

// Average ranks (1-based), ties sharing the mean of their ranks.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]])
      ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k)
      r[order[k]] = mean_rank;
    i = j + 1;
  }
  return r;
}

// Spearman's rho: Pearson's correlation of the average ranks.
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(ra.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < ra.size(); ++i)
    ma += ra[i] / n, mb += rb[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// The q-quantile by linear interpolation between order statistics.
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// The shipped genome files that hold one genome (not a <genomes> document), sorted by name.
std::vector<std::pair<std::string, Genome>> shipped_genomes() {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator("configs/genomes"))
    if (e.path().extension() == ".xml") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<std::pair<std::string, Genome>> out;
  for (const std::string& p : paths) {
    const GenomeDocument d = read_genome_document_file(p);
    if (d.kind == GenomeDocumentKind::Genome) out.emplace_back(p, d.records.front().genome);
  }
  return out;
}

double cpu_ms_since(std::clock_t c0) {
  return 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
  const int random_count = argc > 1 ? std::max(2, std::atoi(argv[1])) : 200;
  const int sidewinder_seeds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  ensure_ode_initialised();
  const GpDef gp{};
  std::vector<Genome> genomes;
  for (int i = 0; i < random_count; ++i) {
    const bool stage1 = i < random_count / 2;
    genomes.push_back(initial_individual(gp, stage1 ? Sensing::Off : Sensing::On, 2024,
                                         stage1 ? Stage::Locomotion : Stage::Sensing,
                                         static_cast<std::size_t>(i)));
  }
  const auto shipped = shipped_genomes();
  Genome sidewinder;
  for (const auto& [path, g] : shipped) {
    genomes.push_back(g);
    if (path.ends_with("/sidewinder.xml")) sidewinder = g;
  }
  if (sidewinder.horizontal.nodes.empty()) {
    std::fprintf(stderr,
                 "fidelity_bench: configs/genomes/sidewinder.xml not found (run from the "
                 "source folder)\n");
    return 2;
  }

  // Today's setting first: the reference of every comparison. The last row is today's setting
  // again on the next trial seed (a 1 um change of the start and ODE's generator): how well
  // today's physics agrees with itself, the most any setting can agree with it.
  const std::vector<Setting> settings = {{6, 20}, {6, 15}, {6, 10}, {5, 20}, {5, 15},
                                         {5, 10}, {4, 20}, {4, 15}, {4, 10}, {6, 20, 1}};
  std::vector<TrialRunner> runners;
  for (const Setting& s : settings) {
    SimDef def = default_sim_def();
    def.physics.substeps_per_control = s.substeps;
    def.physics.solver_iterations = s.iterations;
    runners.emplace_back(def);
  }
  const SceneSpec scenes[] = {SceneSpec{SceneKind::Plain, Terrain::Smooth, 0},
                              SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}};
  const char* scene_names[] = {"plain", "rough corridor"};
  std::printf(
      "fidelity_bench: %d random genomes + %zu shipped, trial seed 0; sidewinder over "
      "trial seeds 0..%d\n",
      random_count, shipped.size(), sidewinder_seeds - 1);
  for (int sc = 0; sc < 2; ++sc) {
    const std::size_t ns = settings.size();
    std::vector<std::vector<double>> fitness(ns), ms(ns);
    std::vector<int> unstable(ns, 0), escaped(ns, 0);
    for (const Genome& g : genomes)
      for (std::size_t k = 0; k < ns; ++k) {
        const std::clock_t c0 = std::clock();
        const TrialResult r = runners[k].run(g, TrialSpec{scenes[sc], settings[k].seed_offset});
        ms[k].push_back(cpu_ms_since(c0));
        fitness[k].push_back(r.fitness);
        unstable[k] += r.status == TrialStatus::Unstable;
        escaped[k] += r.status == TrialStatus::Escaped;
      }
    std::vector<std::vector<double>> progress(ns);
    for (int seed = 0; seed < sidewinder_seeds; ++seed)
      for (std::size_t k = 0; k < ns; ++k)
        progress[k].push_back(
            runners[k]
                .run(sidewinder, TrialSpec{scenes[sc], static_cast<std::uint64_t>(seed) +
                                                           settings[k].seed_offset})
                .progress_m);
    const auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v)
        s += x;
      return s / static_cast<double>(v.size());
    };
    const double ref_progress = mean(progress[0]);
    const double n = static_cast<double>(genomes.size());
    std::printf("\n%s (%zu genomes)\n", scene_names[sc], genomes.size());
    std::printf("%-7s %6s %6s %6s %6s %6s %6s %6s %9s %9s %8s %11s %8s\n", "setting", "rho", "q25",
                "q50", "q75", "q90", "max", "mean", "unstable", "escaped", "ms", "sidewinder",
                "v today");
    for (std::size_t k = 0; k < ns; ++k) {
      const std::vector<double>& f = fitness[k];
      const double p = mean(progress[k]);
      std::printf(
          "%dx%d%-3s %6.3f %6.2f %6.2f %6.2f %6.2f %6.1f %6.2f %8.1f%% %8.1f%% %8.1f %9.2f m "
          "%+7.1f%%\n",
          settings[k].substeps, settings[k].iterations, settings[k].seed_offset > 0 ? " s1" : "",
          spearman(fitness[0], f), quantile(f, 0.25), quantile(f, 0.5), quantile(f, 0.75),
          quantile(f, 0.9), quantile(f, 1.0), mean(f), 100.0 * unstable[k] / n,
          100.0 * escaped[k] / n, mean(ms[k]), p, 100.0 * (p / ref_progress - 1.0));
    }
  }
  return 0;
}
