// The generation loop with a stand-in for the simulation, for tests/master/evolution*_test.cpp: an
// evaluator that records every trial the master asks for and answers with a fitness drawn from
// (genome, scene, trial seed), the small run config the tests vary, and their scratch folders.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/base/config_reader.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "master/evolution.hpp"
#include "master/run_config.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot::testing {

// One trial the master asked for.
struct Asked {
  GenomeKey genome;
  TrialSpec trial;
  double fitness = 0;
};

// Answers every trial with a fitness in [0, 150) drawn from (genome, map, trial seed), and
// records the batches (one batch = one generation's simulations). Returns Stopped, without
// answering, at batch number `stop_at` (1-based; 0 = never).
class FakeEvaluator final : public BatchEvaluator {
 public:
  explicit FakeEvaluator(std::size_t stop_at = 0) : stop_at_(stop_at) {}
  TrialBatch evaluate(const std::vector<TrialJob>& jobs) override {
    if (stop_at_ != 0 && ++calls_ == stop_at_) return TrialBatch{BatchOutcome::Stopped, {}};
    TrialBatch out;
    std::vector<Asked> batch;
    for (const TrialJob& j : jobs) {
      const std::string xml = genome_to_xml(*j.genome);
      Asked a{genome_key(xml), j.trial, 0};
      const std::uint64_t h = fnv1a64(xml + "/" + std::to_string(j.trial.scene.map_seed) + "/" +
                                      std::to_string(j.trial.trial_seed));
      a.fitness = static_cast<double>(h % 15000) / 100.0;
      TrialResult res;
      res.fitness = a.fitness;
      out.results.push_back(res);
      batch.push_back(a);
    }
    batches.push_back(batch);
    return out;
  }
  int parallelism() const override { return 1; }
  int ranks() const override { return 1; }

  std::vector<std::vector<Asked>> batches;

 private:
  std::size_t stop_at_;
  std::size_t calls_ = 0;
};

// The pool is the last generation's best here, so that one batch is one generation; the hall of
// fame's re-run pool has a test of its own (EvolutionPool).
inline const char* const kBase = R"(
[run]
approach = "gt"
seed = 3
pool_from = "last_generation"
stage1_generations = 4
stage2_generations = 4
target_fitness = 1000
[fitness]
curriculum = "rough"
[gp]
population_size = 10
elitism = 2
pool_size = 3
)";

// The run config kBase with `overrides` ("dotted.key=value", as --set).
inline RunConfig config(const std::vector<std::string>& overrides) {
  toml::table t = parse_toml_text(kBase, "test config");
  for (const std::string& o : overrides)
    apply_override(t, o);
  return read_run_config(t, "test config");
}

// The folder for a test's run `name`: run/ in a fresh, empty scratch folder (run/ not created).
inline std::string scratch(const std::string& name) {
  return (testing::fresh_scratch_dir("evolution_" + name) / "run").string();
}

// The (stage, generation) of each batch of a run that never stops early: stage-1 generations,
// then stage-2 ones (every generation simulates something under the "generation" policies).
inline std::pair<Stage, std::uint32_t> batch_generation(std::size_t b, std::uint32_t stage1) {
  return b < stage1 ? std::pair(Stage::Locomotion, static_cast<std::uint32_t>(b))
                    : std::pair(Stage::Sensing, static_cast<std::uint32_t>(b - stage1));
}

}  // namespace snakebot::testing
