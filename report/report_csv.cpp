#include "report/report_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/gnuplot.hpp"

namespace snakebot::report {

std::string table2_csv(const std::vector<ApproachStatistics>& rows) {
  std::string s =
      "approach,total_runs,finished_runs,average,median,std,min,max,runs_above_threshold,"
      "percent_above_threshold,population,effort,effort_generation,effort_runs_needed,"
      "robust_runs,robust_trials,robust_average,robust_median,robust_std,design_runs,"
      "runs_at_120,best_on_smooth_terrain\n";
  char buf[512];
  for (const auto& r : rows) {
    const std::string effort =
        r.effort.effort ? fmt("%.0f", *r.effort.effort) : std::string(r.population ? "inf" : "");
    std::snprintf(buf, sizeof buf, "%s,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%s,%s,%s,%s,",
                  r.approach.c_str(), r.total_runs, r.finished_runs, r.best_of_run.mean,
                  r.best_of_run.median, r.best_of_run.std_dev, r.best_of_run.min, r.best_of_run.max,
                  r.successes, r.success_percent,
                  r.population ? std::to_string(*r.population).c_str() : "", effort.c_str(),
                  r.effort.effort ? std::to_string(r.effort.best_generation).c_str() : "",
                  r.effort.effort ? std::to_string(r.effort.runs_needed).c_str() : "");
    s += buf;
    // The robust cells stay empty where no run of the approach was re-run.
    if (r.robust.n > 0)
      std::snprintf(buf, sizeof buf, "%d,%d,%.17g,%.17g,%.17g,", r.robust.n, r.robust_trials,
                    r.robust.mean, r.robust.median, r.robust.std_dev);
    else
      std::snprintf(buf, sizeof buf, "0,0,,,,");
    s += buf;
    s += (r.design_runs ? std::to_string(*r.design_runs) : std::string()) + "," +
         std::to_string(r.at_exit) + "," +
         (r.best_terrain_unknown > 0 ? std::string() : std::to_string(r.best_on_smooth)) + "\n";
  }
  return s;
}

std::string pairwise_csv(const std::vector<PairTest>& tests) {
  std::string s =
      "metric,approach_a,approach_b,test,n_a,n_b,u_a,u_b,w_plus,w_minus,zero_differences,z,"
      "p_two_sided,method,ties,p_holm,a12,shift,shift_lower,shift_upper,shift_confidence,"
      "shift_achieved_confidence,shift_method\n";
  const auto number = [](double v) { return fmt("%.17g", v); };
  for (const auto& t : tests) {
    // The statistics of the test used; the other test's cells stay empty.
    std::string u_a, u_b, w_plus, w_minus, zeros, method;
    double z = 0.0;
    bool ties = false;
    if (const auto& u = t.mann_whitney) {
      u_a = number(u->u_x);
      u_b = number(u->u_y);
      z = u->z;
      ties = u->ties;
      method = u->method == MannWhitneyMethod::Exact ? "exact" : "normal";
    } else if (const auto& w = t.wilcoxon) {
      w_plus = number(w->w_plus);
      w_minus = number(w->w_minus);
      zeros = std::to_string(w->zero_differences);
      z = w->z;
      ties = w->ties;
      method = w->method == WilcoxonMethod::Exact                 ? "exact"
               : w->method == WilcoxonMethod::NormalApproximation ? "normal"
                                                                  : "no_difference";
    }
    const ShiftEstimate& h = t.shift;
    s += std::string(metric_name(t.metric)) + "," + t.a + "," + t.b + "," +
         std::string(test_name(t.test)) + "," + std::to_string(t.n_a) + "," +
         std::to_string(t.n_b) + "," + u_a + "," + u_b + "," + w_plus + "," + w_minus + "," +
         zeros + "," + number(z) + "," + number(t.p_value) + "," + method + "," +
         (ties ? "1" : "0") + "," + number(t.p_holm) + "," + number(t.a12) + "," +
         number(h.estimate) + "," + (h.interval ? number(h.interval->lower) : "") + "," +
         (h.interval ? number(h.interval->upper) : "") + "," + number(h.nominal_level) + "," +
         (h.interval ? number(h.interval->achieved_level) : "") + "," +
         (h.method == IntervalMethod::Exact ? "exact" : "normal") + "\n";
  }
  return s;
}

std::string effort_csv(const std::vector<ApproachStatistics>& rows) {
  std::string s = "approach,generation,cumulative_p,individuals\n";
  char buf[256];
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.effort.cumulative_p.size(); ++i) {
      const double ind = r.effort.individuals[i];
      std::snprintf(buf, sizeof buf, "%s,%zu,%.17g,%s\n", r.approach.c_str(), i,
                    r.effort.cumulative_p[i], std::isinf(ind) ? "inf" : fmt("%.0f", ind).c_str());
      s += buf;
    }
  return s;
}

std::string runs_csv(const ExperimentFolder& ex, const ReportOptions& o) {
  std::string s =
      "approach,run,status,included,best_fitness,success_generation,stage,generation,evaluations,"
      "simulations,wall_seconds,problem\n";
  char buf[1024];
  for (const auto& a : ex.arms)
    for (const auto& r : a.runs) {
      const auto g = success_generation(r, o.success_threshold);
      std::string problem = r.problem;
      std::replace(problem.begin(), problem.end(), ',', ';');
      std::replace(problem.begin(), problem.end(), '\n', ' ');
      // A run without a (readable) summary has empty cells where the summary's values go.
      std::string values = ",,,,,,";
      if (const auto& m = r.summary) {
        std::snprintf(buf, sizeof buf, "%.17g,%s,%u,%u,%llu,%llu,%.17g", m->best_fitness,
                      g ? std::to_string(*g).c_str() : "", stage_number(m->stage), m->generation,
                      static_cast<unsigned long long>(m->evaluations),
                      static_cast<unsigned long long>(m->simulations), m->wall_seconds);
        values = buf;
      }
      char index[16];
      std::snprintf(index, sizeof index, "%02d", r.index);
      s += a.name + "," + index + "," + std::string(r.status_label()) + "," +
           (r.finished() ? "1" : "0") + "," + values + "," + problem + "\n";
    }
  // The design's runs without a folder.
  for (const auto& [arm, run] : missing_runs(ex, o.design)) {
    char index[16];
    std::snprintf(index, sizeof index, "%02d", run);
    s += arm + "," + index + ",missing,0,,,,,,,,no run folder: not started yet\n";
  }
  return s;
}

std::string robustness_trials_csv(const std::vector<BestOfRun>& genomes,
                                  const std::vector<UnseenTrial>& trials,
                                  const std::vector<std::vector<double>>& fitness) {
  std::string csv = "approach,run,trial,arrangement,fitness\n";
  for (std::size_t g = 0; g < genomes.size() && g < fitness.size(); ++g)
    for (std::size_t t = 0; t < fitness[g].size(); ++t) {
      const BoxArrangement a =
          t < trials.size() ? trials[t].arrangement : BoxArrangement::AsEvolved;
      char row[160];
      std::snprintf(row, sizeof row, "%s,%02d,%zu,%s,%.17g\n", genomes[g].approach.c_str(),
                    genomes[g].run, t, std::string(name(a)).c_str(), fitness[g][t]);
      csv += row;
    }
  return csv;
}

}  // namespace snakebot::report
