// The effect sizes beside the report's tests: Vargha–Delaney A12 and the Hodges–Lehmann shift
// with its distribution-free confidence interval (Moses' for two samples, Tukey's from the Walsh
// averages for paired samples; Hollander & Wolfe, Nonparametric Statistical Methods, 3.2, 4.3).
// Pure functions of their inputs; no I/O.
#pragma once

#include <optional>
#include <span>
#include <string>

namespace snakebot::report {

// Vargha–Delaney A12 of x over y: P(X > Y) + ½ P(X = Y) over all pairs (x_i, y_j), which is
// U_x / (n_x n_y); 0.5 means no tendency either way. For paired samples it is the same formula on
// the two samples (pairs across runs, not only run i with run i). InternalError if either is empty.
double vargha_delaney_a12(std::span<const double> x, std::span<const double> y);

// How the rank k of a shift interval's order statistics was obtained.
enum class IntervalMethod {
  Exact,               // from the test's exact null distribution (no ties, n ≤ the exact limit)
  NormalApproximation  // from its normal approximation (tie-corrected, continuity correction ½)
};

// A shift interval: the k-th smallest and the k-th largest of the differences (two samples) or of
// the Walsh averages (paired).
struct ShiftInterval {
  double lower = 0.0;
  double upper = 0.0;
  // 1 − 2 P(statistic ≤ k − 1) under the null: ≥ the nominal level when exact (the discrete
  // distribution rarely hits it), the normal approximation's value otherwise.
  double achieved_level = 0.0;
  int rank = 0;  // k
};

// The Hodges–Lehmann estimate of a shift and its interval at a nominal confidence level.
struct ShiftEstimate {
  double estimate = 0.0;
  double nominal_level = 0.95;
  IntervalMethod method = IntervalMethod::Exact;
  std::optional<ShiftInterval> interval;  // empty: the samples are too small for the level
  std::string no_interval;                // then why, with the widest interval's level; else ""
};

// Two samples: the shift of x over y, the median of the n_x n_y differences x_i − y_j, and Moses'
// interval from their order statistics, k from the exact Mann–Whitney null distribution (no ties
// in the pooled sample, both ≤ kMannWhitneyExactLimit) or its normal approximation.
// InternalError if a sample is empty or the level is not in (0, 1).
ShiftEstimate hodges_lehmann_two_sample(std::span<const double> x, std::span<const double> y,
                                        double level);

// Paired samples: the shift of d = x − y, the median of the n(n+1)/2 Walsh averages
// (d_i + d_j) / 2, i ≤ j, with the interval from their order statistics, k from the signed-rank
// null distribution: exact without zero differences and ties among |d|, n ≤ kWilcoxonExactLimit,
// else its normal approximation. Unlike the test, all n differences count, zeros too (Hollander &
// Wolfe's estimator). InternalError on unequal lengths, empty input or a level not in (0, 1).
ShiftEstimate hodges_lehmann_paired(std::span<const double> x, std::span<const double> y,
                                    double level);

}  // namespace snakebot::report
