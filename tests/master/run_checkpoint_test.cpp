// A checkpoint read back for --resume is checked against its run's config as strictly as a
// genome file: the digest only shows the file is whole (a hand edit can recompute it), so every
// field must also be a state the run can be in. Checkpoints here come from real runs of the
// generation loop with a stand-in for the simulation.
#include "master/run_checkpoint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "master/evolution.hpp"
#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::input_error_of;

// Fitness in [0, 100) from the genome and the trial: a run without a simulation.
// Stops (without answering) at batch `stop_at`, 1-based; 0: never.
class HashEvaluator final : public BatchEvaluator {
 public:
  explicit HashEvaluator(std::size_t stop_at = 0) : stop_at_(stop_at) {}
  TrialBatch evaluate(const std::vector<TrialJob>& jobs) override {
    if (++calls_ == stop_at_) return TrialBatch{BatchOutcome::Stopped, {}};
    TrialBatch out;
    for (const TrialJob& j : jobs) {
      TrialResult r;
      r.fitness = static_cast<double>(
                      fnv1a64(genome_to_xml(*j.genome) + "/" + std::to_string(j.trial.trial_seed)) %
                      10000) /
                  100.0;
      out.results.push_back(r);
    }
    return out;
  }
  int parallelism() const override { return 1; }
  int ranks() const override { return 1; }

 private:
  std::size_t stop_at_;
  std::size_t calls_ = 0;
};

RunConfig config(const std::vector<std::string>& overrides) {
  toml::table t = parse_toml_text(
      "[run]\napproach = \"gt\"\nseed = 5\nstage1_generations = 2\nstage2_generations = 3\n"
      "target_fitness = 1000\nstage1_stop = \"generations\"\n[fitness]\ncurriculum = "
      "\"rough\"\n[gp]\npopulation_size = 8\nelitism = 2\npool_size = 3\n",
      "test config");
  for (const std::string& o : overrides)
    apply_override(t, o);
  return read_run_config(t, "test config");
}

// Checkpoints of a run: its final one and, unless canonical, the last of stage 1 (the run
// stopped in the first generation of stage 2, the third batch).
struct Checkpoints {
  CheckpointState stage2;
  CheckpointState stage1;
};

CheckpointState checkpoint_of(const RunConfig& c, const std::string& name, std::size_t stop_at) {
  const fs::path scratch = testing::fresh_scratch_dir("run_checkpoint_" + name);
  const fs::path dir = scratch / "run";
  HashEvaluator e(stop_at);
  EXPECT_EQ(start_run(c, dir.string(), e),
            stop_at == 0 ? EvolveOutcome::Finished : EvolveOutcome::Stopped);
  CheckpointState cp = read_checkpoint((dir / kCheckpointFile).string());
  fs::remove_all(scratch);
  return cp;
}

Checkpoints run_once(const RunConfig& c, const std::string& name) {
  Checkpoints out{checkpoint_of(c, name, 0), {}};
  if (c.approach != Approach::Canonical) {
    out.stage1 = checkpoint_of(c, name, 3);
    EXPECT_EQ(out.stage1.stage, Stage::Locomotion);
  }
  return out;
}

// The message check_checkpoint() gives for `cp` changed by `edit`.
std::string refusal(const CheckpointState& cp, const RunConfig& c,
                    const std::function<void(CheckpointState&)>& edit) {
  CheckpointState changed = cp;
  edit(changed);
  return input_error_of([&] { check_checkpoint(changed, c, "run/checkpoint.xml"); });
}

TEST(CheckCheckpoint, TheRunsOwnCheckpointsPass) {
  const RunConfig c = config({});
  const Checkpoints cps = run_once(c, "own");
  EXPECT_EQ(input_error_of([&] { check_checkpoint(cps.stage2, c, "x"); }), "");
  EXPECT_EQ(input_error_of([&] { check_checkpoint(cps.stage1, c, "x"); }), "");
  const RunConfig canonical = config({"run.approach=canonical"});
  const Checkpoints cc = run_once(canonical, "canonical");
  EXPECT_EQ(input_error_of([&] { check_checkpoint(cc.stage2, canonical, "x"); }), "");
}

