#include "report/robustness.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>

#include "common/base/errors.hpp"
#include "common/base/random.hpp"
#include "report/served_evaluator.hpp"

namespace snakebot::report {

std::vector<UnseenTrial> unseen_trials(std::uint64_t report_seed, int n) {
  std::vector<UnseenTrial> trials;
  for (int i = 0; i < n; ++i) {
    const auto index = static_cast<std::uint64_t>(i);
    trials.push_back({i, derive_seed(report_seed, 3, 0, index, StreamPurpose::MapSeed),
                      derive_seed(report_seed, 3, 0, index, StreamPurpose::TrialSeeds)});
  }
  return trials;
}

std::vector<RobustnessJob> robustness_jobs(std::size_t genomes,
                                           const std::vector<UnseenTrial>& trials) {
  std::vector<RobustnessJob> jobs;
  jobs.reserve(genomes * trials.size());
  for (std::size_t g = 0; g < genomes; ++g)
    for (const UnseenTrial& t : trials)
      jobs.push_back({g, t});
  return jobs;
}

TrialSpec unseen_corridor_trial(const UnseenTrial& t) {
  return TrialSpec{SceneSpec{SceneKind::Corridor, Terrain::Rough, t.map_seed}, t.trial_seed};
}

std::vector<std::vector<double>> rerun_on_unseen_trials(const std::vector<BestOfRun>& genomes,
                                                        const std::vector<const SimDef*>& defs,
                                                        const std::vector<UnseenTrial>& trials,
                                                        BatchEvaluator& evaluator,
                                                        const Feedback& feedback) {
  std::vector<TrialJob> jobs;
  for (const RobustnessJob& j : robustness_jobs(genomes.size(), trials))
    jobs.push_back(
        TrialJob{&genomes[j.genome].genome, unseen_corridor_trial(j.trial), defs[j.genome]});
  Progress progress("report: robustness", "trials", jobs.size(), feedback.progress);
  std::vector<double> trial_fitness;
  for (const TrialResult& r : evaluate_all(evaluator, jobs, feedback, &progress))
    trial_fitness.push_back(r.fitness);
  return fitness_by_genome(genomes.size(), trials, trial_fitness);
}

std::vector<std::vector<double>> fitness_by_genome(std::size_t genomes,
                                                   const std::vector<UnseenTrial>& trials,
                                                   const std::vector<double>& fitness) {
  const std::vector<RobustnessJob> jobs = robustness_jobs(genomes, trials);
  if (fitness.size() != jobs.size())
    throw RuntimeFailure("robustness: " + std::to_string(fitness.size()) + " results for " +
                         std::to_string(jobs.size()) + " trials");
  std::vector<std::vector<double>> out(genomes);
  for (std::size_t j = 0; j < jobs.size(); ++j)
    out[jobs[j].genome].push_back(fitness[j]);
  return out;
}

std::vector<RobustnessRow> robustness_table(const std::vector<BestOfRun>& genomes,
                                            const std::vector<std::vector<double>>& fitness,
                                            double threshold) {
  std::vector<RobustnessRow> rows;
  std::map<std::string, std::size_t> where;
  std::vector<double> sums, above;
  for (std::size_t g = 0; g < genomes.size() && g < fitness.size(); ++g) {
    const auto& f = fitness[g];
    if (f.empty()) continue;
    auto [it, fresh] = where.try_emplace(genomes[g].approach, rows.size());
    if (fresh) {
      RobustnessRow r;
      r.approach = genomes[g].approach;
      r.min = std::numeric_limits<double>::infinity();
      rows.push_back(r);
      sums.push_back(0.0);
      above.push_back(0.0);
    }
    const std::size_t i = it->second;
    RobustnessRow& r = rows[i];
    ++r.genomes;
    double worst = std::numeric_limits<double>::infinity();
    for (const double v : f) {
      ++r.trials;
      sums[i] += v;
      if (v > threshold) above[i] += 1.0;
      worst = std::min(worst, v);
    }
    r.min = std::min(r.min, worst);
    r.mean_of_worst += worst;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].mean = sums[i] / rows[i].trials;
    rows[i].share_above = above[i] / rows[i].trials;
    rows[i].mean_of_worst /= rows[i].genomes;
  }
  return rows;
}

std::vector<RunRobustValue> robust_values(const std::vector<BestOfRun>& genomes,
                                          const std::vector<std::vector<double>>& fitness) {
  std::vector<RunRobustValue> out;
  for (std::size_t g = 0; g < genomes.size() && g < fitness.size(); ++g) {
    if (fitness[g].empty()) continue;
    double sum = 0.0;
    for (const double v : fitness[g])
      sum += v;
    out.push_back({genomes[g].approach, genomes[g].run, static_cast<int>(fitness[g].size()),
                   sum / static_cast<double>(fitness[g].size())});
  }
  return out;
}

std::string robustness_markdown(const std::vector<RobustnessRow>& rows, double threshold) {
  char buf[256];
  std::string s =
      "| Approach | Genomes | Trials | Mean fitness | Worst trial | Mean of each genome's worst | "
      "Trials > ";
  std::snprintf(buf, sizeof buf, "%g |\n|---|---:|---:|---:|---:|---:|---:|\n", threshold);
  s += buf;
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %d | %d | %.1f | %.1f | %.1f | %.1f%% |\n",
                  r.approach.c_str(), r.genomes, r.trials, r.mean, r.min, r.mean_of_worst,
                  100.0 * r.share_above);
    s += buf;
  }
  return s;
}

std::string robustness_csv(const std::vector<RobustnessRow>& rows) {
  std::string s = "approach,genomes,trials,mean,min,mean_of_worst,share_above\n";
  char buf[256];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%s,%d,%d,%.17g,%.17g,%.17g,%.17g\n", r.approach.c_str(),
                  r.genomes, r.trials, r.mean, r.min, r.mean_of_worst, r.share_above);
    s += buf;
  }
  return s;
}

}  // namespace snakebot::report
