// The two-sided Wilcoxon signed-rank test of paired samples (run i of one arm against run i of
// another). Pure functions of their inputs; no I/O.
#pragma once

#include <span>
#include <vector>

namespace snakebot::report {

// How a Wilcoxon signed-rank p-value was obtained.
enum class WilcoxonMethod {
  Exact,  // exact null distribution of W+ (no ties among |d|, n ≤ kWilcoxonExactLimit)
  NormalApproximation,  // normal approximation, tie-corrected variance, continuity correction 0.5
  NoDifference,         // every difference is zero: nothing to rank, p = 1
};

struct WilcoxonResult {
  int pairs = 0;             // n: the pairs with a nonzero difference, the ones ranked
  int zero_differences = 0;  // pairs with x = y, dropped before ranking (Wilcoxon's method)
  double w_plus = 0.0;       // sum of the ranks of |d| over d > 0 (mid-ranks for ties)
  double w_minus = 0.0;      // over d < 0; w_plus + w_minus = n (n + 1) / 2
  double z = 0.0;            // standardised statistic (normal approximation only, 0 otherwise)
  double p_value = 1.0;      // two-sided
  WilcoxonMethod method = WilcoxonMethod::Exact;
  bool ties = false;  // ties among the nonzero |d|
};

// Up to this many nonzero differences without ties get the exact distribution (as Mann–Whitney).
inline constexpr int kWilcoxonExactLimit = 50;

// Two-sided Wilcoxon signed-rank test of the differences d[i] = x[i] − y[i]. Zero differences are
// dropped and counted (Wilcoxon's method, not Pratt's); W+ is the sum of the ranks of the positive
// ones among the |d|. Exact p (twice the smaller tail of W+'s null distribution, capped at 1)
// without ties among |d| and n ≤ kWilcoxonExactLimit; otherwise the normal approximation with
// variance n(n+1)(2n+1)/24 − Σ(t³ − t)/48 and continuity correction 0.5. All differences zero:
// p = 1, method NoDifference. InternalError if x and y differ in length or are empty.
WilcoxonResult wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y);

// The exact null distribution of W+ for n ≥ 1 untied nonzero differences: entry w
// (0 .. n(n+1)/2) counts the 2^n sign patterns with W+ = w. Exact in doubles for n ≤ 50.
std::vector<double> signed_rank_null_counts(int n);

}  // namespace snakebot::report
