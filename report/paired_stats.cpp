#include "report/paired_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/base/errors.hpp"
#include "report/stats.hpp"

namespace snakebot::report {

std::vector<double> signed_rank_null_counts(int n) {
  if (n < 1) throw InternalError("signed_rank_null_counts: n must be ≥ 1");
  // Subsets of the ranks 1..n by their sum, adding rank r at a time: c_r(w) = c_{r−1}(w) +
  // c_{r−1}(w − r). Only additions of integers below 2^50, so doubles stay exact.
  const int top = n * (n + 1) / 2;
  std::vector<double> counts(static_cast<std::size_t>(top + 1), 0.0);
  counts[0] = 1.0;
  for (int r = 1; r <= n; ++r)
    for (int w = r * (r + 1) / 2; w >= r; --w)
      counts[static_cast<std::size_t>(w)] += counts[static_cast<std::size_t>(w - r)];
  return counts;
}

WilcoxonResult wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size())
    throw InternalError("wilcoxon_signed_rank: the paired samples differ in length");
  if (x.empty()) throw InternalError("wilcoxon_signed_rank: no pairs");

  WilcoxonResult r;
  // The nonzero differences, by their absolute value.
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double diff = x[i] - y[i];
    if (diff == 0.0)
      ++r.zero_differences;
    else
      d.push_back(diff);
  }
  r.pairs = static_cast<int>(d.size());
  if (d.empty()) {
    r.method = WilcoxonMethod::NoDifference;
    r.p_value = 1.0;
    return r;
  }
  std::sort(d.begin(), d.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });

  // Mid-ranks of |d|; tie groups are collected for the variance correction.
  double tie_term = 0.0;  // Σ (t³ − t) over tie groups of |d|
  for (std::size_t i = 0; i < d.size();) {
    std::size_t j = i;
    while (j < d.size() && std::abs(d[j]) == std::abs(d[i]))
      ++j;
    const double mid_rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      (d[k] > 0.0 ? r.w_plus : r.w_minus) += mid_rank;
    const auto t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  r.ties = tie_term > 0.0;
  const int n = r.pairs;

  if (!r.ties && n <= kWilcoxonExactLimit) {
    r.method = WilcoxonMethod::Exact;
    const std::vector<double> counts = signed_rank_null_counts(n);
    const double all = std::ldexp(1.0, n);
    // W+ is an integer without ties; both tails up to and from it, the smaller one doubled.
    const auto w = static_cast<long>(std::llround(r.w_plus));
    const double lower = std::accumulate(counts.begin(), counts.begin() + w + 1, 0.0);
    const double upper = std::accumulate(counts.begin() + w, counts.end(), 0.0);
    r.p_value = std::min(1.0, 2.0 * std::min(lower, upper) / all);
    return r;
  }

  r.method = WilcoxonMethod::NormalApproximation;
  const double nn = n;
  const double mean = nn * (nn + 1.0) / 4.0;
  // Positive for n ≥ 1 even when every |d| is tied: n(n+1)(3n+3)/48.
  const double variance = nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - tie_term / 48.0;
  const double distance = std::max(0.0, std::abs(r.w_plus - mean) - 0.5);
  r.z = distance / std::sqrt(variance);
  r.p_value = std::min(1.0, 2.0 * normal_upper_tail(r.z));
  return r;
}

}  // namespace snakebot::report
