// The paper's question — does GT beat seeding, and seeding canonical GP? — read off the report's
// pairwise tests by a rule fixed before the runs: a step "A > B" holds when its Holm-adjusted p is
// at most alpha and its Hodges–Lehmann shift A − B is positive; the ordering holds when every
// step does. Pure functions of the tests; no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/experiment_statistics.hpp"

namespace snakebot::report {

// The family-wise level a step's Holm-adjusted p is held against.
inline constexpr double kOrderingAlpha = 0.05;

// What the data say of one step "higher > lower" of the hypothesised ordering.
enum class StepVerdict : std::uint8_t {
  Higher,             // p (Holm) ≤ alpha and shift higher − lower > 0: the step holds
  NoDifferenceFound,  // p (Holm) > alpha (or a zero shift): the interval bounds the difference
  Lower,              // p (Holm) ≤ alpha and shift < 0: the reverse of the hypothesis
};
std::string_view verdict_name(StepVerdict v);  // "higher", "no difference found", "lower"

struct OrderingStep {
  std::string higher;  // hypothesised higher arm
  std::string lower;
  const PairTest* test = nullptr;  // the report's test of the pair (either order of a and b)
  ShiftEstimate shift;             // of higher − lower (the test's shift, negated if a = lower)
  double a12 = 0.5;                // of higher over lower
  StepVerdict verdict = StepVerdict::NoDifferenceFound;
};

// What the data say of the whole ordering on one metric.
enum class OrderingVerdict : std::uint8_t {
  Holds,         // every step Higher
  NotShown,      // no step Lower, at least one NoDifferenceFound
  Contradicted,  // at least one step Lower
};
std::string_view verdict_name(OrderingVerdict v);  // "holds", "not shown", "contradicted"

struct OrderingReading {
  PairMetric metric = PairMetric::BestOfRun;
  std::vector<OrderingStep> steps;  // adjacent pairs of the ordering, highest first
  OrderingVerdict verdict = OrderingVerdict::NotShown;
};

// The ordering (arm names, highest first, at least two) read on each metric among best-of-run and
// the robust value whose tests cover every adjacent pair of it; a metric missing a pair is left
// out. `tests` must outlive the result (steps point into it).
std::vector<OrderingReading> read_ordering(const std::vector<PairTest>& tests,
                                           const std::vector<std::string>& ordering,
                                           double alpha = kOrderingAlpha);

// "gt,seeding,canonical" (or "gt>seeding>canonical") into arm names, highest first. InputError
// if fewer than two names, an empty name or a name twice.
std::vector<std::string> parse_ordering(const std::string& text);

// Arm names, highest first, joined by `separator`: "," gives the form --ordering takes (and
// parse_ordering reads back), " > " the form headings show.
std::string ordering_text(const std::vector<std::string>& ordering, std::string_view separator);

}  // namespace snakebot::report
