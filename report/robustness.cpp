#include "report/robustness.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

#include "common/base/errors.hpp"
#include "common/base/random.hpp"
#include "report/served_evaluator.hpp"

namespace snakebot::report {

std::string_view name(BoxArrangement a) {
  switch (a) {
    case BoxArrangement::SidesSwapped:
      return "sides swapped";
    case BoxArrangement::Shifted:
      return "shifted";
    default:
      return "as evolved";
  }
}

BoxArrangement arrangement_of(int index, int trials, int rearranged) {
  const int first = trials - rearranged;
  if (index < first) return BoxArrangement::AsEvolved;
  return (index - first) % 2 == 0 ? BoxArrangement::SidesSwapped : BoxArrangement::Shifted;
}

int default_rearranged(int trials) {
  return trials / 2;
}

std::vector<UnseenTrial> unseen_trials(std::uint64_t report_seed, int n, int rearranged) {
  if (rearranged < 0 || rearranged > n)
    throw InputError("robustness: " + std::to_string(rearranged) +
                     " rearranged trials asked for, of " + std::to_string(n) +
                     " unseen trials (0 to " + std::to_string(std::max(n, 0)) + ")");
  std::vector<UnseenTrial> trials;
  for (int i = 0; i < n; ++i) {
    const auto index = static_cast<std::uint64_t>(i);
    trials.push_back({i, derive_seed(report_seed, 3, 0, index, StreamPurpose::MapSeed),
                      derive_seed(report_seed, 3, 0, index, StreamPurpose::TrialSeeds),
                      arrangement_of(i, n, rearranged)});
  }
  return trials;
}

SimDef arranged_sim_def(const SimDef& def, BoxArrangement a) {
  SimDef out = def;
  SceneDef& s = out.scene;
  if (a == BoxArrangement::SidesSwapped) {
    // Group 1 stands on the left wall and group 2 on the right (worker/scene.cpp): exchanging
    // their spans puts the first group met on the right wall and the second on the left.
    std::swap(s.group1_start_way, s.group2_start_way);
    std::swap(s.group1_end_way, s.group2_end_way);
  } else if (a == BoxArrangement::Shifted) {
    const double shift =
        std::min({s.group1_end_way - s.group1_start_way, s.group1_start_way, s.group2_start_way});
    s.group1_start_way -= shift;
    s.group1_end_way -= shift;
    s.group2_start_way -= shift;
    s.group2_end_way -= shift;
  }
  return out;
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
  // Every genome's settings in each arrangement, made before the jobs point at them.
  constexpr std::size_t kArrangements = 3;
  std::vector<std::array<SimDef, kArrangements>> arranged(genomes.size());
  for (std::size_t g = 0; g < genomes.size(); ++g)
    for (std::size_t a = 0; a < kArrangements; ++a)
      arranged[g][a] = arranged_sim_def(*defs[g], static_cast<BoxArrangement>(a));
  std::vector<TrialJob> jobs;
  for (const RobustnessJob& j : robustness_jobs(genomes.size(), trials)) {
    // As evolved, the run's own settings: the served evaluator sends those to the workers.
    const SimDef* def = j.trial.arrangement == BoxArrangement::AsEvolved
                            ? defs[j.genome]
                            : &arranged[j.genome][static_cast<std::size_t>(j.trial.arrangement)];
    jobs.push_back(TrialJob{&genomes[j.genome].genome, unseen_corridor_trial(j.trial), def});
  }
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

namespace {

// A mean being summed: its total and count.
struct Sum {
  double total = 0.0;
  int n = 0;
  void add(double v) {
    total += v;
    ++n;
  }
  double mean() const { return n > 0 ? total / n : 0.0; }
};

// The sums of one approach's row, per arrangement.
struct RowSums {
  Sum all, above, as_evolved, rearranged, sides_swapped, shifted;
};

}  // namespace

std::vector<RobustnessRow> robustness_table(const std::vector<BestOfRun>& genomes,
                                            const std::vector<UnseenTrial>& trials,
                                            const std::vector<std::vector<double>>& fitness,
                                            double threshold) {
  std::vector<RobustnessRow> rows;
  std::map<std::string, std::size_t> where;
  std::vector<RowSums> sums;
  for (std::size_t g = 0; g < genomes.size() && g < fitness.size(); ++g) {
    const auto& f = fitness[g];
    if (f.empty()) continue;
    auto [it, fresh] = where.try_emplace(genomes[g].approach, rows.size());
    if (fresh) {
      RobustnessRow r;
      r.approach = genomes[g].approach;
      r.min = std::numeric_limits<double>::infinity();
      rows.push_back(r);
      sums.emplace_back();
    }
    const std::size_t i = it->second;
    RobustnessRow& r = rows[i];
    RowSums& sum = sums[i];
    ++r.genomes;
    double worst = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < f.size(); ++t) {
      const double v = f[t];
      ++r.trials;
      sum.all.add(v);
      if (v > threshold) sum.above.total += 1.0;
      worst = std::min(worst, v);
      const BoxArrangement a =
          t < trials.size() ? trials[t].arrangement : BoxArrangement::AsEvolved;
      if (a == BoxArrangement::AsEvolved) {
        sum.as_evolved.add(v);
      } else {
        sum.rearranged.add(v);
        (a == BoxArrangement::SidesSwapped ? sum.sides_swapped : sum.shifted).add(v);
      }
    }
    r.min = std::min(r.min, worst);
    r.mean_of_worst += worst;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    RobustnessRow& r = rows[i];
    const RowSums& sum = sums[i];
    r.mean = sum.all.mean();
    r.share_above = sum.above.total / r.trials;
    r.mean_of_worst /= r.genomes;
    r.trials_as_evolved = sum.as_evolved.n;
    r.mean_as_evolved = sum.as_evolved.mean();
    r.trials_rearranged = sum.rearranged.n;
    r.mean_rearranged = sum.rearranged.mean();
    r.trials_sides_swapped = sum.sides_swapped.n;
    r.mean_sides_swapped = sum.sides_swapped.mean();
    r.trials_shifted = sum.shifted.n;
    r.mean_shifted = sum.shifted.mean();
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

namespace {

// A mean of report.md's table, "–" without trials.
std::string markdown_mean(int trials, double mean) {
  if (trials == 0) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", mean);
  return buf;
}

// A mean of robustness.csv, empty without trials.
std::string csv_mean(int trials, double mean) {
  if (trials == 0) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", mean);
  return buf;
}

// "5", "5, 7, 9", "0–4": indices in order, runs of three or more as a range.
std::string index_list(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1)
      ++j;
    if (!s.empty()) s += ", ";
    if (j >= i + 2) {
      s += std::to_string(v[i]) + "–" + std::to_string(v[j]);
    } else {
      for (std::size_t k = i; k <= j; ++k) {
        if (k > i) s += ", ";
        s += std::to_string(v[k]);
      }
    }
    i = j + 1;
  }
  return s;
}

}  // namespace

std::string robustness_markdown(const std::vector<RobustnessRow>& rows, double threshold) {
  char buf[512];
  std::string s =
      "| Approach | Genomes | Trials | Mean fitness | Mean as evolved | Mean rearranged | Worst "
      "trial | Mean of each genome's worst | Trials > ";
  std::snprintf(buf, sizeof buf, "%g |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
                threshold);
  s += buf;
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %d | %d | %.1f | %s | %s | %.1f | %.1f | %.1f%% |\n",
                  r.approach.c_str(), r.genomes, r.trials, r.mean,
                  markdown_mean(r.trials_as_evolved, r.mean_as_evolved).c_str(),
                  markdown_mean(r.trials_rearranged, r.mean_rearranged).c_str(), r.min,
                  r.mean_of_worst, 100.0 * r.share_above);
    s += buf;
  }
  return s;
}

