// A worker's answer to trial requests: a good request gives the same result as running the trial
// directly; a malformed request or genome gives status error with the reason, never an exception.
// The two batch evaluators: in this process, and dispatched to worker ranks (threads on an
// in-memory transport), give the same bits whatever the number of ranks.
#include "worker/trial_server.hpp"
#include "worker/in_process_evaluator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <future>
#include <mutex>
#include <thread>

#include "common/base/stop_signal.hpp"
#include "common/cluster/dispatch.hpp"
#include "common/cluster/protocol.hpp"
#include "common/genome/genome_xml.hpp"
#include "support/memory_transport.hpp"
#include "test_genomes.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;

SimDef short_trials() {
  SimDef def = default_sim_def();
  def.physics.trial_duration_s = 0.4;
  return def;
}

TEST(TrialService, AnswersAGoodRequestLikeTheTrialItself) {
  const SimDef def = short_trials();
  TrialRunner runner(def);
  const TrialSpec spec{SceneSpec{SceneKind::Corridor, Terrain::Rough, 3}, 11};
  const Genome g = testing::sidewinder();
  const std::string reply = handle_trial_request(
      encode_request(TrialRequest{spec, genome_to_xml(g)}), runner, GenomeRules{});
  const TrialResult via_service = decode_result(reply, "reply");
  EXPECT_EQ(via_service.status, TrialStatus::Ok);
  TrialRunner direct(def);
  EXPECT_EQ(via_service, direct.run(g, spec));
}

TEST(TrialService, BadRequestsAndGenomesBecomeErrorResults) {
  TrialRunner runner(short_trials());
  TrialResult r = decode_result(handle_trial_request("garbage", runner, GenomeRules{}), "reply");
  EXPECT_EQ(r.status, TrialStatus::Error);
  EXPECT_EQ(r.fitness, 0.0);
  EXPECT_THAT(r.message, HasSubstr("expected a \"trial\" message"));

  const TrialSpec spec{SceneSpec{SceneKind::Plain, Terrain::Smooth, 0}, 1};
  r = decode_result(
      handle_trial_request(encode_request(TrialRequest{spec, "<genome version=\"2\">"}), runner,
                           GenomeRules{}),
      "reply");
  EXPECT_EQ(r.status, TrialStatus::Error);
  EXPECT_THAT(r.message, HasSubstr("trial request genome"));

  // A genome that breaks the run's rules (LRF where sensing is off) is refused, not simulated.
  Genome g = testing::sidewinder();
  g.horizontal = testing::tree({testing::op(Symbol::Lrf)});
  r = decode_result(handle_trial_request(encode_request(TrialRequest{spec, genome_to_xml(g)}),
                                         runner, GenomeRules{Sensing::Off, TreeLimits{}}),
                    "reply");
  EXPECT_EQ(r.status, TrialStatus::Error);
  EXPECT_THAT(r.message, HasSubstr("lrf"));
  // The runner still works after the failures.
  EXPECT_EQ(runner.run(testing::sidewinder(), spec).status, TrialStatus::Ok);
}

// Two genomes on three scenes, two trial seeds each: twelve jobs.
struct Jobs {
  std::vector<Genome> genomes{testing::sidewinder(), testing::constant_genome(0.3)};
  std::vector<TrialJob> jobs;
  Jobs() {
    for (const Genome& g : genomes)
      for (const SceneSpec& scene : {SceneSpec{SceneKind::Plain, Terrain::Smooth, 1},
                                     SceneSpec{SceneKind::Corridor, Terrain::Smooth, 1},
                                     SceneSpec{SceneKind::Corridor, Terrain::Rough, 7}})
        for (std::uint64_t seed : {3u, 4u})
          jobs.push_back(TrialJob{&g, TrialSpec{scene, seed}});
  }
};

