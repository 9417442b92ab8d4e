#include "report/experiment_statistics.hpp"

#include <algorithm>

namespace snakebot::report {

namespace {

// The best-of-run fitness of the approach's finished runs, in run order.
std::vector<double> finished_best(const ArmRuns& a) {
  std::vector<double> v;
  for (const RunFolder& r : a.runs)
    if (r.finished()) v.push_back(r.summary->best_fitness);
  return v;
}

// The robust values of the approach's finished runs, in run order.
std::vector<double> finished_robust(const ArmRuns& a, const std::vector<RunRobustValue>& robust,
                                    int* trials = nullptr) {
  std::vector<double> v;
  for (const RunFolder& r : a.runs) {
    if (!r.finished()) continue;
    for (const RunRobustValue& x : robust)
      if (x.approach == a.name && x.run == r.index) {
        v.push_back(x.mean);
        if (trials) *trials = x.trials;
      }
  }
  return v;
}

}  // namespace

std::string_view metric_name(PairMetric m) {
  return m == PairMetric::Robust ? "robust" : "best_of_run";
}

int stage1_generations(const RunFolder& run) {
  return static_cast<int>(std::count_if(run.rows.begin(), run.rows.end(), [](const StatsRow& r) {
    return r.stage == Stage::Locomotion;
  }));
}

std::optional<int> success_generation(const RunFolder& run, double threshold) {
  const int offset = stage1_generations(run);
  for (const StatsRow& r : run.rows)
    if (r.stage == Stage::Sensing && r.best > threshold)
      return offset + static_cast<int>(r.generation);
  return std::nullopt;
}

ExperimentFolder against_design(const ExperimentFolder& ex,
                                const std::optional<DesignedRuns>& design) {
  if (!design) return ex;
  ExperimentFolder out;
  out.dir = ex.dir;
  for (const std::string& name : design->arms) {
    const auto found = std::find_if(ex.arms.begin(), ex.arms.end(),
                                    [&](const ArmRuns& a) { return a.name == name; });
    out.arms.push_back(found != ex.arms.end() ? *found : ArmRuns{name, {}});
  }
  for (const ArmRuns& a : ex.arms)
    if (std::find(design->arms.begin(), design->arms.end(), a.name) == design->arms.end())
      out.arms.push_back(a);
  return out;
}

namespace {

// M: the option, else the finished runs' config.toml (they must agree); else why it is unknown.
void set_population(ApproachStatistics& s, const ArmRuns& a, const ReportOptions& options) {
  if (options.population) {
    s.population = options.population;
    s.population_source = "--population";
    return;
  }
  for (const RunFolder& r : a.runs) {
    if (!r.finished() || !r.population) continue;
    if (s.population && *s.population != *r.population) {
      s.population.reset();
      s.population_source = "runs disagree on population_size; pass --population";
      break;
    }
    s.population = r.population;
    s.population_source = "config.toml";
  }
  if (!s.population && s.population_source.empty())
    s.population_source = "no population_size in config.toml; pass --population";
}

// Koza's effort over the approach's finished runs, from their success generations.
EffortResult effort_of(const ArmRuns& a, int population, const ReportOptions& options) {
  std::vector<std::optional<int>> success;
  int last = 0;
  for (const RunFolder& r : a.runs) {
    if (!r.finished()) continue;
    success.push_back(success_generation(r, options.success_threshold));
    last = std::max(last, static_cast<int>(r.rows.size()) - 1);
  }
  return computational_effort(success, last, population, options.effort_z);
}

}  // namespace

std::vector<ApproachStatistics> table2(const ExperimentFolder& ex, const ReportOptions& options,
                                       const std::vector<RunRobustValue>& robust) {
  std::vector<ApproachStatistics> out;
  for (const ArmRuns& a : ex.arms) {
    ApproachStatistics s;
    s.approach = a.name;
    s.total_runs = static_cast<int>(a.runs.size());
    if (options.design && std::find(options.design->arms.begin(), options.design->arms.end(),
                                    a.name) != options.design->arms.end())
      s.design_runs = options.design->runs_per_arm;
    const std::vector<double> best = finished_best(a);
    s.finished_runs = static_cast<int>(best.size());
    s.best_of_run = summarize(best);
    const std::vector<double> robust_means = finished_robust(a, robust, &s.robust_trials);
    s.robust = summarize(robust_means);
    s.successes = static_cast<int>(std::count_if(
        best.begin(), best.end(), [&](double f) { return f > options.success_threshold; }));
    s.success_percent = best.empty() ? 0.0 : 100.0 * s.successes / static_cast<double>(best.size());

    set_population(s, a, options);
    if (s.population && s.finished_runs > 0) s.effort = effort_of(a, *s.population, options);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<PairTest> pairwise_tests(const ExperimentFolder& ex,
                                     const std::vector<RunRobustValue>& robust) {
  std::vector<PairTest> out;
  for (const PairMetric metric : {PairMetric::BestOfRun, PairMetric::Robust})
    for (std::size_t i = 0; i < ex.arms.size(); ++i)
      for (std::size_t j = i + 1; j < ex.arms.size(); ++j) {
        const auto values = [&](const ArmRuns& r) {
          return metric == PairMetric::Robust ? finished_robust(r, robust) : finished_best(r);
        };
        const std::vector<double> a = values(ex.arms[i]);
        const std::vector<double> b = values(ex.arms[j]);
        if (a.empty() || b.empty()) continue;
        out.push_back({metric, ex.arms[i].name, ex.arms[j].name, static_cast<int>(a.size()),
                       static_cast<int>(b.size()), mann_whitney_u(a, b)});
      }
  return out;
}

std::vector<std::pair<std::string, int>> missing_runs(const ExperimentFolder& ex,
                                                      const std::optional<DesignedRuns>& design) {
  std::vector<std::pair<std::string, int>> out;
  if (!design) return out;
  for (const std::string& arm : design->arms) {
    const auto a = std::find_if(ex.arms.begin(), ex.arms.end(),
                                [&](const ArmRuns& x) { return x.name == arm; });
    for (int run = 0; run < design->runs_per_arm; ++run) {
      const bool found =
          a != ex.arms.end() && std::any_of(a->runs.begin(), a->runs.end(),
                                            [&](const RunFolder& r) { return r.index == run; });
      if (!found) out.emplace_back(arm, run);
    }
  }
  return out;
}

}  // namespace snakebot::report
