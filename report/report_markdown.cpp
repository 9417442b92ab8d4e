#include "report/report_markdown.hpp"

#include <cstdio>
#include <string_view>

#include "report/best_genomes.hpp"
#include "report/figure6.hpp"
#include "report/gnuplot.hpp"
#include "report/paper_question.hpp"

namespace snakebot::report {

namespace {

// Table 2's effort cell: E with the generation i and the runs R it needs, or why there is none.
std::string effort_text(const ApproachStatistics& s) {
  if (!s.population) return "n/a (" + s.population_source + ")";
  if (!s.effort.effort) return "∞ (no success)";
  return fmt("%.0f", *s.effort.effort) + " (i = " + std::to_string(s.effort.best_generation) +
         ", R = " + std::to_string(s.effort.runs_needed) + ")";
}

// The test and how its p was obtained: "Mann–Whitney, exact", "signed-rank, normal approx., ties".
std::string test_text(const PairTest& t) {
  if (t.wilcoxon) {
    const WilcoxonResult& w = *t.wilcoxon;
    const char* method = w.method == WilcoxonMethod::Exact                 ? "exact"
                         : w.method == WilcoxonMethod::NormalApproximation ? "normal approx."
                                                                           : "no difference";
    return std::string("signed-rank, ") + method + (w.ties ? ", ties" : "");
  }
  const MannWhitneyResult& u = *t.mann_whitney;
  return std::string("Mann–Whitney, ") +
         (u.method == MannWhitneyMethod::Exact ? "exact" : "normal approx.") +
         (u.ties ? ", ties" : "");
}

// The test's statistic: "U A = 1.0, U B = 11.0" or "W+ = 3.0, W− = 12.0, 1 zero dropped".
std::string statistic_text(const PairTest& t) {
  if (t.wilcoxon) {
    const WilcoxonResult& w = *t.wilcoxon;
    std::string s = "W+ = " + fmt("%.1f", w.w_plus) + ", W− = " + fmt("%.1f", w.w_minus);
    if (w.zero_differences > 0)
      s += ", " + std::to_string(w.zero_differences) +
           (w.zero_differences == 1 ? " zero dropped" : " zeros dropped");
    return s;
  }
  return "U A = " + fmt("%.1f", t.mann_whitney->u_x) +
         ", U B = " + fmt("%.1f", t.mann_whitney->u_y);
}

// The z of a normal approximation, "—" for an exact p.
std::string z_text(const PairTest& t) {
  const bool normal = t.wilcoxon ? t.wilcoxon->method == WilcoxonMethod::NormalApproximation
                                 : t.mann_whitney->method == MannWhitneyMethod::NormalApproximation;
  return normal ? fmt("%.3f", t.wilcoxon ? t.wilcoxon->z : t.mann_whitney->z) : std::string("—");
}

// "−50.0 [−105.0, 15.0] (97.1%)", or the estimate and why there is no interval.
std::string shift_text(const ShiftEstimate& e) {
  std::string s = fmt("%.1f", e.estimate);
  if (!e.interval) return s + " (" + e.no_interval + ")";
  return s + " [" + fmt("%.1f", e.interval->lower) + ", " + fmt("%.1f", e.interval->upper) + "] (" +
         fmt("%.1f", 100.0 * e.interval->achieved_level) + "%" +
         (e.method == IntervalMethod::NormalApproximation ? ", approx." : "") + ")";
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

// A row of Table 2: its label, then the cell of every approach.
template <typename Cell>
std::string table_row(const std::vector<ApproachStatistics>& rows, const std::string& label,
                      Cell cell) {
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
}

// The rows of the robust value; "" if no approach has one.
std::string robust_rows(const std::vector<ApproachStatistics>& rows) {
  bool robust = false;
  for (const auto& r : rows)
    robust = robust || r.robust.n > 0;
  if (!robust) return "";
  auto if_robust = [](const ApproachStatistics& r, const std::string& text) {
    return r.robust.n == 0 ? std::string("—") : text;
  };
  std::string s;
  s += table_row(
      rows, "Robust value: runs re-run (K unseen trials each)", [&](const ApproachStatistics& r) {
        return if_robust(
            r, std::to_string(r.robust.n) + " (K = " + std::to_string(r.robust_trials) + ")");
      });
  s += table_row(rows, "Robust value: average ± std. dev.", [&](const ApproachStatistics& r) {
    return if_robust(r, fmt("%.1f", r.robust.mean) + " ± " + fmt("%.1f", r.robust.std_dev));
  });
  s += table_row(rows, "Robust value: median", [&](const ApproachStatistics& r) {
    return if_robust(r, fmt("%.1f", r.robust.median));
  });
  return s;
}

// The paper's values for its three approaches, in italics; "" if no approach is one of them.
std::string paper_rows(const std::vector<ApproachStatistics>& rows) {
  bool paper = false;
  for (const auto& r : rows)
    paper = paper || paper_column(r.approach) != nullptr;
  if (!paper) return "";
  auto paper_cell = [](const ApproachStatistics& r, auto field) {
    const PaperColumn* c = paper_column(r.approach);
    return c ? std::string(field(*c)) : std::string("—");
  };
  std::string s;
  s += table_row(rows, "*Paper: average*", [&](const auto& r) {
    return paper_cell(r, [](const PaperColumn& c) { return c.average; });
  });
  s += table_row(rows, "*Paper: median*", [&](const auto& r) {
    return paper_cell(r, [](const PaperColumn& c) { return c.median; });
  });
  s += table_row(rows, "*Paper: std. dev.*", [&](const auto& r) {
    return paper_cell(r, [](const PaperColumn& c) { return c.std_dev; });
  });
  s += table_row(rows, "*Paper: runs > 100*", [&](const auto& r) {
    return paper_cell(r, [](const PaperColumn& c) { return c.above; });
  });
  return s;
}

// How report.md names a pairwise metric: in a table cell or a sentence, and above its tests.
struct MetricProse {
  std::string_view label;
  std::string_view heading;
};

MetricProse metric_prose(PairMetric m) {
  switch (m) {
    case PairMetric::BestOfRun:
      return {"best-of-run", "On best-of-run fitness (the paper's metric):\n\n"};
    case PairMetric::Robust:
      return {"robust value",
              "On the robust value (each run's mean over its K unseen trials):\n\n"};
    case PairMetric::RobustAgainstSeed:
      return {"robust value against the seed",
              "On the robust value against the seed (run r of an arm sharing stage 1 against the "
              "first genome of stage-1 run r's pool, a sensorless seed its generation 0 holds as "
              "it is, on the same unseen trials: what the corridor stage added):\n\n"};
  }
  return {"", ""};
}

}  // namespace

std::string table2_markdown(const std::vector<ApproachStatistics>& rows, const ReportOptions& o) {
  std::string head = "| Statistic |";
  std::string rule = "|---|";
  for (const auto& r : rows) {
    head += " " + r.approach + " |";
    rule += "---:|";
  }
  const auto line = [&](const std::string& label, auto cell) {
    return table_row(rows, label, cell);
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
  s += line("Runs at 120 (the exit)",
            [&](const ApproachStatistics& r) { return if_any(r, std::to_string(r.at_exit)); });
  s += line("Runs whose best is on smooth terrain", [&](const ApproachStatistics& r) {
    return if_any(r, std::to_string(r.best_on_smooth) +
                         (r.best_terrain_unknown > 0
                              ? " (" + std::to_string(r.best_terrain_unknown) + " unknown)"
                              : std::string()));
  });
  s += line("Computational effort E (z = " + fmt("%g", 100.0 * o.effort_z) + "%)",
            [&](const ApproachStatistics& r) { return if_any(r, effort_text(r)); });
  s += line("Population M", [](const ApproachStatistics& r) {
    return r.population ? std::to_string(*r.population) : std::string("?");
  });
  s += robust_rows(rows);
  s += paper_rows(rows);
  return s;
}

std::string pairwise_markdown(const std::vector<PairTest>& tests) {
  if (tests.empty()) return "No pair of approaches with finished runs.\n";
  std::string s;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const PairTest& t = tests[i];
    // One table per metric, best-of-run first.
    if (i == 0 || tests[i - 1].metric != t.metric) {
      s += std::string(i == 0 ? "" : "\n") + std::string(metric_prose(t.metric).heading);
      s += "| A | B | test | n A | n B | statistic | z | p (two-sided) | p (Holm) | A12 | "
           "shift A − B [" +
           fmt("%g", 100.0 * kShiftConfidence) +
           "% interval] (confidence) |\n"
           "|---|---|---|---:|---:|---|---:|---:|---:|---:|---|\n";
    }
    s += "| " + t.a + " | " + t.b + " | " + test_text(t) + " | " + std::to_string(t.n_a) + " | " +
         std::to_string(t.n_b) + " | " + statistic_text(t) + " | " + z_text(t) + " | " +
         fmt("%.4g", t.p_value) + " | " + fmt("%.4g", t.p_holm) + " | " + fmt("%.2f", t.a12) +
         " | " + shift_text(t.shift) + " |\n";
  }
  return s;
}

std::string report_heading(const ExperimentFolder& ex) {
  std::string md = "# Experiment report\n\n";
  md += "Experiment folder: `" + ex.dir.string() + "`. Written by `snakebot report`.\n\n";
  return md;
}

std::string table2_section(const std::vector<ApproachStatistics>& stats,
                           const ReportOptions& options, bool re_evaluated,
                           const std::string& robustness_note) {
  const std::string threshold = fmt("%g", options.success_threshold);
  std::string md = "## Table 2: best-of-run fitness\n\n";
  md += table2_markdown(stats, options);
  md +=
      "\nCSV: [table2.csv](table2.csv), every run: [runs.csv](runs.csv), the effort curves "
      "P(M, i) and I(M, i, z): [effort.csv](effort.csv).\n\n";
  md +=
      "Best-of-run fitness is summary.json's `best_fitness` of each finished run. Std. dev. is "
      "the sample standard deviation (divisor n − 1). A run counts as successful when its "
      "best-of-run fitness exceeds " +
      threshold +
      ". **Runs whose best is on smooth terrain**: the best genome scored its best-of-run "
      "before the corridor's rough terrain was on (summary.json `best_terrain`): the curriculum "
      "switches it on once a best of `fitness.rough_threshold` is reached, and a run that reaches "
      "120 first ends there, as the paper's termination rule says, so such a best-of-run never "
      "met the rough terrain (the robust value re-runs it on rough maps).\n\n";
  if (re_evaluated)
    md +=
        "Robust value: under chaotic physics a best-of-run fitness is partly luck (one lucky "
        "trial seed can keep a genome on top), so each finished run's best genome is also re-run "
        "on K unseen trials and its mean fitness over them is the run's robust value; the rows "
        "give its average ± sample std. dev. and median over the runs. " +
        robustness_note +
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
  return md;
}

std::string pairwise_section(const std::vector<PairTest>& tests) {
  std::string md = "## Pairwise tests (two-sided), with effect sizes\n\n";
  md += pairwise_markdown(tests);
  const std::string limit = std::to_string(kMannWhitneyExactLimit);
  const std::string level = fmt("%g", 100.0 * kShiftConfidence) + "%";
  md +=
      "\nCSV: [pairwise_tests.csv](pairwise_tests.csv). Every pair of approaches, one table per "
      "metric. **Test**: two approaches in the design's `shared_stage1` start run i of their "
      "corridor stage from the same stage-1 run i, so their runs are paired and compared run by "
      "run with the Wilcoxon signed-rank test on the differences a − b of the runs finished in "
      "both (n A = n B = the pairs); any other pair with the Mann–Whitney U test on the two "
      "samples of finished runs. **Against the seed** (when the report re-ran the shared "
      "stage-1 runs' seeds, the row stage1 of the robustness table): each arm in "
      "`shared_stage1` against the seeds, run r against stage-1 run r, signed-rank; a shift "
      "near 0 says the corridor stage left the sensorless seed's robust value where it was. "
      "**p (Holm)**: p adjusted by Holm's step-down method over the "
      "pairs of the same table (each metric is one family), so calling the pairs with p (Holm) ≤ "
      "0.05 different keeps the family-wise error at 5%. **A12** (Vargha–Delaney): the probability "
      "that a run of A beats a run of B, ties counted ½ (0.5: neither tends to be higher; for "
      "paired approaches over the same runs, all pairs of them). **Shift**: the Hodges–Lehmann "
      "estimate of A − B, the median of all differences a − b (paired: the median of the Walsh "
      "averages (d_i + d_j) / 2 of the run differences), in the brackets its distribution-free " +
      level +
      " interval (Moses; paired: from the signed-rank distribution), in the parentheses the "
      "interval's achieved confidence, which the discrete exact distribution puts at or above " +
      level + " (\"approx.\": from the normal approximation).\n\n";
  md +=
      "U A counts the pairs (a, b) with a > b (ties ½). Without ties and with both samples of at "
      "most " +
      limit +
      " runs, p is exact: twice the smaller tail of U's exact null distribution (capped at 1). "
      "Otherwise p comes from the normal approximation with the tie-corrected variance "
      "n_A n_B / 12 · ((N + 1) − Σ(t³ − t) / (N (N − 1))) and a continuity correction of ½. "
      "W+ sums the ranks of |a − b| over the pairs with a > b, W− over a < b; pairs with a = b "
      "are dropped (Wilcoxon's method) and n is the rest. Without ties among |a − b| and with n "
      "≤ " +
      std::to_string(kWilcoxonExactLimit) +
      ", p is exact (twice the smaller tail of W+'s null distribution, capped at 1); otherwise "
      "normal, with variance n (n + 1) (2n + 1) / 24 − Σ(t³ − t) / 48 and a continuity correction "
      "of ½; all differences zero: p = 1. The intervals take their rank from the same exact "
      "distributions, or their normal approximations in the same cases.\n\n";
  return md;
}

std::string paper_question_section(const std::vector<PairTest>& tests,
                                   const std::vector<std::string>& ordering) {
  const std::string order = ordering_text(ordering, " > ");
  std::string md = ordering == kPaperOrdering ? "## The paper's question: " + order + "?\n\n"
                                              : "## The ordering " + order + "?\n\n";
  const std::vector<OrderingReading> readings = read_ordering(tests, ordering);
  if (readings.empty())
    return md + "Not read: no metric has a test of every step (" + order +
           ": arms of these names, each with finished runs; `snakebot report --ordering` names "
           "others).\n\n";
  const std::string alpha = fmt("%g", kOrderingAlpha);
  md += "| metric | step | test | runs | shift [" + fmt("%g", 100.0 * kShiftConfidence) +
        "% interval] (confidence) | A12 | p (Holm) | verdict |\n"
        "|---|---|---|---:|---|---:|---:|---|\n";
  for (const OrderingReading& r : readings)
    for (const OrderingStep& s : r.steps) {
      const bool paired = s.test->test == PairTestKind::WilcoxonSignedRank;
      md += "| " + std::string(metric_prose(r.metric).label) + " | " + s.higher + " > " + s.lower +
            " | " + (paired ? "signed-rank" : "Mann–Whitney") + " | " +
            (paired ? std::to_string(s.test->n_a) + " pairs"
                    : std::to_string(s.test->n_a) + ", " + std::to_string(s.test->n_b)) +
            " | " + shift_text(s.shift) + " | " + fmt("%.2f", s.a12) + " | " +
            fmt("%.4g", s.test->p_holm) + " | " + std::string(verdict_name(s.verdict)) + " |\n";
    }
  md += "\n";
  for (const OrderingReading& r : readings)
    md += "- On the " + std::string(metric_prose(r.metric).label) + ": **" + order + " " +
          std::string(verdict_name(r.verdict)) + "**.\n";
  md +=
      "\nRead off the pairwise tests above by one fixed rule: a step A > B is "
      "**higher** when its Holm-adjusted p is at most " +
      alpha + " and its Hodges–Lehmann shift A − B is positive, **lower** when that p is at most " +
      alpha +
      " and the shift negative, and otherwise **no difference found**: its interval then bounds "
      "the difference the data leave possible. The ordering **holds** on a metric when every step "
      "is higher, is **contradicted** when a step is lower, and is **not shown** otherwise. The "
      "shift and A12 are of the higher arm over the lower (the pairwise table may list the pair "
      "the other way round). Best-of-run is capped at the exit's " +
      fmt("%g", kExitFitness) +
      ", so runs tie there; the robust value re-runs each best genome on unseen maps.\n\n";
  return md;
}

std::string figure_markdown(const FigureResult& f, const std::string& what) {
  if (!f.rendered)
    return "`" + f.script.filename().string() + "` not rendered: " + f.message + "\n\n";
  const std::string png = f.png.filename().string(), vec = f.vector.filename().string();
  return "![" + what + "](" + png + ")\n\nVector: [" + vec + "](" + vec + ").\n\n";
}

std::string figure5_section(const FigureResult& figure5, const ReportOptions& options) {
  const std::string threshold = fmt("%g", options.success_threshold);
  std::string md = "## Figure 5: fitness convergence\n\n";
  md += figure_markdown(figure5, "Figure 5");
  md +=
      "Panels in the paper's order: canonical GP's corridor, stage 1 (sensorless, on the plain) "
      "of the two-stage approaches (a stage 1 that approaches share, the design's "
      "`shared_stage1`, drawn once, its runs `stage1/run-NN`), then their corridor stages (other "
      "arms after), their colours as in the legend; with an odd number of panels the legend takes "
      "the last cell. Against " +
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
  return md;
}

std::string best_genomes_section(const ExperimentFolder& ex, const std::vector<BestOfRun>& genomes,
                                 const ReportOptions& options) {
  return "## Best genomes\n\n" + best_genomes_markdown(ex, genomes, options);
}

std::string figure6_section(const ReportExtras& extras) {
  std::string md = "## Figure 6: trajectory of a best-of-run bot\n\n";
  if (extras.figure6.empty()) {
    md +=
        "Not in this report (`--no-figure6` was given, or no finished run has a readable "
        "best.xml).\n\n";
  } else {
    if (extras.figure6_stacked) md += figure_markdown(*extras.figure6_stacked, "Figure 6");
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
      md += std::string("`") + f.script.filename().string() + "` not rendered: " + f.message;
    for (const ReplayLink& r : extras.replays)
      if (r.approach == p.approach) md += " In 3D: [" + r.file + "](" + r.file + ").";
    md += "\n";
  }
  if (!extras.figure6.empty()) md += "\n";
  return md;
}

std::string replays_section(const std::vector<ReplayLink>& replays) {
  std::string md = "## Replays: the best bots in 3D\n\n";
  if (replays.empty()) {
    md +=
        "Not in this report (`--no-replay` was given, or no finished run has a readable "
        "best.xml).\n\n";
  } else {
    md +=
        "One page per approach, its best finished run's best genome re-run in the trial that "
        "scored it, as `snakebot replay --run` writes it: a self-contained HTML file (three.js "
        "inside), to open offline in any browser with WebGL; space plays and pauses, the mouse "
        "turns and zooms, `h` lists the keys.\n\n";
    for (const ReplayLink& r : replays)
      md += "- [" + r.file + "](" + r.file + "): " + r.text + ".\n";
    md += "\n";
  }
  return md;
}

namespace {

// The robust values' figure, or why it was not rendered, and what it shows.
std::string robust_figure_markdown(const FigureResult& figure) {
  std::string md = "### The robust value of every run\n\n";
  md += figure_markdown(figure, "Robust values");
  md +=
      "(a) Each finished run's robust value (its best genome's mean fitness over the unseen "
      "trials above), one point per run, per approach and, where the design shares a stage 1, "
      "for the stage-1 seeds (the genome each paired run r starts from, re-run on the same "
      "trials): a box from the lower to the upper quartile, a bar at the median; the points are "
      "spread across their column by run number only, so that equal values stay apart. (b) Each "
      "run's robust value against its best-of-run fitness (summary.json's `best_fitness`), with "
      "the dashed line where they are equal: how far a run's best-of-run, the largest of its many "
      "single noisy trials, lies above what its best genome does on maps it has not seen. Data: "
      "`robust_values.dat` (group, x, robust value, best-of-run, run; one block per group), "
      "script `robust_values.gp`.\n\n";
  return md;
}

}  // namespace

std::string robustness_section(const ReportExtras& extras, double threshold,
                               const std::optional<FigureResult>& robust_figure) {
  std::string md = "## Robustness on unseen maps\n\n";
  if (extras.robustness) {
    md += robustness_markdown(*extras.robustness, threshold);
    md +=
        "\nCSV: [robustness.csv](robustness.csv), every trial: "
        "[robustness_trials.csv](robustness_trials.csv). " +
        extras.robustness_note + "\n\n";
    if (robust_figure) md += robust_figure_markdown(*robust_figure);
  } else {
    md +=
        "Not in this report (`snakebot report --robustness N`, or no finished run with a "
        "readable best.xml).\n\n";
  }
  return md;
}

std::string simulation_problems_markdown(const std::vector<std::string>& problems) {
  if (problems.empty()) return "";
  std::string md = "Left out of the Eq. 1 check, Figure 6 and robustness:\n\n";
  for (const std::string& p : problems)
    md += "- " + p + "\n";
  md += "\n";
  return md;
}

}  // namespace snakebot::report