TEST(CheckCheckpoint, SizesAndRangesOfTheStateAreTheConfigs) {
  const RunConfig c = config({});
  const CheckpointState cp = run_once(c, "sizes").stage2;
  EXPECT_THAT(refusal(cp, c,
                      [](CheckpointState& s) {
                        s.population.pop_back();
                        s.fitness.pop_back();
                      }),
              HasSubstr("run/checkpoint.xml: <population> holds 7 genomes, and "
                        "gp.population_size is 8"));
  EXPECT_THAT(refusal(cp, c,
                      [](CheckpointState& s) {
                        s.population.push_back(s.population[0]);
                        s.fitness.push_back(1);
                      }),
              HasSubstr("holds 9 genomes"));
  EXPECT_THAT(refusal(cp, c,
                      [](CheckpointState& s) {
                        s.population.clear();
                        s.fitness.clear();
                      }),
              HasSubstr("holds 0 genomes"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.generation = 4294967295u; }),
              HasSubstr("<state> generation 4294967295 is past the stage 2 cap: its generations "
                        "are 0..2"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.fitness[3] = std::nan(""); }),
              HasSubstr("<population> genome 3 has fitness nan, not a finite number >= 0"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.fitness[0] = -1; }),
              HasSubstr("genome 0 has fitness -1"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.pool.clear(), s.pool_fitness.clear(); }),
              HasSubstr("<pool> holds 0 genomes; stage 2 of seeding and GT has 1 to "
                        "gp.pool_size = 3"));
  EXPECT_THAT(refusal(cp, c,
                      [](CheckpointState& s) {
                        s.pool.assign(4, s.pool[0]);
                        s.pool_fitness.assign(4, 1.0);
                      }),
              HasSubstr("<pool> holds 4 genomes"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.best.reset(); }),
              HasSubstr("<best> holds no genome"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.best_generation = s.generation + 1; }),
              HasSubstr("<state> best_generation 3 is after generation 2"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.best_fitness = INFINITY; }),
              HasSubstr("best_fitness inf"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.simulations = s.evaluations + 1; }),
              HasSubstr("exceed evaluations"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.wall_seconds = -1; }),
              HasSubstr("wall_seconds"));
  EXPECT_THAT(refusal(cp, c, [](CheckpointState& s) { s.cache.at(0).fitness = NAN; }),
              HasSubstr("<cache> holds a fitness that is not finite"));
}

TEST(CheckCheckpoint, GenomesObeyTheirStagesRules) {
  const RunConfig c = config({"gp.max_depth=24"});
  const Checkpoints cps = run_once(c, "rules");
  // A sensing genome in the sensorless stage 1.
  Genome sensing = cps.stage2.best.value();
  sensing.vertical = Tree{{{Symbol::Add}, {Symbol::Lrf}, {Symbol::Time}}};
  EXPECT_THAT(refusal(cps.stage1, c, [&](CheckpointState& s) { s.population[2] = sensing; }),
              HasSubstr("<population> genome 2 breaks the stage 1 rules"));
  // Deeper than gp.max_depth, though within what the file format reads.
  Genome deep = cps.stage2.best.value();
  deep.horizontal.nodes.clear();
  for (int level = 0; level < 30; ++level)
    deep.horizontal.nodes.push_back({Symbol::Sin});
  deep.horizontal.nodes.push_back({Symbol::Time});
  EXPECT_THAT(refusal(cps.stage2, c, [&](CheckpointState& s) { s.best = deep; }),
              HasSubstr("<best> genome breaks the stage 2 rules"));
  EXPECT_THAT(refusal(cps.stage2, c, [&](CheckpointState& s) { s.pool[0] = deep; }),
              HasSubstr("<pool> genome 0"));
}

TEST(CheckCheckpoint, StagesTerrainAndRowsAreTheRunsOwn) {
  const RunConfig c = config({});
  const Checkpoints cps = run_once(c, "stages");
  const RunConfig canonical = config({"run.approach=canonical"});
  EXPECT_THAT(refusal(cps.stage1, canonical, [](CheckpointState&) {}),
              HasSubstr("<state> stage 1 in a run that has only stage 2 (canonical GP)"));
  // Stage 1 runs on the plain, always smooth; it has no pool yet.
  EXPECT_THAT(refusal(cps.stage1, c, [](CheckpointState& s) { s.terrain = Terrain::Rough; }),
              HasSubstr("<state> terrain rough in stage 1"));
  EXPECT_THAT(refusal(cps.stage1, c,
                      [&](CheckpointState& s) {
                        s.pool = cps.stage2.pool;
                        s.pool_fitness = cps.stage2.pool_fitness;
                      }),
              HasSubstr("<pool> holds 3 genomes in stage 1, where there is none"));
  const RunConfig smooth = config({"fitness.curriculum=smooth"});
  EXPECT_THAT(refusal(cps.stage2, smooth, [](CheckpointState&) {}),
              HasSubstr("<state> terrain rough in stage 2 with fitness.curriculum = \"smooth\""));
  // The rows end with this generation's, with its counts.
  EXPECT_THAT(refusal(cps.stage2, c,
                      [](CheckpointState& s) {
                        s.stats_rows = s.stats_rows.substr(
                            0, s.stats_rows.rfind('\n', s.stats_rows.size() - 2) + 1);
                      }),
              HasSubstr("<stats> does not end with the row of stage 2 generation 2"));
  EXPECT_THAT(refusal(cps.stage2, c, [](CheckpointState& s) { s.evaluations += 1; }),
              HasSubstr("<stats> last row counts"));
  EXPECT_THAT(refusal(cps.stage2, c, [](CheckpointState& s) { s.stats_rows = "garbage\n"; }),
              HasSubstr("run/checkpoint.xml <stats>"));
}