TEST(InProcessEvaluator, GivesTheTrialsOwnResultsInJobOrder) {
  const SimDef def = short_trials();
  const Jobs j;
  InProcessEvaluator evaluator(def, GenomeRules{Sensing::On, TreeLimits{}});
  EXPECT_EQ(evaluator.parallelism(), 1);
  EXPECT_EQ(evaluator.ranks(), 1);
  const TrialBatch batch = evaluator.evaluate(j.jobs);
  ASSERT_EQ(batch.outcome, BatchOutcome::Complete);
  ASSERT_EQ(batch.results.size(), j.jobs.size());
  TrialRunner direct(def);
  for (std::size_t i = 0; i < j.jobs.size(); ++i)
    EXPECT_EQ(batch.results[i], direct.run(*j.jobs[i].genome, j.jobs[i].trial)) << i;
}

TEST(InProcessEvaluator, AGenomeBreakingItsRulesIsAnErrorResultAsOnAWorker) {
  Genome g = testing::sidewinder();
  g.horizontal = testing::tree({testing::op(Symbol::Lrf)});
  const GenomeRules sensorless{Sensing::Off, TreeLimits{}};
  InProcessEvaluator evaluator(short_trials(), sensorless);
  const TrialSpec spec{SceneSpec{SceneKind::Plain, Terrain::Smooth, 0}, 1};
  const TrialBatch batch = evaluator.evaluate({TrialJob{&g, spec}});
  ASSERT_EQ(batch.results.size(), 1u);
  EXPECT_EQ(batch.results[0].status, TrialStatus::Error);
  EXPECT_EQ(batch.results[0].fitness, 0.0);
  EXPECT_THAT(batch.results[0].message, HasSubstr("lrf"));
  TrialRunner worker_side(short_trials());
  EXPECT_EQ(decode_result(handle_trial_request(encode_request(TrialRequest{spec, genome_to_xml(g)}),
                                               worker_side, sensorless),
                          "reply")
                .status,
            TrialStatus::Error);
}

TEST(InProcessEvaluator, AStopRequestEndsTheBatch) {
  const Jobs j;
  InProcessEvaluator evaluator(short_trials(), GenomeRules{Sensing::On, TreeLimits{}});
  request_stop();
  const TrialBatch batch = evaluator.evaluate(j.jobs);
  clear_stop_request();
  EXPECT_EQ(batch.outcome, BatchOutcome::Stopped);
}

// The jobs through a DispatchEvaluator on an in-memory network of `ranks` ranks, whose workers
// are threads. ODE's state is global to the process, so the workers take turns (a mutex); the
// order in which they take them is the scheduler's.
TrialBatch dispatched(const std::vector<TrialJob>& jobs, int ranks, const SimDef& def,
                      const GenomeRules& rules) {
  snakebot::testing::MemoryNetwork net(ranks);
  std::mutex ode;
  std::vector<std::future<ServeOutcome>> workers;
  for (int r = 1; r < ranks; ++r)
    workers.push_back(std::async(std::launch::async, [&, r] {
      if (ranks == 2) return serve_trials(net.endpoint(r), def, rules);
      TrialRunner runner(def);
      return serve_jobs(net.endpoint(r), [&](std::string_view request) {
        std::lock_guard lock(ode);
        return handle_trial_request(request, runner, rules);
      });
    }));
  TrialBatch batch;
  {
    DispatchEvaluator evaluator(net.endpoint(0), DispatchOptions{100, 60});
    EXPECT_EQ(evaluator.parallelism(), ranks - 1);
    batch = evaluator.evaluate(jobs);
  }  // Stop to every worker
  for (auto& w : workers)
    EXPECT_EQ(w.get(), ServeOutcome::Stopped);
  return batch;
}

TEST(DispatchEvaluator, GivesTheInProcessResultsBitForBitWhateverTheNumberOfRanks) {
  const SimDef def = short_trials();
  const GenomeRules rules{Sensing::On, TreeLimits{}};
  const Jobs j;
  InProcessEvaluator here(def, rules);
  const TrialBatch reference = here.evaluate(j.jobs);
  for (int ranks : {2, 4}) {
    const TrialBatch batch = dispatched(j.jobs, ranks, def, rules);
    ASSERT_EQ(batch.outcome, BatchOutcome::Complete) << ranks;
    EXPECT_EQ(batch.results, reference.results) << ranks << " ranks";
  }
}

}  // namespace
}  // namespace snakebot