std::string robustness_csv(const std::vector<RobustnessRow>& rows) {
  std::string s =
      "approach,genomes,trials,mean,min,mean_of_worst,share_above,trials_as_evolved,"
      "mean_as_evolved,trials_rearranged,mean_rearranged,trials_sides_swapped,mean_sides_swapped,"
      "trials_shifted,mean_shifted\n";
  char buf[512];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%s,%d,%d,%.17g,%.17g,%.17g,%.17g,%d,%s,%d,%s,%d,%s,%d,%s\n",
                  r.approach.c_str(), r.genomes, r.trials, r.mean, r.min, r.mean_of_worst,
                  r.share_above, r.trials_as_evolved,
                  csv_mean(r.trials_as_evolved, r.mean_as_evolved).c_str(), r.trials_rearranged,
                  csv_mean(r.trials_rearranged, r.mean_rearranged).c_str(), r.trials_sides_swapped,
                  csv_mean(r.trials_sides_swapped, r.mean_sides_swapped).c_str(), r.trials_shifted,
                  csv_mean(r.trials_shifted, r.mean_shifted).c_str());
    s += buf;
  }
  return s;
}

std::string arrangements_text(const std::vector<UnseenTrial>& trials) {
  std::string s;
  for (const BoxArrangement a :
       {BoxArrangement::AsEvolved, BoxArrangement::SidesSwapped, BoxArrangement::Shifted}) {
    std::vector<int> at;
    for (const UnseenTrial& t : trials)
      if (t.arrangement == a) at.push_back(t.index);
    if (at.empty()) continue;
    if (!s.empty()) s += "; ";
    s += at.size() == 1 ? "map " : "maps ";
    s += index_list(at) + " " + std::string(name(a));
  }
  return s;
}

}  // namespace snakebot::report
