#include "report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "common/best_files.hpp"
#include "common/errors.hpp"
#include "common/experiment_folder.hpp"
#include "common/infix.hpp"
#include "common/run_folder.hpp"
#include "common/stats_csv.hpp"
#include "report/eq1.hpp"
#include "report/figure6.hpp"
#include "report/gnuplot.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// "Vector: [fig5.pdf](fig5.pdf)."
std::string vector_link(const FigureResult& f) {
  const std::string name = f.vector.filename().string();
  return "Vector: [" + name + "](" + name + ").";
}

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

std::string effort_text(const ApproachStatistics& s) {
  if (!s.population) return "n/a (" + s.population_source + ")";
  if (!s.effort.effort) return "∞ (no success)";
  return fmt("%.0f", *s.effort.effort) + " (i = " + std::to_string(s.effort.best_generation) +
         ", R = " + std::to_string(s.effort.runs_needed) + ")";
}

const char* method_name(MannWhitneyMethod m) {
  return m == MannWhitneyMethod::Exact ? "exact" : "normal approx.";
}

// The paper's Table 2, for comparison.
struct PaperColumn {
  const char* approach;
  const char* average;
  const char* median;
  const char* std_dev;
  const char* above;
};
constexpr PaperColumn kPaper[] = {{"canonical", "43", "37", "23.5", "1 (2.6%)"},
                                  {"seeding", "69.3", "67", "27.2", "3 (7.9%)"},
                                  {"gt", "91.2", "91", "19.4", "8 (21%)"}};

