// The statistics of the report: sample summaries, the two-sided Mann–Whitney U test, Holm's
// adjustment of a family of p-values and Koza's computational effort. Pure functions of their
// inputs; no I/O. The paired test and the effect sizes: paired_stats.hpp, effect_size.hpp.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "common/base/sample_summary.hpp"

namespace snakebot::report {

// How a Mann–Whitney p-value was obtained.
enum class MannWhitneyMethod {
  Exact,               // exact null distribution of U (no ties, both samples ≤ kExactLimit)
  NormalApproximation  // normal approximation, tie-corrected variance, continuity correction 0.5
};

struct MannWhitneyResult {
  double u_x = 0.0;      // U of the first sample: pairs (x, y) with x > y, ties counted 1/2
  double u_y = 0.0;      // U of the second sample; u_x + u_y = n_x · n_y
  double z = 0.0;        // standardised statistic (normal approximation only, 0 for exact)
  double p_value = 1.0;  // two-sided
  MannWhitneyMethod method = MannWhitneyMethod::Exact;
  bool ties = false;
};

// Samples up to this size (each) without ties get the exact distribution.
inline constexpr int kMannWhitneyExactLimit = 50;

// Two-sided Mann–Whitney U test of x against y. Both samples need at least one value
// (InternalError otherwise).
MannWhitneyResult mann_whitney_u(std::span<const double> x, std::span<const double> y);

// The exact null distribution of U for samples of m and n values without ties: entry u
// (0 .. m·n) counts the C(m + n, m) arrangements with U = u. Exact in doubles for m, n ≤ 50.
std::vector<double> mann_whitney_null_counts(int m, int n);

// Standard normal upper tail Q(z) = P(Z > z).
double normal_upper_tail(double z);
// Its inverse: the z with Q(z) = tail, for tail in (0, 1) (InternalError otherwise).
double normal_upper_quantile(double tail);

// Holm's step-down adjustment of a family of p-values, in the input's order: the i-th smallest
// p becomes max over j ≤ i of min(1, (m − j + 1) · p_(j)) (m tests), so the adjusted values keep
// the raw ones' order and are ≤ 1. Rejecting where adjusted p ≤ α keeps the family-wise error ≤ α.
std::vector<double> holm_adjust(std::span<const double> p_values);

// Koza's computational effort from a set of runs.
struct EffortResult {
  int runs = 0;                      // runs counted (the denominator of P)
  int successes = 0;                 // runs that succeeded at some generation
  std::vector<double> cumulative_p;  // P(M, i) for i = 0 .. last generation
  std::vector<double> individuals;   // I(M, i, z), +inf where P(M, i) = 0
  std::optional<double> effort;      // E = min_i I(M, i, z); empty if no run succeeded
  int best_generation = -1;          // i* where the minimum is reached
  int runs_needed = 0;               // R(z) = ceil(ln(1 − z) / ln(1 − P(M, i*)))
};

// `success_generation[r]` is the (0-based, cumulative over stages) generation at which run r first
// succeeded, or empty if it never did; `last_generation` is the largest generation of the curve;
// `population` is M; `z` the wanted probability of success (e.g. 0.99).
EffortResult computational_effort(std::span<const std::optional<int>> success_generation,
                                  int last_generation, int population, double z);

}  // namespace snakebot::report
