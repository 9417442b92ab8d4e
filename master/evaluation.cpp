#include "master/evaluation.hpp"

#include <algorithm>
#include <string>

#include "common/genome/genome_xml.hpp"
#include "master/trial_order.hpp"

namespace snakebot {

PopulationEvaluator::PopulationEvaluator(BatchEvaluator& evaluator, std::vector<CacheEntry>& cache,
                                         FitnessAggregate aggregate)
    : evaluator_(evaluator), cache_(cache), aggregate_(aggregate) {
  for (const CacheEntry& e : cache_)
    known_[Key{e.genome, e.scene.kind, e.scene.terrain, e.scene.map_seed, e.trial_seed}] =
        e.fitness;
}

void PopulationEvaluator::forget_other_trials(const GenerationTrials& trials) {
  const auto used = [&](const SceneSpec& scene, std::uint64_t seed) {
    return scene == trials.scene && std::find(trials.trial_seeds.begin(), trials.trial_seeds.end(),
                                              seed) != trials.trial_seeds.end();
  };
  std::erase_if(cache_, [&](const CacheEntry& e) { return !used(e.scene, e.trial_seed); });
  std::erase_if(known_, [&](const auto& item) {
    const Key& k = item.first;
    return !used(SceneSpec{k.kind, k.terrain, k.map_seed}, k.trial_seed);
  });
}

std::optional<GenerationScore> PopulationEvaluator::evaluate(const std::vector<Genome>& population,
                                                             const GenerationTrials& trials) {
  const SceneSpec& sc = trials.scene;
  const std::vector<std::uint64_t>& seeds = trials.trial_seeds;
  forget_other_trials(trials);
  const std::size_t n = population.size();
  // Each genome is written once: its text keys its results and is what its jobs send
  // (TrialJob::genome_xml). Writing checks the trees (complete, typed, finite constants; an
  // InternalError otherwise): the master's one check of a genome before it is sent. The run's
  // rules (sensing, depth and size limits) hold upstream and are not checked here: breeding keeps
  // them by construction (master/initialisation.cpp and variation.cpp within gp_def.cpp's
  // bounds), a pool or a checkpoint is checked when read (master/seed_pool.cpp,
  // run_checkpoint.cpp). The worker checks what it receives (worker/trial_server.cpp).
  std::vector<std::string> xml(n);
  std::vector<GenomeKey> keys(n);
  // The trials not known yet, each once, in population and seed order.
  std::vector<TrialJob> jobs;
  std::vector<Key> job_keys;
  std::map<Key, std::size_t> queued;
  for (std::size_t i = 0; i < n; ++i) {
    xml[i] = genome_to_xml(population[i]);
    keys[i] = genome_key(xml[i]);
    for (std::uint64_t seed : seeds) {
      const Key k{keys[i], sc.kind, sc.terrain, sc.map_seed, seed};
      if (known_.contains(k) || queued.contains(k)) continue;
      queued.emplace(k, jobs.size());
      jobs.push_back(
          TrialJob{.genome = &population[i], .trial = TrialSpec{sc, seed}, .genome_xml = &xml[i]});
      job_keys.push_back(k);
    }
  }
  // The longest predicted trials are dispatched first, so that the batch ends on short ones;
  // results are put back in job order, so nothing below depends on the order of dispatch.
  std::vector<double> cost;
  cost.reserve(jobs.size());
  for (const TrialJob& job : jobs)
    cost.push_back(predicted_trial_cost_ms(*job.genome));
  const std::vector<std::size_t> order = longest_first(cost);
  std::vector<TrialJob> dispatched;
  dispatched.reserve(jobs.size());
  for (std::size_t k : order)
    dispatched.push_back(jobs[k]);
  TrialBatch batch = evaluator_.evaluate(dispatched);
  if (batch.outcome == BatchOutcome::Stopped) return std::nullopt;
  std::vector<TrialResult> results(jobs.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    results[order[k]] = std::move(batch.results[k]);
  GenerationScore score;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    TrialResult& r = results[j];
    if (r.status == TrialStatus::Error && score.errors++ < 3)
      score.error_messages.push_back(r.message);
    score.unstable += r.status == TrialStatus::Unstable ? 1 : 0;
    score.escaped += r.status == TrialStatus::Escaped ? 1 : 0;
    r.fitness = trial_score(r);
    known_[job_keys[j]] = r.fitness;
    cache_.push_back(
        CacheEntry{job_keys[j].genome, sc, job_keys[j].trial_seed, r.status, r.fitness});
  }
  score.simulated = jobs.size();
  score.evaluations = n * seeds.size();
  score.reused = score.evaluations - score.simulated;
  score.fitness.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> f;
    f.reserve(seeds.size());
    for (std::uint64_t seed : seeds)
      f.push_back(known_.at(Key{keys[i], sc.kind, sc.terrain, sc.map_seed, seed}));
    score.fitness[i] = aggregate_fitness(std::move(f), aggregate_);
  }
  return score;
}

}  // namespace snakebot