const PaperColumn* paper_column(const std::string& approach) {
  for (const auto& c : kPaper)
    if (approach == c.approach) return &c;
  return nullptr;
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

    // M: the option, else the finished runs' config.toml (they must agree).
    if (options.population) {
      s.population = options.population;
      s.population_source = "--population";
    } else {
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

    if (s.population && s.finished_runs > 0) {
      std::vector<std::optional<int>> success;
      int last = 0;
      for (const RunFolder& r : a.runs) {
        if (!r.finished()) continue;
        success.push_back(success_generation(r, options.success_threshold));
        last = std::max(last, static_cast<int>(r.rows.size()) - 1);
      }
      s.effort = computational_effort(success, last, *s.population, options.effort_z);
    }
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

std::string table2_markdown(const std::vector<ApproachStatistics>& rows, const ReportOptions& o) {
  std::string head = "| Statistic |";
  std::string rule = "|---|";
  for (const auto& r : rows) {
    head += " " + r.approach + " |";
    rule += "---:|";
  }
  auto line = [&](const std::string& label, auto cell) {
    std::string s = "| ";
    s += label;
    s += " |";
    for (const auto& r : rows) {
      s += ' ';
      s += cell(r);
      s += " |";
    }
    s += '\n';
    return s;
  };
  auto if_any = [](const ApproachStatistics& r, const std::string& text) {
    return r.finished_runs == 0 ? std::string("—") : text;
  };
  const std::string threshold = fmt("%g", o.success_threshold);
  std::string s = head + "\n" + rule + "\n";
  bool designed = false;
  for (const auto& r : rows)
    designed = designed || r.design_runs.has_value();
  // Against the design when there is one (an arm outside it: against its run folders).
  s += line(designed ? "Finished runs (of the design's)" : "Finished runs (of run folders)",
            [&](const ApproachStatistics& r) {
              return std::to_string(r.finished_runs) + " (of " +
                     std::to_string(r.design_runs.value_or(r.total_runs)) +
                     (r.design_runs || !designed ? "" : " run folders") + ")";
            });
  s += line("Average fitness", [&](const ApproachStatistics& r) {
    return if_any(r, fmt("%.1f", r.best_of_run.mean));
  });
  s += line("Median fitness", [&](const ApproachStatistics& r) {
    return if_any(r, fmt("%.1f", r.best_of_run.median));
  });
  s += line("Std. dev. of fitness", [&](const ApproachStatistics& r) {
    return if_any(r, fmt("%.1f", r.best_of_run.std_dev));
  });
  s += line("Runs with fitness > " + threshold, [&](const ApproachStatistics& r) {
    return if_any(r, std::to_string(r.successes) + " (" + fmt("%.1f", r.success_percent) + "%)");
  });
  s += line("Computational effort E (z = " + fmt("%g", 100.0 * o.effort_z) + "%)",
            [&](const ApproachStatistics& r) { return if_any(r, effort_text(r)); });
  s += line("Population M", [](const ApproachStatistics& r) {
    return r.population ? std::to_string(*r.population) : std::string("?");
  });
  bool robust = false;
  for (const auto& r : rows)
    robust = robust || r.robust.n > 0;
  if (robust) {
    auto if_robust = [](const ApproachStatistics& r, const std::string& text) {
      return r.robust.n == 0 ? std::string("—") : text;
    };
    s += line("Robust value: runs re-run (K unseen trials each)", [&](const ApproachStatistics& r) {
      return if_robust(
          r, std::to_string(r.robust.n) + " (K = " + std::to_string(r.robust_trials) + ")");
    });
    s += line("Robust value: average ± std. dev.", [&](const ApproachStatistics& r) {
      return if_robust(r, fmt("%.1f", r.robust.mean) + " ± " + fmt("%.1f", r.robust.std_dev));
    });
    s += line("Robust value: median", [&](const ApproachStatistics& r) {
      return if_robust(r, fmt("%.1f", r.robust.median));
    });
  }
  bool paper = false;
  for (const auto& r : rows)
    paper = paper || paper_column(r.approach) != nullptr;
  if (paper) {
    auto paper_cell = [](const ApproachStatistics& r, auto field) {
      const PaperColumn* c = paper_column(r.approach);
      return c ? std::string(field(*c)) : std::string("—");
    };
    s += line("*Paper: average*", [&](const auto& r) {
      return paper_cell(r, [](const PaperColumn& c) { return c.average; });
    });
    s += line("*Paper: median*", [&](const auto& r) {
      return paper_cell(r, [](const PaperColumn& c) { return c.median; });
    });
    s += line("*Paper: std. dev.*", [&](const auto& r) {
      return paper_cell(r, [](const PaperColumn& c) { return c.std_dev; });
    });
    s += line("*Paper: runs > 100*", [&](const auto& r) {
      return paper_cell(r, [](const PaperColumn& c) { return c.above; });
    });
  }
  return s;
}

std::string table2_csv(const std::vector<ApproachStatistics>& rows) {
  std::string s =
      "approach,total_runs,finished_runs,average,median,std,min,max,runs_above_threshold,"
      "percent_above_threshold,population,effort,effort_generation,effort_runs_needed,"
      "robust_runs,robust_trials,robust_average,robust_median,robust_std,design_runs\n";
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
    s += (r.design_runs ? std::to_string(*r.design_runs) : std::string()) + "\n";
  }
  return s;
}

std::string pairwise_markdown(const std::vector<PairTest>& tests) {
  if (tests.empty()) return "No pair of approaches with finished runs.\n";
  std::string s;
  char buf[512];
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const PairTest& t = tests[i];
    // One table per metric, best-of-run first.
    if (i == 0 || tests[i - 1].metric != t.metric) {
      s += std::string(i == 0 ? "" : "\n") +
           (t.metric == PairMetric::Robust
                ? "On the robust value (each run's mean over its K unseen trials):\n\n"
                : "On best-of-run fitness (the paper's metric):\n\n");
      s += "| A | B | n A | n B | U A | U B | z | p (two-sided) | method |\n"
           "|---|---|---:|---:|---:|---:|---:|---:|---|\n";
    }
    std::snprintf(buf, sizeof buf, "| %s | %s | %d | %d | %.1f | %.1f | %s | %.4g | %s%s |\n",
                  t.a.c_str(), t.b.c_str(), t.n_a, t.n_b, t.test.u_x, t.test.u_y,
                  t.test.method == MannWhitneyMethod::Exact ? "—" : fmt("%.3f", t.test.z).c_str(),
                  t.test.p_value, method_name(t.test.method), t.test.ties ? ", ties" : "");
    s += buf;
  }
  return s;
}

