// The property GT seeding exists for (paper, "Genetic Transposition in GP" and the discussion):
// the seed forms part of each new individual so that "the genetic makeup of the generic
// locomotion features" stays intact, while the transposon lets evolution try out sensing
// "without the risk of damaging the already evolved, fast locomotion control". Measured here on
// whole trials: GT individuals built by initial_population() (the code path of `evolve` and
// `snakebot seed`) from a pool of one seed move like the seed on the plain, where no LRF sees
// anything, and differently from it in the rough corridor, where the LRFs see walls and boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/genome/genome_xml.hpp"
#include "master/gp_def.hpp"
#include "master/seeding.hpp"
#include "worker/trial.hpp"

namespace snakebot {
namespace {

constexpr std::size_t kGtIndividuals = 50;
constexpr std::uint64_t kTrialSeed = 3;

struct Fidelity {
  double seed_plain = 0, seed_corridor = 0;
  std::size_t within_10_percent_on_plain = 0;  // |f - f_seed| <= 0.1 f_seed
  std::size_t differ_in_corridor = 0;          // f != f_seed
};

Fidelity measure(const std::string& seed_file, GtConstruction construction) {
  const Genome seed = read_genome_file(SNAKEBOT_SOURCE_DIR "/configs/genomes/" + seed_file,
                                       GenomeRules{Sensing::Off, TreeLimits{}});
  GpDef def;
  def.gt_construction = construction;
  def.population_size = kGtIndividuals + 1;  // the seed copied in, then 50 GT individuals
  const std::vector<Genome> pop = initial_population(Approach::Gt, {seed}, def, Sensing::On,
                                                     /*run_seed=*/20261216, Stage::Sensing);
  TrialRunner runner{SimDef{}};
  const TrialSpec plain{SceneSpec{SceneKind::Plain, Terrain::Smooth, 0}, kTrialSeed};
  const TrialSpec corridor{SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, kTrialSeed};
  Fidelity f;
  f.seed_plain = runner.run(seed, plain).fitness;
  f.seed_corridor = runner.run(seed, corridor).fitness;
  for (std::size_t i = 1; i < pop.size(); ++i) {
    const double p = runner.run(pop[i], plain).fitness;
    const double c = runner.run(pop[i], corridor).fitness;
    f.within_10_percent_on_plain += std::abs(p - f.seed_plain) <= 0.1 * f.seed_plain;
    f.differ_in_corridor += c != f.seed_corridor;
  }
  std::printf(
      "%s, %s construction: seed %.1f on the plain, %.1f in the rough corridor; of %zu GT "
      "individuals %zu within 10%% on the plain, %zu different in the corridor\n",
      seed_file.c_str(), std::string(gt_construction_name(construction)).c_str(), f.seed_plain,
      f.seed_corridor, kGtIndividuals, f.within_10_percent_on_plain, f.differ_in_corridor);
  return f;
}

void expect_preserving_fidelity(const std::string& seed_file) {
  const Fidelity f = measure(seed_file, GtConstruction::Preserving);
  ASSERT_GT(f.seed_plain, 30.0) << seed_file << " is not a mover on the plain";
  EXPECT_GE(f.within_10_percent_on_plain, kGtIndividuals * 9 / 10);
  EXPECT_GE(f.differ_in_corridor, kGtIndividuals / 2);
}

TEST(GtFidelity, PreservingGtKeepsTheShippedSidewinderGaitUntilItSenses) {
  expect_preserving_fidelity("sidewinder.xml");
}

TEST(GtFidelity, PreservingGtKeepsAnEvolvedStageOneGaitUntilItSenses) {
  expect_preserving_fidelity("evolved-stage1.xml");
}

// The construction of Figure 1 read literally, f(A, g(R, B)), for comparison: measured, and
// expected to lose the gait in most individuals (this is why it is not the default).
TEST(GtFidelity, LiteralGtLosesTheGaitInMostIndividuals) {
  const Fidelity f = measure("sidewinder.xml", GtConstruction::Literal);
  EXPECT_LT(f.within_10_percent_on_plain, kGtIndividuals / 2);
}

}  // namespace
}  // namespace snakebot
