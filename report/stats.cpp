#include "report/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "common/base/errors.hpp"

namespace snakebot::report {

double normal_upper_tail(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

double normal_upper_quantile(double tail) {
  if (!(tail > 0.0 && tail < 1.0))
    throw InternalError("normal_upper_quantile: the tail must be in (0, 1)");
  // Q is decreasing: bisection to the last bit is simple and exact enough (Q(±40) is 0 or 1).
  double low = -40.0, high = 40.0;
  for (int i = 0; i < 200 && high - low > 0.0; ++i) {
    const double mid = 0.5 * (low + high);
    if (mid == low || mid == high) break;
    (normal_upper_tail(mid) > tail ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

std::vector<double> holm_adjust(std::span<const double> p_values) {
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<double> adjusted(m, 1.0);
  // The running maximum keeps the adjusted values in the raw values' order (step-down).
  double running = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    const double scaled = std::min(1.0, static_cast<double>(m - j) * p_values[order[j]]);
    running = std::max(running, scaled);
    adjusted[order[j]] = running;
  }
  return adjusted;
}

namespace {

// Counts of the arrangements of m x's and n y's by their U (pairs x > y), u = 0 .. m·n, through
// f(a, b, u) = f(a − 1, b, u − b) + f(a, b − 1, u), one row of a at a time. Only additions, so
// doubles stay exact far beyond the sizes used here (C(100, 50) ≈ 1e29 is within 1 ulp relative).
std::vector<double> u_distribution(int m, int n) {
  const auto width = static_cast<std::size_t>(m * n + 1);
  const auto cell = [width](int b, int u) {
    return static_cast<std::size_t>(b) * width + static_cast<std::size_t>(u);
  };
  // previous holds f(a − 1, b, ·) and current f(a, b, ·), for b = 0 .. n, flattened.
  std::vector<double> previous(static_cast<std::size_t>(n + 1) * width, 0.0);
  for (int b = 0; b <= n; ++b)
    previous[cell(b, 0)] = 1.0;  // a = 0: one arrangement, U = 0
  std::vector<double> current(previous.size(), 0.0);
  for (int a = 1; a <= m; ++a) {
    std::fill(current.begin(), current.end(), 0.0);
    current[cell(0, 0)] = 1.0;  // b = 0: one arrangement, U = 0
    for (int b = 1; b <= n; ++b)
      for (int u = 0; u <= a * b; ++u) {
        double count = current[cell(b - 1, u)];
        // The largest value being an x adds b pairs x > y.
        if (u >= b) count += previous[cell(b, u - b)];
        current[cell(b, u)] = count;
      }
    std::swap(previous, current);
  }
  return {previous.begin() + static_cast<long>(cell(n, 0)),
          previous.begin() + static_cast<long>(cell(n, 0) + width)};
}

}  // namespace

std::vector<double> mann_whitney_null_counts(int m, int n) {
  if (m < 1 || n < 1) throw InternalError("mann_whitney_null_counts: both sizes must be ≥ 1");
  return u_distribution(m, n);
}

MannWhitneyResult mann_whitney_u(std::span<const double> x, std::span<const double> y) {
  if (x.empty() || y.empty())
    throw InternalError("mann_whitney_u: both samples need at least one value");
  const int m = static_cast<int>(x.size());
  const int n = static_cast<int>(y.size());
  const int total = m + n;

  // Mid-ranks of the pooled sample; tie groups are collected for the variance correction.
  std::vector<std::pair<double, int>> pooled;
  pooled.reserve(static_cast<std::size_t>(total));
  for (const double v : x)
    pooled.emplace_back(v, 0);
  for (const double v : y)
    pooled.emplace_back(v, 1);
  std::sort(pooled.begin(), pooled.end());
  double rank_sum_x = 0.0;
  double tie_term = 0.0;  // Σ (t³ − t) over tie groups
  for (std::size_t i = 0; i < pooled.size();) {
    std::size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first)
      ++j;
    const double mid_rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      if (pooled[k].second == 0) rank_sum_x += mid_rank;
    const auto t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }

  MannWhitneyResult r;
  r.u_x = rank_sum_x - 0.5 * m * (m + 1);
  r.u_y = static_cast<double>(m) * n - r.u_x;
  r.ties = tie_term > 0.0;

  if (!r.ties && m <= kMannWhitneyExactLimit && n <= kMannWhitneyExactLimit) {
    r.method = MannWhitneyMethod::Exact;
    const std::vector<double> counts = u_distribution(m, n);
    const double all = std::accumulate(counts.begin(), counts.end(), 0.0);
    // U is an integer without ties; both tails up to and from it, the smaller one doubled.
    const auto u = static_cast<std::size_t>(std::llround(r.u_x));
    const double lower =
        std::accumulate(counts.begin(), counts.begin() + static_cast<long>(u) + 1, 0.0);
    const double upper = std::accumulate(counts.begin() + static_cast<long>(u), counts.end(), 0.0);
    r.p_value = std::min(1.0, 2.0 * std::min(lower, upper) / all);
    return r;
  }

  r.method = MannWhitneyMethod::NormalApproximation;
  const double mean_u = 0.5 * m * n;
  const double variance = static_cast<double>(m) * n / 12.0 *
                          ((total + 1) - tie_term / (static_cast<double>(total) * (total - 1)));
  if (variance <= 0.0) {
    // Every value is the same: nothing distinguishes the samples.
    r.p_value = 1.0;
    return r;
  }
  const double distance = std::max(0.0, std::abs(r.u_x - mean_u) - 0.5);
  r.z = distance / std::sqrt(variance);
  r.p_value = std::min(1.0, 2.0 * normal_upper_tail(r.z));
  return r;
}

EffortResult computational_effort(std::span<const std::optional<int>> success_generation,
                                  int last_generation, int population, double z) {
  if (population <= 0) throw InternalError("computational_effort: population must be > 0");
  if (!(z > 0.0 && z < 1.0)) throw InternalError("computational_effort: z must be in (0, 1)");
  EffortResult e;
  e.runs = static_cast<int>(success_generation.size());
  for (const auto& g : success_generation)
    if (g) {
      ++e.successes;
      last_generation = std::max(last_generation, *g);
    }
  if (e.runs == 0 || last_generation < 0) return e;
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= last_generation; ++i) {
    const auto done = std::count_if(success_generation.begin(), success_generation.end(),
                                    [i](const std::optional<int>& g) { return g && *g <= i; });
    const double p = static_cast<double>(done) / e.runs;
    e.cumulative_p.push_back(p);
    // R(z) = 1 once every run has succeeded (ln(0) would make it 0).
    int needed = 0;
    if (p >= 1.0) {
      needed = 1;
    } else if (p > 0.0) {
      // The 1e-9 keeps an exact integer ratio (z = 0.75, p = 0.5 → 2) from rounding up to 3.
      needed = static_cast<int>(std::ceil(std::log(1.0 - z) / std::log(1.0 - p) - 1e-9));
    }
    const double individuals =
        needed == 0 ? inf : static_cast<double>(population) * (i + 1) * needed;
    e.individuals.push_back(individuals);
    if (needed != 0 && (!e.effort || individuals < *e.effort)) {
      e.effort = individuals;
      e.best_generation = i;
      e.runs_needed = needed;
    }
  }
  return e;
}

}  // namespace snakebot::report
