#include "report/effect_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "common/base/errors.hpp"
#include "report/paired_stats.hpp"
#include "report/stats.hpp"

namespace snakebot::report {

double vargha_delaney_a12(std::span<const double> x, std::span<const double> y) {
  if (x.empty() || y.empty())
    throw InternalError("vargha_delaney_a12: both samples need at least one value");
  double wins = 0.0;
  for (const double a : x)
    for (const double b : y)
      wins += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

namespace {

void check_level(double level, const char* where) {
  if (!(level > 0.0 && level < 1.0))
    throw InternalError(std::string(where) + ": the confidence level must be in (0, 1)");
}

double median_of_sorted(const std::vector<double>& v) {
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string percent(double level) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g%%", 100.0 * level);
  return buf;
}

// Σ (t³ − t) over the groups of equal values of a sorted sample.
double tie_term_of_sorted(const std::vector<double>& v) {
  double term = 0.0;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j < v.size() && v[j] == v[i])
      ++j;
    const auto t = static_cast<double>(j - i);
    term += t * t * t - t;
    i = j;
  }
  return term;
}

// The rank k of the interval from the statistic's null distribution: the statistic S counts the
// `values` (sorted; S ranges over 0 .. values.size()) above the true shift, so
// [values_(k), values_(N+1−k)] misses it with probability 2 P(S ≤ k − 1). `counts` is S's exact
// null distribution, or empty for the normal approximation with standard deviation `sd`.
// `what` names the values for the text when there is no interval.
ShiftEstimate interval_from(const std::vector<double>& values, const std::vector<double>& counts,
                            double sd, double level, const char* what) {
  ShiftEstimate e;
  e.estimate = median_of_sorted(values);
  e.nominal_level = level;
  const auto n = static_cast<double>(values.size());
  double widest = 0.0;  // the level of [values_(1), values_(N)]
  int k = 0;
  double achieved = 0.0;
  if (!counts.empty()) {
    e.method = IntervalMethod::Exact;
    const double all = std::accumulate(counts.begin(), counts.end(), 0.0);
    widest = 1.0 - 2.0 * counts[0] / all;
    // The largest k whose miss probability 2 P(S ≤ k − 1) is at most 1 − level; the slack lets
    // a level given in decimal (0.9, not exact in binary) be met exactly (20 arrangements, 2 miss).
    const double allowed = (1.0 - level) * (1.0 + 1e-12);
    double below = 0.0;  // P(S ≤ k − 1) · all
    for (std::size_t s = 0; s < counts.size() && 2.0 * (below + counts[s]) / all <= allowed; ++s) {
      below += counts[s];
      k = static_cast<int>(s) + 1;
      achieved = 1.0 - 2.0 * below / all;
    }
  } else {
    e.method = IntervalMethod::NormalApproximation;
    const double mean = 0.5 * n;
    const auto level_at = [&](int rank) {
      return sd > 0.0 ? 1.0 - 2.0 * normal_upper_tail((mean - rank + 0.5) / sd) : 1.0;
    };
    widest = level_at(1);
    // P(S ≤ k − 1) ≈ Q((mean − k + ½) / sd) ≤ (1 − level) / 2: k − ½ ≤ mean − z sd.
    const double z = normal_upper_quantile(0.5 * (1.0 - level));
    k = static_cast<int>(std::floor(mean - z * sd + 0.5));
    k = std::min(k, static_cast<int>(values.size() + 1) / 2);
    if (k >= 1) achieved = level_at(k);
  }
  if (k < 1) {
    e.no_interval = std::string("too few runs for ") + percent(level) +
                    ": the widest interval (smallest to largest " + what + ") has " +
                    percent(std::max(0.0, widest));
    return e;
  }
  const auto rank = static_cast<std::size_t>(k);
  e.interval = ShiftInterval{values[rank - 1], values[values.size() - rank], achieved, k};
  return e;
}

}  // namespace

ShiftEstimate hodges_lehmann_two_sample(std::span<const double> x, std::span<const double> y,
                                        double level) {
  if (x.empty() || y.empty())
    throw InternalError("hodges_lehmann_two_sample: both samples need at least one value");
  check_level(level, "hodges_lehmann_two_sample");
  std::vector<double> differences;
  differences.reserve(x.size() * y.size());
  for (const double a : x)
    for (const double b : y)
      differences.push_back(a - b);
  std::sort(differences.begin(), differences.end());

  const int m = static_cast<int>(x.size());
  const int n = static_cast<int>(y.size());
  std::vector<double> pooled(x.begin(), x.end());
  pooled.insert(pooled.end(), y.begin(), y.end());
  std::sort(pooled.begin(), pooled.end());
  const double ties = tie_term_of_sorted(pooled);
  if (ties == 0.0 && m <= kMannWhitneyExactLimit && n <= kMannWhitneyExactLimit)
    return interval_from(differences, mann_whitney_null_counts(m, n), 0.0, level, "difference");
  // Mann–Whitney's tie-corrected variance.
  const double total = m + n;
  const double variance =
      static_cast<double>(m) * n / 12.0 * ((total + 1.0) - ties / (total * (total - 1.0)));
  return interval_from(differences, {}, std::sqrt(std::max(0.0, variance)), level, "difference");
}

ShiftEstimate hodges_lehmann_paired(std::span<const double> x, std::span<const double> y,
                                    double level) {
  if (x.size() != y.size())
    throw InternalError("hodges_lehmann_paired: the paired samples differ in length");
  if (x.empty()) throw InternalError("hodges_lehmann_paired: no pairs");
  check_level(level, "hodges_lehmann_paired");
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i)
    d.push_back(x[i] - y[i]);
  std::vector<double> walsh;
  walsh.reserve(d.size() * (d.size() + 1) / 2);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = i; j < d.size(); ++j)
      walsh.push_back(0.5 * (d[i] + d[j]));
  std::sort(walsh.begin(), walsh.end());

  const int n = static_cast<int>(d.size());
  std::vector<double> magnitudes;
  for (const double v : d)
    magnitudes.push_back(std::abs(v));
  std::sort(magnitudes.begin(), magnitudes.end());
  const double ties = tie_term_of_sorted(magnitudes);
  const bool zeros = magnitudes.front() == 0.0;
  if (ties == 0.0 && !zeros && n <= kWilcoxonExactLimit)
    return interval_from(walsh, signed_rank_null_counts(n), 0.0, level, "Walsh average");
  // The signed-rank statistic's tie-corrected variance (zeros are one more tie group of |d|).
  const double nn = n;
  const double variance = nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - ties / 48.0;
  return interval_from(walsh, {}, std::sqrt(std::max(0.0, variance)), level, "Walsh average");
}

}  // namespace snakebot::report
