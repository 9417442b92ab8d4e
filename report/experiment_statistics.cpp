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

// The metric's value of each finished run that has one, with its run index, in run order.
std::vector<std::pair<int, double>> indexed_values(const ArmRuns& a, PairMetric metric,
                                                   const std::vector<RunRobustValue>& robust) {
  std::vector<std::pair<int, double>> v;
  for (const RunFolder& r : a.runs) {
    if (!r.finished()) continue;
    if (metric == PairMetric::BestOfRun) {
      v.emplace_back(r.index, r.summary->best_fitness);
      continue;
    }
    for (const RunRobustValue& x : robust)
      if (x.approach == a.name && x.run == r.index) v.emplace_back(r.index, x.mean);
  }
  return v;
}

// Whether the arm is in the design's shared_stage1: its run i starts from stage-1 run i.
bool in_shared_stage1(const std::optional<DesignedRuns>& design, const std::string& arm) {
  return design && std::find(design->shared_stage1.begin(), design->shared_stage1.end(), arm) !=
                       design->shared_stage1.end();
}

// Whether both arms are in the design's shared_stage1.
bool shares_stage1(const std::optional<DesignedRuns>& design, const std::string& a,
                   const std::string& b) {
  return in_shared_stage1(design, a) && in_shared_stage1(design, b);
}

// The robust values of the shared stage-1 runs' seeds, with their run index.
std::vector<std::pair<int, double>> seed_values(const ExperimentFolder& ex,
                                                const std::vector<RunRobustValue>& robust) {
  std::vector<std::pair<int, double>> v;
  for (const RunFolder& r : ex.stage1) {
    if (!r.finished()) continue;
    for (const RunRobustValue& x : robust)
      if (x.approach == kSharedStage1Folder && x.run == r.index) v.emplace_back(r.index, x.mean);
  }
  return v;
}

// Holm over the tests from `family_start` on: one metric's family of comparisons.
void holm_over_family(std::vector<PairTest>& tests, std::size_t family_start) {
  std::vector<double> p;
  for (std::size_t k = family_start; k < tests.size(); ++k)
    p.push_back(tests[k].p_value);
  const std::vector<double> adjusted = holm_adjust(p);
  for (std::size_t k = family_start; k < tests.size(); ++k)
    tests[k].p_holm = adjusted[k - family_start];
}

// The test of one pair on one metric, or nothing if a side has no value (paired: no common run).
std::optional<PairTest> pair_test(PairMetric metric, const std::string& a_name,
                                  const std::vector<std::pair<int, double>>& a_values,
                                  const std::string& b_name,
                                  const std::vector<std::pair<int, double>>& b_values,
                                  PairTestKind kind) {
  PairTest t;
  t.metric = metric;
  t.a = a_name;
  t.b = b_name;
  t.test = kind;
  std::vector<double> a, b;
  if (kind == PairTestKind::WilcoxonSignedRank) {
    // Run i against run i: only the runs with the value in both arms.
    for (const auto& [index, value] : a_values)
      for (const auto& [other, other_value] : b_values)
        if (other == index) {
          a.push_back(value);
          b.push_back(other_value);
        }
  } else {
    for (const auto& v : a_values)
      a.push_back(v.second);
    for (const auto& v : b_values)
      b.push_back(v.second);
  }
  if (a.empty() || b.empty()) return std::nullopt;
  t.n_a = static_cast<int>(a.size());
  t.n_b = static_cast<int>(b.size());
  if (kind == PairTestKind::WilcoxonSignedRank) {
    t.wilcoxon = wilcoxon_signed_rank(a, b);
    t.p_value = t.wilcoxon->p_value;
    t.shift = hodges_lehmann_paired(a, b, kShiftConfidence);
  } else {
    t.mann_whitney = mann_whitney_u(a, b);
    t.p_value = t.mann_whitney->p_value;
    t.shift = hodges_lehmann_two_sample(a, b, kShiftConfidence);
  }
  t.a12 = vargha_delaney_a12(a, b);
  return t;
}

}  // namespace

std::string_view metric_name(PairMetric m) {
  switch (m) {
    case PairMetric::BestOfRun:
      return "best_of_run";
    case PairMetric::Robust:
      return "robust";
    case PairMetric::RobustAgainstSeed:
      return "robust_vs_seed";
  }
  return "best_of_run";
}

std::string_view test_name(PairTestKind k) {
  return k == PairTestKind::WilcoxonSignedRank ? "wilcoxon_signed_rank" : "mann_whitney";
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
  // Everything but the arms as found (the shared stage-1 runs included).
  ExperimentFolder out = ex;
  out.arms.clear();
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
    s.at_exit = static_cast<int>(
        std::count_if(best.begin(), best.end(), [](double f) { return f >= kExitFitness; }));
    for (const RunFolder& r : a.runs) {
      if (!r.finished()) continue;
      if (!r.summary->best_trials)
        ++s.best_terrain_unknown;
      else if (r.summary->best_trials->scene.terrain == Terrain::Smooth)
        ++s.best_on_smooth;
    }

    set_population(s, a, options);
    if (s.population && s.finished_runs > 0) s.effort = effort_of(a, *s.population, options);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<PairTest> pairwise_tests(const ExperimentFolder& ex,
                                     const std::vector<RunRobustValue>& robust,
                                     const std::optional<DesignedRuns>& design) {
  std::vector<PairTest> out;
  for (const PairMetric metric : {PairMetric::BestOfRun, PairMetric::Robust}) {
    const std::size_t family_start = out.size();
    for (std::size_t i = 0; i < ex.arms.size(); ++i)
      for (std::size_t j = i + 1; j < ex.arms.size(); ++j) {
        const ArmRuns& a = ex.arms[i];
        const ArmRuns& b = ex.arms[j];
        const PairTestKind kind = shares_stage1(design, a.name, b.name)
                                      ? PairTestKind::WilcoxonSignedRank
                                      : PairTestKind::MannWhitney;
        if (auto t = pair_test(metric, a.name, indexed_values(a, metric, robust), b.name,
                               indexed_values(b, metric, robust), kind))
          out.push_back(std::move(*t));
      }
    holm_over_family(out, family_start);
  }
  // Each paired arm against the seeds it started from, run r against stage-1 run r.
  const std::vector<std::pair<int, double>> seeds = seed_values(ex, robust);
  const std::size_t family_start = out.size();
  for (const ArmRuns& a : ex.arms) {
    if (seeds.empty() || !in_shared_stage1(design, a.name)) continue;
    if (auto t = pair_test(PairMetric::RobustAgainstSeed, a.name,
                           indexed_values(a, PairMetric::Robust, robust), kSharedStage1Folder,
                           seeds, PairTestKind::WilcoxonSignedRank))
      out.push_back(std::move(*t));
  }
  holm_over_family(out, family_start);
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
