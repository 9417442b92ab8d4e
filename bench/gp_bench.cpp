// GP benchmark: the time to breed one generation, and how often the tree limits reject offspring
// over a two-stage GT run driven by a proxy fitness (no physics). The proxy rewards trees whose
// values over time and segments match a travelling sine wave, which makes trees grow as a real run
// does; it measures limits and bloat, not locomotion.
//   gp_bench [generations per stage = 40] [runs = 3]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "common/genome/tree_eval.hpp"
#include "master/breeding.hpp"
#include "master/gp_def.hpp"
#include "master/initialisation.hpp"
#include "master/seeding.hpp"
#include "master/shape_statistics.hpp"

using namespace snakebot;

namespace {

constexpr int kSamples = 24;

// Negative squared error of both trees against a sidewinding-like target; ADF = the horizontal
// tree's value, LRF a fixed pseudo reading (so sensing trees have something to use).
double proxy_fitness(const Genome& g) {
  const CompiledTree h(g.horizontal);
  const CompiledTree v(g.vertical);
  TerminalInputs in;
  for (int s = 0; s < kSegmentCount; ++s)
    in.segment_id[s] = 0.4 * s;
  double err = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    in.time = 2.0 * std::numbers::pi * k / kSamples;
    for (int s = 0; s < kSegmentCount; ++s)
      in.lrf[s] = 0.5 + 0.5 * std::sin(in.time + s);
    in.adf.setZero();
    const SegmentValues hv = h.evaluate(in);
    in.adf = hv;
    const SegmentValues vv = v.evaluate(in);
    for (int s = 0; s < kSegmentCount; ++s) {
      const double phase = in.time + in.segment_id[s];
      const double th = 0.8 * std::sin(phase) + 0.3 * std::sin(3.0 * phase - 0.7);
      const double tv = 0.4 * std::cos(phase) * (1.0 + 0.5 * std::sin(2.0 * in.time));
      err += (hv[s] - th) * (hv[s] - th) + (vv[s] - tv) * (vv[s] - tv);
    }
  }
  return std::isfinite(err) ? -err / (kSamples * kSegmentCount) : -1e300;
}

std::vector<double> evaluate_all(const std::vector<Genome>& pop) {
  std::vector<double> f;
  f.reserve(pop.size());
  for (const Genome& g : pop)
    f.push_back(proxy_fitness(g));
  return f;
}

struct StageReport {
  BreedingStats stats;
  PopulationShape first;
  PopulationShape last;
  double best = 0.0;
};

StageReport run_stage(std::vector<Genome> pop, const GpDef& def, Sensing sensing,
                      std::uint64_t seed, Stage stage, int generations,
                      std::vector<Genome>* final_pop, std::vector<double>* final_fitness) {
  StageReport r;
  r.first = population_shape(pop);
  std::vector<double> f = evaluate_all(pop);
  for (int gen = 1; gen < generations; ++gen) {
    pop = next_generation(pop, f, def, sensing, seed, stage, static_cast<std::uint32_t>(gen),
                          &r.stats);
    f = evaluate_all(pop);
  }
  r.last = population_shape(pop);
  r.best = *std::max_element(f.begin(), f.end());
  *final_pop = std::move(pop);
  *final_fitness = std::move(f);
  return r;
}

void print_stage(const char* name, const StageReport& r) {
  const BreedingStats& s = r.stats;
  const double bred = static_cast<double>(s.crossovers + s.copies);
  std::printf(
      "  %-8s best %9.4f  size %6.1f -> %6.1f (max %4zu)  depth %5.2f -> %5.2f (max %2d)  "
      "rejected attempts/crossover %.3f  crossover give-ups %.2f%%  mutation give-ups %zu/%zu  "
      "offspring unchanged by limits %.2f%%\n",
      name, r.best, r.first.mean_tree_size, r.last.mean_tree_size, r.last.max_tree_size,
      r.first.mean_tree_depth, r.last.mean_tree_depth, r.last.max_tree_depth,
      static_cast<double>(s.rejected_attempts) /
          static_cast<double>(std::max<std::size_t>(1, s.crossovers)),
      100.0 * static_cast<double>(s.crossover_give_ups) /
          static_cast<double>(std::max<std::size_t>(1, s.crossovers)),
      s.mutation_give_ups, s.mutations,
      100.0 * static_cast<double>(s.crossover_give_ups + s.mutation_give_ups) /
          std::max(1.0, bred));
}

}  // namespace

