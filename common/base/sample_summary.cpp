#include "common/base/sample_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace snakebot {

double median_of_sorted(std::span<const double> sorted) {
  if (sorted.empty()) return 0.0;
  const std::size_t half = sorted.size() / 2;
  return sorted.size() % 2 == 1 ? sorted[half] : 0.5 * (sorted[half - 1] + sorted[half]);
}

double quantile_of_sorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

SampleSummary summarize(std::span<const double> values) {
  SampleSummary s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) return s;
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / s.n;
  s.median = median_of_sorted(sorted);
  if (s.n >= 2) {
    double squares = 0.0;
    for (const double v : sorted)
      squares += (v - s.mean) * (v - s.mean);
    s.std_dev = std::sqrt(squares / (s.n - 1));
  }
  return s;
}

}  // namespace snakebot