// The hall of fame: each entry of a generation the rows hold, on that generation's trials, with
// a genome of its stage; distinct; each stage's best the state's; sized as the config says.
TEST(CheckCheckpoint, TheHallOfFameIsTheRunsOwn) {
  const RunConfig c = config({});
  const CheckpointState cp = run_once(c, "hall").stage2;
  ASSERT_TRUE(cp.hall_of_fame.has_value());
  const HallOfFame& hall = *cp.hall_of_fame;
  ASSERT_FALSE(hall.of_stage(Stage::Locomotion).empty());
  const std::size_t first_stage1 = hall.of_stage(Stage::Sensing).size();
  ASSERT_GE(first_stage1, 2u);
  // A checkpoint of an older snakebot has none: read all the same (the resumed run begins one).
  EXPECT_EQ(refusal(cp, c, [](CheckpointState& s) { s.hall_of_fame.reset(); }), "");
  EXPECT_THAT(refusal(cp, config({"run.hall_of_fame=4"}), [](CheckpointState&) {}),
              HasSubstr("run/checkpoint.xml: <hall_of_fame> size 10, and run.hall_of_fame is 4"));
  EXPECT_THAT(refusal(cp, config({"fitness.aggregate=median"}), [](CheckpointState&) {}),
              HasSubstr("<hall_of_fame> aggregate \"mean\", and fitness.aggregate is \"median\""));
  const auto entry = [](CheckpointState& s, std::size_t i) -> HallOfFameEntry& {
    return s.hall_of_fame->entries.at(i);
  };
  EXPECT_THAT(refusal(cp, c, [&](CheckpointState& s) { entry(s, 1).trial_seeds[0] += 1; }),
              HasSubstr("<hall_of_fame> entry 1 (stage 2 generation " +
                        std::to_string(hall.entries[1].generation) +
                        ") records other trials than the ones that generation was scored on"));
  EXPECT_THAT(
      refusal(cp, c, [&](CheckpointState& s) { entry(s, 1).generation = 99; }),
      HasSubstr("entry 1 (stage 2 generation 99) is of a generation <stats> does not hold"));
  EXPECT_THAT(refusal(cp, c, [&](CheckpointState& s) { entry(s, 1).index = 8; }),
              HasSubstr("has index 8, past gp.population_size 8"));
  EXPECT_THAT(refusal(cp, c, [&](CheckpointState& s) { entry(s, 1).genome = entry(s, 0).genome; }),
              HasSubstr("entry 1 (stage 2 generation"));
  EXPECT_THAT(refusal(cp, c, [&](CheckpointState& s) { entry(s, 1).genome = entry(s, 0).genome; }),
              HasSubstr("holds a genome an earlier entry of its stage holds"));
  EXPECT_THAT(refusal(cp, c, [&](CheckpointState& s) { entry(s, 0).fitness += 1; }),
              HasSubstr("<hall_of_fame>'s best of stage 2 is not the <best> genome of <state>"));
  Genome sensing = hall.entries[first_stage1].genome;
  sensing.vertical = Tree{{{Symbol::Add}, {Symbol::Lrf}, {Symbol::Time}}};
  EXPECT_THAT(
      refusal(cp, c, [&](CheckpointState& s) { entry(s, first_stage1).genome = sensing; }),
      HasSubstr("(stage 1 generation " + std::to_string(hall.entries[first_stage1].generation) +
                ") breaks the rules of its stage"));
  EXPECT_THAT(
      refusal(cp, c, [&](CheckpointState& s) { s.hall_of_fame->entries.resize(first_stage1); }),
      HasSubstr("<hall_of_fame> holds no genome of stage 1, which the run has done"));
  EXPECT_THAT(refusal(cp, c,
                      [](CheckpointState& s) {
                        s.hall_of_fame->begins = GenerationPlace{Stage::Sensing, 99};
                      }),
              HasSubstr("<hall_of_fame> begins at stage 2 generation 99, which <stats> does not "
                        "hold"));
  EXPECT_THAT(refusal(cp, c,
                      [](CheckpointState& s) {
                        s.hall_of_fame->begins = GenerationPlace{Stage::Sensing, 2};
                      }),
              HasSubstr("is older than the hall, which begins at stage 2 generation 2"));
}

}  // namespace
}  // namespace snakebot