int main(int argc, char** argv) {
  const int generations = argc > 1 ? std::atoi(argv[1]) : 40;
  const int runs = argc > 2 ? std::atoi(argv[2]) : 3;

  // 1. Breeding time for a population of 200 with random fitness.
  {
    const GpDef def;
    std::vector<Genome> pop =
        initial_population(Approach::Canonical, {}, def, Sensing::On, 1, Stage::Locomotion);
    std::vector<double> f(pop.size());
    Rng rng(7);
    for (double& v : f)
      v = uniform01(rng);
    const int reps = 200;
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t nodes = 0;
    for (int k = 0; k < reps; ++k) {
      const auto next = next_generation(pop, f, def, Sensing::On, 1, Stage::Locomotion,
                                        static_cast<std::uint32_t>(k));
      nodes += next.back().horizontal.size();
    }
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
        reps;
    std::printf("breed one generation of %zu (mean tree size %.1f): %.1f us (%zu nodes made)\n",
                def.population_size, mean_tree_size(pop), us, nodes);
    const auto t1 = std::chrono::steady_clock::now();
    for (int k = 0; k < 20; ++k) {
      const auto p = initial_population(Approach::Canonical, {}, def, Sensing::On,
                                        static_cast<std::uint64_t>(k), Stage::Locomotion);
      nodes += p.size();
    }
    std::printf(
        "initial population of %zu (canonical): %.1f us\n", def.population_size,
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t1).count() /
            20);
  }

  // 2. Limits under a two-stage GT run, for the default limits and tighter alternatives.
  struct Variant {
    const char* name;
    TreeLimits sensorless;
    TreeLimits sensing;
  };
  const Variant variants[] = {
      {"default", GpDef{}.sensorless_limits, GpDef{}.limits},
      {"depth12", {.max_depth = 10, .max_size = 250}, {.max_depth = 12, .max_size = 600}},
      {"depth17", {.max_depth = 15, .max_size = 250}, {.max_depth = 17, .max_size = 600}},
      {"d17/400", {.max_depth = 17, .max_size = 200}, {.max_depth = 19, .max_size = 400}},
  };
  for (const Variant& v : variants) {
    GpDef def;
    def.sensorless_limits = v.sensorless;
    def.limits = v.sensing;
    std::printf("limits %s: stage 1 depth %d size %zu, stage 2 depth %d size %zu\n", v.name,
                v.sensorless.max_depth, v.sensorless.max_size, v.sensing.max_depth,
                v.sensing.max_size);
    for (int run = 0; run < runs; ++run) {
      const auto seed = static_cast<std::uint64_t>(100 + run);
      std::vector<Genome> pop;
      std::vector<double> f;
      const StageReport s1 = run_stage(
          initial_population(Approach::Canonical, {}, def, Sensing::Off, seed, Stage::Locomotion),
          def, Sensing::Off, seed, Stage::Locomotion, generations, &pop, &f);
      const std::vector<Genome> pool = best_genomes(pop, f, def.pool_size);
      const StageReport s2 =
          run_stage(initial_population(Approach::Gt, pool, def, Sensing::On, seed, Stage::Sensing),
                    def, Sensing::On, seed, Stage::Sensing, generations, &pop, &f);
      std::printf(" run %d\n", run);
      print_stage("stage1", s1);
      print_stage("stage2gt", s2);
    }
  }

  // 3. Stress: a pool of six seeds at the stage-1 limits (deep, large random trees), then stage 2
  // from GT for 10 generations: the worst case for room left to C(A, B)'s offspring.
  for (const Variant& v : variants) {
    GpDef def;
    def.sensorless_limits = v.sensorless;
    def.limits = v.sensing;
    std::vector<Genome> pool;
    Rng rng(99);
    while (pool.size() < def.pool_size) {
      Genome g;
      g.horizontal = random_tree(TreeRole::Horizontal, Sensing::Off, v.sensorless.max_depth,
                                 InitMethod::Grow, def, rng);
      g.vertical = random_tree(TreeRole::Vertical, Sensing::Off, v.sensorless.max_depth,
                               InitMethod::Grow, def, rng);
      const auto fits = [&](const Tree& t) {
        return t.size() <= v.sensorless.max_size && t.size() >= v.sensorless.max_size / 3 &&
               t.depth() >= v.sensorless.max_depth - 3;
      };
      if (fits(g.horizontal) && fits(g.vertical)) pool.push_back(g);
    }
    std::vector<Genome> pop;
    std::vector<double> f;
    std::printf("stress %s (pool mean size %.1f):\n", v.name, mean_tree_size(pool));
    for (const int attempts : {def.max_attempts, 1}) {
      GpDef d = def;
      d.max_attempts = attempts;
      const StageReport s2 =
          run_stage(initial_population(Approach::Gt, pool, d, Sensing::On, 5, Stage::Sensing), d,
                    Sensing::On, 5, Stage::Sensing, 10, &pop, &f);
      std::printf("   max_attempts %d:", attempts);
      print_stage("stage2gt", s2);
    }
    // Breeding time on trees of realistic stage-2 size (GT's initial population).
    const std::vector<Genome> gt =
        initial_population(Approach::Gt, pool, def, Sensing::On, 6, Stage::Sensing);
    const std::vector<double> gf = evaluate_all(gt);
    const auto t0 = std::chrono::steady_clock::now();
    const int reps = 50;
    for (int k = 0; k < reps; ++k)
      pop = next_generation(gt, gf, def, Sensing::On, 6, Stage::Sensing,
                            static_cast<std::uint32_t>(k + 1));
    std::printf(
        "   breed one generation of %zu from GT (mean tree size %.1f): %.1f us\n", gt.size(),
        mean_tree_size(gt),
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
            reps);
  }
  return 0;
}
