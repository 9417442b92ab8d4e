// Summaries of a sample of numbers (fitness values, run results): the one place that computes a
// mean, median and standard deviation, so the log, stats.csv, `eval` and the report agree.
#pragma once

#include <span>
#include <vector>

namespace snakebot {

// Size, mean, median, sample standard deviation (divisor n − 1; 0 for n < 2), minimum and
// maximum of a sample. All zero for an empty sample. The mean sums the values in ascending order.
struct SampleSummary {
  int n = 0;
  double mean = 0.0;
  double median = 0.0;
  double std_dev = 0.0;
  double min = 0.0;
  double max = 0.0;
};
SampleSummary summarize(std::span<const double> values);

// Median of values already sorted in ascending order (the mean of the middle two for an even
// count); 0 for an empty span.
double median_of_sorted(std::span<const double> sorted);

// The q-quantile (q in [0, 1]) of values already sorted in ascending order, linear between order
// statistics (R's type 7, NumPy's default): q = 0.5 is the median. 0 for an empty span.
double quantile_of_sorted(std::span<const double> sorted, double q);

}  // namespace snakebot