std::string pairwise_csv(const std::vector<PairTest>& tests) {
  std::string s = "metric,approach_a,approach_b,n_a,n_b,u_a,u_b,z,p_two_sided,method,ties\n";
  char buf[512];
  for (const auto& t : tests) {
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%d,%d,%.17g,%.17g,%.17g,%.17g,%s,%d\n",
                  std::string(metric_name(t.metric)).c_str(), t.a.c_str(), t.b.c_str(), t.n_a,
                  t.n_b, t.test.u_x, t.test.u_y, t.test.z, t.test.p_value,
                  t.test.method == MannWhitneyMethod::Exact ? "exact" : "normal",
                  t.test.ties ? 1 : 0);
    s += buf;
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

namespace {

// The Eq. 1 parts of a genome's trees, e.g. "horizontal: 0.45 · sin(ID + time + 1.5), a term of
// the output", and whether any of them is such a term.
struct Eq1Parts {
  std::string text;  // "" if no tree has one
  bool as_term = false;
};

Eq1Parts eq1_parts(const Genome& g) {
  Eq1Parts out;
  for (const auto& [name, tree] :
       {std::pair("horizontal", &g.horizontal), std::pair("vertical", &g.vertical)}) {
    // The raw tree, or else its simplified form (constants folded, identities removed).
    auto m = find_eq1(*tree);
    if (!m || m->placement == Eq1Placement::Nested)
      if (auto simplified = find_eq1(simplify(*tree));
          simplified && (!m || simplified->placement == Eq1Placement::Term))
        m = simplified;
    if (!m) continue;
    const bool term = m->placement == Eq1Placement::Term;
    out.as_term = out.as_term || term;
    out.text += (out.text.empty() ? "" : "; ") + std::string(name) + ": " + fmt("%.4g", m->c1) +
                " · sin(ID + time + " + fmt("%.4g", m->c2) + ")" +
                (term ? ", a term of the output" : ", nested in another function");
  }
  return out;
}

}  // namespace

std::string best_genomes_markdown(const ExperimentFolder& ex, const std::vector<BestOfRun>& genomes,
                                  const ReportOptions& options) {
  std::string md;
  for (const ArmRuns& a : ex.arms) {
    const RunFolder* best = nullptr;
    for (const RunFolder& r : a.runs)
      if (r.finished() && (!best || r.summary->best_fitness > best->summary->best_fitness))
        best = &r;
    md += "### " + a.name + "\n\n";
    if (!best) {
      md += "No finished run.\n\n";
      continue;
    }
    md += "Best finished run: " + run_folder_name(best->index) + ", fitness " +
          fmt("%.1f", best->summary->best_fitness) + " (`" +
          (best->dir / kBestGenomeFile).string() + "`).\n\n";
    std::string infix = read_best_text(best->dir).value_or("");
    if (infix.empty()) {
      // No best.txt: print the supplied genome, simplified, if there is one.
      for (const BestOfRun& g : genomes)
        if (g.approach == a.name && g.run == best->index)
          infix = "horizontal: " + to_infix(simplify(g.genome.horizontal)) +
                  "\nvertical: " + to_infix(simplify(g.genome.vertical)) + "\n";
    }
    if (infix.empty()) infix = "(no best.txt)\n";
    if (!infix.empty() && infix.back() != '\n') infix += '\n';
    md += "```\n" + infix + "```\n\n";
    // The Eq. 1 check needs the genomes themselves.
    int checked = 0, with_eq1 = 0, as_term = 0, successful = 0, successful_with_eq1 = 0;
    Eq1Parts best_eq1;
    bool best_checked = false;
    for (const BestOfRun& g : genomes) {
      if (g.approach != a.name) continue;
      const RunFolder* run = nullptr;
      for (const RunFolder& r : a.runs)
        if (r.index == g.run && r.finished()) run = &r;
      if (!run) continue;
      const Eq1Parts eq1 = eq1_parts(g.genome);
      ++checked;
      with_eq1 += eq1.text.empty() ? 0 : 1;
      as_term += eq1.as_term ? 1 : 0;
      if (run->summary->best_fitness > options.success_threshold) {
        ++successful;
        successful_with_eq1 += eq1.text.empty() ? 0 : 1;
      }
      if (run == best) {
        best_checked = true;
        best_eq1 = eq1;
      }
    }
    if (checked == 0) {
      md += "Eq. 1 form: not checked (no genome read).\n\n";
      continue;
    }
    if (best_checked && best_eq1.text.empty())
      md += "This genome has no part of the Eq. 1 form C1 · sin(ID + time + C2).\n\n";
    else if (best_checked)
      md += "This genome has a part of the Eq. 1 form: " + best_eq1.text + ".\n\n";
    md += "Genomes with an Eq. 1 part: " + std::to_string(with_eq1) + " of " +
          std::to_string(checked) + " finished runs (" + std::to_string(as_term) +
          " as a term of the output); " + std::to_string(successful_with_eq1) + " of " +
          std::to_string(successful) + " successful (fitness > " +
          fmt("%g", options.success_threshold) + ") runs.\n\n";
  }
  return md;
}

namespace {

// Why a run is not in the statistics, for the reader.
std::string why_unfinished(const RunFolder& r) {
  if (!r.summary) return r.problem.empty() ? "started, no generation recorded yet" : r.problem;
  switch (r.summary->status) {
    case RunStatus::Running:
      return "running (or ended without a signal: `snakebot experiment` resumes it)";
    case RunStatus::Stopped:
      return "stopped by a signal: `snakebot experiment` resumes it";
    case RunStatus::Finished:
      return r.problem;  // finished, but a file could not be read
  }
  return r.problem;
}

// "run-04 … run-24" for consecutive runs, else their names.
std::string run_ranges(const std::vector<int>& runs) {
  std::string s;
  for (std::size_t i = 0; i < runs.size();) {
    std::size_t j = i;
    while (j + 1 < runs.size() && runs[j + 1] == runs[j] + 1)
      ++j;
    s += (s.empty() ? "" : ", ") + run_folder_name(runs[i]);
    if (j > i) s += (j == i + 1 ? ", " : " … ") + run_folder_name(runs[j]);
    i = j + 1;
  }
  return s;
}

}  // namespace

std::string partial_experiment_markdown(const ExperimentFolder& ex,
                                        const std::optional<DesignedRuns>& design,
                                        const std::vector<std::pair<std::string, int>>& missing) {
  int finished = 0, folders = 0;
  for (const auto& a : ex.arms)
    for (const auto& r : a.runs) {
      ++folders;
      finished += r.finished() ? 1 : 0;
    }
  const int total = design ? design->runs_per_arm * static_cast<int>(design->arms.size()) : folders;
  const bool complete = finished == folders && missing.empty();
  const auto count = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  const std::string designed =
      design ? "the design's " + count(design->arms.size(), "arm") + " × " +
                   count(static_cast<std::size_t>(design->runs_per_arm), "run") + ", `" +
                   design->source + "`"
             : std::string();
  std::string md;
  if (complete) {
    md += "All " + std::to_string(finished) + " runs finished" +
          (design ? " (" + designed + ")" : std::string()) + ".\n\n";
    return md;
  }
  md += "**Partial experiment: " + std::to_string(finished) + " of " + std::to_string(total) +
        " runs finished** (";
  md += design ? designed : "the run folders found; no experiment.toml gives the design";
  md +=
      "). The statistics cover finished runs only (summary.json status \"finished\"); the "
      "others are listed below and drawn dashed in Figure 5, outside the means.\n\n";
  // Per arm: how many runs are where.
  md += "| Arm | Runs | Finished | Running | Stopped | Other | No run folder |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& a : ex.arms) {
    int f = 0, running = 0, stopped = 0, other = 0;
    for (const auto& r : a.runs) {
      if (r.finished())
        ++f;
      else if (r.summary && r.summary->status == RunStatus::Running)
        ++running;
      else if (r.summary && r.summary->status == RunStatus::Stopped)
        ++stopped;
      else
        ++other;
    }
    const int absent = static_cast<int>(std::count_if(
        missing.begin(), missing.end(), [&](const auto& m) { return m.first == a.name; }));
    const bool in_design =
        design && std::find(design->arms.begin(), design->arms.end(), a.name) != design->arms.end();
    md += "| " + a.name + (design && !in_design ? " (not in the design)" : "") + " | " +
          std::to_string(in_design ? design->runs_per_arm : static_cast<int>(a.runs.size())) +
          " | " + std::to_string(f) + " | " + std::to_string(running) + " | " +
          std::to_string(stopped) + " | " + std::to_string(other) + " | " + std::to_string(absent) +
          " |\n";
  }
  md += "\n";
  bool any_unfinished = false;
  for (const auto& a : ex.arms)
    for (const auto& r : a.runs)
      any_unfinished = any_unfinished || !r.finished();
  if (any_unfinished) {
    md +=
        "Run folders not in the statistics:\n\n"
        "| Approach | Run | Status | Best so far | Stage | Generation | Why |\n"
        "|---|---|---|---:|---:|---:|---|\n";
    for (const auto& a : ex.arms)
      for (const auto& r : a.runs) {
        if (r.finished()) continue;
        const auto& m = r.summary;
        md += "| " + a.name + " | " + run_folder_name(r.index) + " | " +
              std::string(r.status_label()) + " | " +
              (m ? fmt("%.1f", m->best_fitness) : std::string("—")) + " | " +
              (m ? std::to_string(stage_number(m->stage)) : std::string("—")) + " | " +
              (m ? std::to_string(m->generation) : std::string("—")) + " | " + why_unfinished(r) +
              " |\n";
      }
    md += "\n";
  }
  if (!missing.empty()) {
    md +=
        "Runs of the design without a run folder (not started yet; `snakebot experiment` runs "
        "them):\n\n";
    for (const auto& a : ex.arms) {
      std::vector<int> runs;
      for (const auto& [arm, run] : missing)
        if (arm == a.name) runs.push_back(run);
      if (runs.empty()) continue;
      md += "- " + a.name + ": " +
            (a.runs.empty() ? "all " + std::to_string(runs.size()) + " runs (no run folder at all)"
                            : std::to_string(runs.size()) + " run" + (runs.size() == 1 ? "" : "s") +
                                  ": " + run_ranges(runs)) +
            "\n";
    }
    md += "\n";
  }
  return md;
}

