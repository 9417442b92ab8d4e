#include "master/breeding.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/base/errors.hpp"
#include "master/initialisation.hpp"
#include "master/primitives.hpp"
#include "master/seeding.hpp"

namespace snakebot {
namespace {

std::vector<double> random_fitness(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> f(n);
  for (double& v : f)
    v = uniform(rng, 0.0, 100.0);
  return f;
}

std::vector<Genome> canonical(const GpDef& def, Sensing sensing, std::uint64_t seed) {
  return initial_population(Approach::Canonical, {}, def, sensing, seed, Stage::Locomotion);
}

TEST(Breeding, ElitismKeepsTheBestFourUnchangedBestFirst) {
  const GpDef def;
  const auto pop = canonical(def, Sensing::On, 1);
  std::vector<double> f = random_fitness(pop.size(), 2);
  f[17] = 500;
  f[3] = 400;
  f[150] = 300;
  f[99] = 200;
  BreedingStats stats;
  const auto next = next_generation(pop, f, def, Sensing::On, 1, Stage::Locomotion, 1, &stats);
  ASSERT_EQ(next.size(), def.population_size);
  EXPECT_EQ(next[0], pop[17]);
  EXPECT_EQ(next[1], pop[3]);
  EXPECT_EQ(next[2], pop[150]);
  EXPECT_EQ(next[3], pop[99]);
  EXPECT_EQ(stats.elites, 4u);
  EXPECT_EQ(stats.crossovers + stats.copies, def.population_size - 4);
}

TEST(Breeding, NonFiniteFitnessRanksLowest) {
  GpDef def;
  def.population_size = 10;
  def.elitism = 4;
  def.pool_size = 2;
  const auto pop = canonical(def, Sensing::On, 3);
  std::vector<double> f(10, 1.0);
  f[0] = std::numeric_limits<double>::quiet_NaN();
  f[1] = std::numeric_limits<double>::infinity();
  f[5] = 2.0;
  const auto next = next_generation(pop, f, def, Sensing::On, 1, Stage::Locomotion, 1);
  EXPECT_EQ(next[0], pop[5]);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NE(next[i], pop[0]);
    EXPECT_NE(next[i], pop[1]);
  }
}

TEST(Breeding, SameCoordinatesSameGenerationOtherwiseDifferent) {
  const GpDef def;
  const auto pop = canonical(def, Sensing::On, 4);
  const auto f = random_fitness(pop.size(), 5);
  const auto a = next_generation(pop, f, def, Sensing::On, 10, Stage::Sensing, 3);
  EXPECT_EQ(a, next_generation(pop, f, def, Sensing::On, 10, Stage::Sensing, 3));
  for (const auto& other : {next_generation(pop, f, def, Sensing::On, 11, Stage::Sensing, 3),
                            next_generation(pop, f, def, Sensing::On, 10, Stage::Locomotion, 3),
                            next_generation(pop, f, def, Sensing::On, 10, Stage::Sensing, 4)}) {
    std::size_t differ = 0;
    for (std::size_t i = def.elitism; i < a.size(); ++i)
      differ += a[i] != other[i];
    EXPECT_GT(differ, 150u);
  }
}

TEST(Breeding, EachSlotDependsOnlyOnItsCoordinates) {
  const GpDef def;
  const auto pop = canonical(def, Sensing::On, 6);
  const auto f = random_fitness(pop.size(), 7);
  const auto next = next_generation(pop, f, def, Sensing::On, 12, Stage::Sensing, 5);
  // Breeding any slot alone, in any order, gives the same offspring.
  for (std::size_t slot = next.size() - 1; slot >= def.elitism; --slot)
    EXPECT_EQ(next[slot], breed_offspring(pop, f, def, Sensing::On, 12, Stage::Sensing, 5, slot))
        << slot;
}

TEST(Breeding, RatiosAndMutationRateBehaveAsConfigured) {
  for (const auto& [reproduction, mutation] : {std::pair{0.9, 0.01}, std::pair{0.6, 0.25}}) {
    GpDef def;
    def.reproduction_ratio = reproduction;
    def.selection_ratio = 1.0 - reproduction;
    def.mutation_rate = mutation;
    const auto pop = canonical(def, Sensing::On, 8);
    const auto f = random_fitness(pop.size(), 9);
    BreedingStats stats;
    for (std::uint32_t gen = 1; gen <= 50; ++gen)
      next_generation(pop, f, def, Sensing::On, 3, Stage::Locomotion, gen, &stats);
    const double bred = static_cast<double>(stats.crossovers + stats.copies);  // 9800
    ASSERT_EQ(bred, 50.0 * 196.0);
    const auto sd = [&](double p) { return std::sqrt(p * (1 - p) / bred); };
    EXPECT_NEAR(stats.crossovers / bred, reproduction, 4 * sd(reproduction));
    EXPECT_NEAR(stats.mutations / bred, mutation, 4 * sd(mutation));
  }
}

TEST(Breeding, WithoutCrossoverOrMutationOffspringAreTournamentWinners) {
  GpDef def;
  def.reproduction_ratio = 0.0;
  def.selection_ratio = 1.0;
  def.mutation_rate = 0.0;
  const auto pop = canonical(def, Sensing::On, 10);
  std::vector<double> f(pop.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    f[i] = static_cast<double>(i);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::uint32_t gen = 1; gen <= 20; ++gen) {
    const auto next = next_generation(pop, f, def, Sensing::On, 1, Stage::Locomotion, gen);
    for (std::size_t i = def.elitism; i < next.size(); ++i) {
      // Random initial genomes are distinct, so each offspring names its parent.
      const auto it = std::find(pop.begin(), pop.end(), next[i]);
      ASSERT_NE(it, pop.end());
      sum += static_cast<double>(it - pop.begin());
      ++n;
    }
  }
  // A binary tournament picks index i with probability (2i + 1) / N^2: mean about 2N/3 = 133.
  EXPECT_NEAR(sum / static_cast<double>(n), 132.8, 3.0);
}

TEST(Breeding, CrossoverMakesNewGenomes) {
  GpDef def;
  def.reproduction_ratio = 1.0;
  def.selection_ratio = 0.0;
  def.mutation_rate = 0.0;
  const auto pop = canonical(def, Sensing::On, 11);
  const auto f = random_fitness(pop.size(), 12);
  const auto next = next_generation(pop, f, def, Sensing::On, 1, Stage::Locomotion, 1);
  std::size_t copies = 0;
  for (std::size_t i = def.elitism; i < next.size(); ++i)
    for (const Genome& g : pop)
      copies += next[i] == g ? 1 : 0;
  // A crossover child equals a parent only when equal material was swapped.
  EXPECT_LT(copies, 40u);
}

TEST(Breeding, TypingAndLimitsHoldOverGenerationsFromGt) {
  const GpDef def;
  // Stage 1: sensorless, from canonical; then stage 2 from GT with its six best.
  auto pop = canonical(def, Sensing::Off, 13);
  BreedingStats stats;
  for (std::uint32_t gen = 1; gen <= 15; ++gen) {
    pop = next_generation(pop, random_fitness(pop.size(), gen), def, Sensing::Off, 13,
                          Stage::Locomotion, gen, &stats);
    for (const Genome& g : pop)
      ASSERT_EQ(violation(g, Sensing::Off, def.sensorless_limits), "");
  }
  const auto pool = best_genomes(pop, random_fitness(pop.size(), 99), def.pool_size);
  pop = initial_population(Approach::Gt, pool, def, Sensing::On, 13, Stage::Sensing);
  for (std::uint32_t gen = 1; gen <= 15; ++gen) {
    pop = next_generation(pop, random_fitness(pop.size(), 100 + gen), def, Sensing::On, 13,
                          Stage::Sensing, gen, &stats);
    for (const Genome& g : pop)
      ASSERT_EQ(violation(g, Sensing::On, def.limits), "");
  }
}

TEST(Breeding, BadArgumentsAreRejected) {
  const GpDef def;
  const auto pop = canonical(def, Sensing::On, 14);
  EXPECT_THROW(
      next_generation(pop, std::vector<double>(3), def, Sensing::On, 1, Stage::Locomotion, 1),
      InternalError);
  EXPECT_THROW(next_generation({}, {}, def, Sensing::On, 1, Stage::Locomotion, 1), InternalError);
}

}  // namespace
}  // namespace snakebot
