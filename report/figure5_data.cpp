#include "report/figure5_data.hpp"

#include <algorithm>
#include <cmath>

#include "common/base/sample_summary.hpp"
#include "report/gnuplot.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// The row of `run` in force at `x`: its last with an x not above it; none before its first.
std::optional<std::size_t> row_at(const RunCurve& run, double x) {
  const auto after = std::upper_bound(run.x.begin(), run.x.end(), x);
  if (after == run.x.begin()) return std::nullopt;
  return static_cast<std::size_t>(after - run.x.begin()) - 1;
}

}  // namespace

double StageSeries::x_max() const {
  double m = 0.0;
  for (const auto* set : {&finished, &unfinished})
    for (const RunCurve& r : *set)
      m = std::max(m, r.x.back());
  return m;
}

int StageSeries::runs_above(double top) const {
  int n = 0;
  for (const auto* set : {&finished, &unfinished})
    for (const RunCurve& r : *set)
      n += r.so_far.back() > top ? 1 : 0;
  return n;
}

StageSeries collect_series(const ArmRuns& a, Stage stage, Figure5X axis) {
  StageSeries s{a.name, stage, {}, {}};
  for (const RunFolder& r : a.runs) {
    RunCurve c;
    for (const StatsRow& row : r.rows) {
      if (row.stage != stage) continue;
      const double x = axis == Figure5X::Generations ? static_cast<double>(row.generation)
                                                     : static_cast<double>(row.evaluations);
      // A generation that used no evaluation (none in practice) replaces the point before it.
      if (!c.x.empty() && x <= c.x.back()) {
        if (x < c.x.back()) continue;
        c.x.pop_back();
        c.best.pop_back();
        c.so_far.pop_back();
      }
      c.x.push_back(x);
      c.best.push_back(row.best);
      c.so_far.push_back(c.so_far.empty() ? row.best : std::max(c.so_far.back(), row.best));
      if (row.terrain == Terrain::Rough && !c.rough_from) c.rough_from = c.x.size() - 1;
    }
    if (c.x.empty()) continue;
    (r.finished() ? s.finished : s.unfinished).push_back(std::move(c));
  }
  return s;
}

SeriesQuartiles summarise_series(const StageSeries& s) {
  SeriesQuartiles out;
  for (const auto* set : {&s.finished, &s.unfinished})
    for (const RunCurve& r : *set)
      out.x.insert(out.x.end(), r.x.begin(), r.x.end());
  std::sort(out.x.begin(), out.x.end());
  out.x.erase(std::unique(out.x.begin(), out.x.end()), out.x.end());
  const double nan = std::nan("");
  for (const double x : out.x) {
    std::vector<double> so_far, best;
    for (const RunCurve& r : s.finished)
      if (const std::optional<std::size_t> k = row_at(r, x)) {
        so_far.push_back(r.so_far[*k]);
        best.push_back(r.best[*k]);
      }
    std::sort(so_far.begin(), so_far.end());
    std::sort(best.begin(), best.end());
    const bool any = !so_far.empty();
    out.q1.push_back(any ? quantile_of_sorted(so_far, 0.25) : nan);
    out.median.push_back(any ? quantile_of_sorted(so_far, 0.5) : nan);
    out.q3.push_back(any ? quantile_of_sorted(so_far, 0.75) : nan);
    out.generation_median.push_back(any ? quantile_of_sorted(best, 0.5) : nan);
    out.runs.push_back(static_cast<int>(so_far.size()));
  }
  return out;
}

std::size_t valid_points(const std::vector<double>& v) {
  return static_cast<std::size_t>(
      std::count_if(v.begin(), v.end(), [](double x) { return !std::isnan(x); }));
}

bool write_series_data(const fs::path& out_dir, const std::string& stem, const StageSeries& s,
                       const SeriesQuartiles& sum, Figure5X axis) {
  const auto number = [](double v) { return std::isnan(v) ? std::string("NaN") : fmt("%.6g", v); };
  std::string data = axis == Figure5X::Generations ? "# generation" : "# evaluations";
  data += " best_so_far_q1 best_so_far_median best_so_far_q3 best_of_generation_median runs";
  data += " then best_so_far of each run: finished:" + std::to_string(s.finished.size());
  data += " unfinished:" + std::to_string(s.unfinished.size()) + "\n";
  for (std::size_t i = 0; i < sum.x.size(); ++i) {
    const double x = sum.x[i];
    data += fmt("%.0f", x) + " " + number(sum.q1[i]) + " " + number(sum.median[i]) + " " +
            number(sum.q3[i]) + " " + number(sum.generation_median[i]) + " " +
            std::to_string(sum.runs[i]);
    for (const auto* set : {&s.finished, &s.unfinished})
      for (const RunCurve& r : *set) {
        // A run's own line: from its first row to its last.
        const std::optional<std::size_t> k = row_at(r, x);
        data += ' ';
        data += k && x <= r.x.back() ? number(r.so_far[*k]) : std::string("NaN");
      }
    data += "\n";
  }
  write_text_file(out_dir / (stem + ".dat"), data);

  // Where each run's rough terrain switched on: its best so far there.
  std::string rough = axis == Figure5X::Generations ? "# generation" : "# evaluations";
  rough += " best_so_far run_column: rough terrain switched on\n";
  bool any = false;
  int column = kFirstRunColumn;
  for (const auto* set : {&s.finished, &s.unfinished})
    for (const RunCurve& r : *set) {
      if (r.rough_from) {
        rough += fmt("%.0f", r.x[*r.rough_from]) + " " + fmt("%.6g", r.so_far[*r.rough_from]) +
                 " " + std::to_string(column) + "\n";
        any = true;
      }
      ++column;
    }
  if (any) write_text_file(out_dir / (stem + "_rough.dat"), rough);
  return any;
}

}  // namespace snakebot::report