ReportResult write_report(const ExperimentFolder& found, const fs::path& out_dir,
                          const ReportOptions& options, const ReportExtras& extras) {
  fs::create_directories(out_dir);
  ReportResult result;
  result.markdown = out_dir / "report.md";
  // Every arm of the design has its column, with or without run folders.
  const ExperimentFolder ex = against_design(found, options.design);

  const std::vector<RunRobustValue> robust =
      robust_values(extras.robustness_genomes, extras.robustness_fitness);
  const std::vector<ApproachStatistics> stats = table2(ex, options, robust);
  const std::vector<PairTest> tests = pairwise_tests(ex, robust);
  for (const auto& a : ex.arms)
    for (const auto& r : a.runs)
      (r.finished() ? result.finished_runs : result.unfinished_runs)++;
  const std::vector<std::pair<std::string, int>> missing = missing_runs(ex, options.design);
  result.missing_runs = static_cast<int>(missing.size());
  result.unfinished_runs += result.missing_runs;
  if (options.design)
    result.design_runs =
        options.design->runs_per_arm * static_cast<int>(options.design->arms.size());

  write_text_file(out_dir / "table2.csv", table2_csv(stats));
  write_text_file(out_dir / "mann_whitney.csv", pairwise_csv(tests));
  write_text_file(out_dir / "effort.csv", effort_csv(stats));
  write_text_file(out_dir / "runs.csv", runs_csv(ex, options));
  result.figure5 =
      write_figure5(ex, out_dir, options.rendering, options.success_threshold, options.figure5_x);

  const std::string threshold = fmt("%g", options.success_threshold);
  std::string md = "# Experiment report\n\n";
  md += "Experiment folder: `" + ex.dir.string() + "`. Written by `snakebot report`.\n\n";
  md += partial_experiment_markdown(ex, options.design, missing);

  md += "## Table 2: best-of-run fitness\n\n";
  md += table2_markdown(stats, options);
  md +=
      "\nCSV: [table2.csv](table2.csv), every run: [runs.csv](runs.csv), the effort curves "
      "P(M, i) and I(M, i, z): [effort.csv](effort.csv).\n\n";
  md +=
      "Best-of-run fitness is summary.json's `best_fitness` of each finished run. Std. dev. is "
      "the sample standard deviation (divisor n − 1). A run counts as successful when its "
      "best-of-run fitness exceeds " +
      threshold + ".\n\n";
  if (!robust.empty())
    md +=
        "Robust value: under chaotic physics a best-of-run fitness is partly luck (one lucky "
        "trial seed can keep a genome on top), so each finished run's best genome is also re-run "
        "on K unseen trials and its mean fitness over them is the run's robust value; the rows "
        "give its average ± sample std. dev. and median over the runs. " +
        extras.robustness_note +
        " Per approach and trial: section \"Robustness on unseen "
        "maps\".\n\n";
  else
    md +=
        "No robust value in this report (`snakebot report --robustness K`, K ≥ 10, re-runs every "
        "best genome on K unseen trials).\n\n";
  md +=
      "Computational effort (Koza 1992): a run's success generation i is the first corridor-stage "
      "generation whose best fitness exceeds " +
      threshold +
      ", counted over both stages (stage-1 generations of that run + the stage-2 generation, both "
      "from 0), so the two-stage approaches pay for their stage 1. P(M, i) is the share of "
      "finished runs that succeeded by generation i, I(M, i, z) = M · (i + 1) · ceil(ln(1 − z) / "
      "ln(1 − P(M, i))) the individuals to process for success with probability z, and E = "
      "min_i I(M, i, z), reached at i with R runs. M is the population size, the same in both "
      "stages (as in the paper: 200).\n\n";

  md += "## Mann–Whitney U tests (two-sided)\n\n";
  md += pairwise_markdown(tests);
  md +=
      "\nCSV: [mann_whitney.csv](mann_whitney.csv). U A counts the pairs (a, b) with a > b (ties "
      "½). Without ties and with both samples of at most " +
      std::to_string(kMannWhitneyExactLimit) +
      " runs, p is exact: twice the smaller tail of U's exact null distribution (capped at 1). "
      "Otherwise p comes from the normal approximation with the tie-corrected variance "
      "n_A n_B / 12 · ((N + 1) − Σ(t³ − t) / (N (N − 1))) and a continuity correction of ½.\n\n";

  md += "## Figure 5: fitness convergence\n\n";
  if (result.figure5.rendered)
    md += "![Figure 5](fig5.png)\n\n" + vector_link(result.figure5) + "\n\n";
  else
    md += "Figure 5 was not rendered: " + result.figure5.message + "\n\n";
  md +=
      "Panels in the paper's order: canonical GP's corridor, stage 1 (sensorless, on the plain) "
      "of the two-stage approaches, then their corridor stages (other arms after), their colours "
      "as in the legend; with an odd number of panels the legend takes the last cell. Against " +
      std::string(options.figure5_x == Figure5X::Evaluations
                      ? "the cumulative evaluations (genome × trial fitness values; over both "
                        "stages, so a corridor stage after a stage 1 starts where it ended)"
                      : "the generation, from 0 within each stage") +
      ". Thick: the median over finished runs of the **best fitness so far** (the running maximum "
      "of each generation's best), in its interquartile band; dashed: the median **best of "
      "generation**; a run that stopped early at the target keeps its last values. Thin and "
      "light: every run's best so far (dashed: unfinished runs, outside the medians); triangles: "
      "where a run's corridor got its rough terrain; dashed line: fitness " +
      threshold +
      ". The corridor panels end at fitness 120, the exit, where a corridor trial ends (an open "
      "exit's higher values are drawn at 120, and the panel says how many runs have them); stage "
      "1, "
      "on the plain, goes up to 120 or its highest upper quartile, runs above drawn at the top. "
      "Data: `fig5_stage<S>_<approach>.dat` (x, the quartiles of best so far, the median best of "
      "generation, the runs counted, then one column per run), "
      "`fig5_stage<S>_<approach>_rough.dat` "
      "(x, best so far, column of the run), script `fig5.gp`.\n\n";

  md += "## Best genomes\n\n";
  md += best_genomes_markdown(ex, extras.best_genomes, options);

  md += "## Figure 6: trajectory of a best-of-run bot\n\n";
  if (extras.figure6.empty()) {
    md +=
        "Not in this report (`--no-figure6` was given, or no finished run has a readable "
        "best.xml).\n\n";
  } else {
    if (extras.figure6_stacked && extras.figure6_stacked->rendered)
      md += "![Figure 6](fig6.png)\n\n" + vector_link(*extras.figure6_stacked) + "\n\n";
    else if (extras.figure6_stacked)
      md += "`fig6.gp` not rendered: " + extras.figure6_stacked->message + "\n\n";
    md += extras.figure6_note +
          " Seen from above, one x range for all panels, the corridor's to 0.3 m past its exit "
          "(a metre as long across as along): the centre of mass (thick, black) and the central "
          "segment (segment 7, thin) over the walls (grey), the two groups of tall boxes (blue) "
          "and the rough terrain's small boxes (brown), the replay page's colours; dashed green "
          "where fitness reaches 100, red at the exit (120); a circle at the start, a square at "
          "the end, a dot every " +
          fmt("%g", time_mark_interval(16.0)) +
          " s on the centre of mass's path labelled with its time in seconds (one label for a "
          "span where the bot lingers, \"4–12\"). A bot that leaves the corridor by an open exit "
          "is cut at the edge, a triangle where it leaves; its title says when and where it "
          "ended. Data: "
          "`fig6_<approach>.dat` (time, centre of mass x y, segment 7 x y; metres), "
          "`fig6_<approach>_map.dat`. The trials, with their seeds:\n\n";
  }
  for (const Figure6Panel& p : extras.figure6) {
    const FigureResult& f = p.figure;
    md += "- " + p.caption + " ";
    if (f.rendered)
      md += "Alone: [" + f.png.filename().string() + "](" + f.png.filename().string() + "), [" +
            f.vector.filename().string() + "](" + f.vector.filename().string() + ").";
    else
      md += "`" + f.script.filename().string() + "` not rendered: " + f.message;
    for (const ReplayLink& r : extras.replays)
      if (r.approach == p.approach) md += " In 3D: [" + r.file + "](" + r.file + ").";
    md += "\n";
  }
  if (!extras.figure6.empty()) md += "\n";

  md += "## Replays: the best bots in 3D\n\n";
  if (extras.replays.empty()) {
    md +=
        "Not in this report (`--no-replay` was given, or no finished run has a readable "
        "best.xml).\n\n";
  } else {
    md +=
        "One page per approach, its best finished run's best genome re-run in the trial that "
        "scored it, as `snakebot replay --run` writes it: a self-contained HTML file (three.js "
        "inside), to open offline in any browser with WebGL; space plays and pauses, the mouse "
        "turns and zooms, `h` lists the keys.\n\n";
    for (const ReplayLink& r : extras.replays)
      md += "- [" + r.file + "](" + r.file + "): " + r.text + ".\n";
    md += "\n";
  }

  md += "## Robustness on unseen maps\n\n";
  if (extras.robustness) {
    md += robustness_markdown(*extras.robustness, options.success_threshold);
    md +=
        "\nCSV: [robustness.csv](robustness.csv), every trial: "
        "[robustness_trials.csv](robustness_trials.csv). " +
        extras.robustness_note + "\n\n";
    write_text_file(out_dir / "robustness.csv", robustness_csv(*extras.robustness));
    std::string trials = "approach,run,trial,fitness\n";
    for (std::size_t g = 0;
         g < extras.robustness_genomes.size() && g < extras.robustness_fitness.size(); ++g)
      for (std::size_t t = 0; t < extras.robustness_fitness[g].size(); ++t) {
        char row[128];
        std::snprintf(row, sizeof row, "%s,%02d,%zu,%.17g\n",
                      extras.robustness_genomes[g].approach.c_str(),
                      extras.robustness_genomes[g].run, t, extras.robustness_fitness[g][t]);
        trials += row;
      }
    write_text_file(out_dir / "robustness_trials.csv", trials);
  } else {
    md +=
        "Not in this report (`snakebot report --robustness N`, or no finished run with a "
        "readable best.xml).\n\n";
  }
  if (!extras.simulation_problems.empty()) {
    md += "Left out of the Eq. 1 check, Figure 6 and robustness:\n\n";
    for (const std::string& p : extras.simulation_problems)
      md += "- " + p + "\n";
    md += "\n";
  }
  write_text_file(result.markdown, md);
  return result;
}

}  // namespace snakebot::report
