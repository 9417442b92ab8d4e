#include "report/paper_question.hpp"

#include <algorithm>

#include "common/base/errors.hpp"
#include "report/report_options.hpp"

namespace snakebot::report {

namespace {

// −x, but 0 for 0 (unary minus gives −0, which the report would print as "-0.0").
double negated(double x) {
  return 0.0 - x;
}

// The shift of b − a from that of a − b: the estimate and the interval negated, the interval's
// ends swapped.
ShiftEstimate reversed(const ShiftEstimate& s) {
  ShiftEstimate r = s;
  r.estimate = negated(s.estimate);
  if (s.interval) {
    r.interval->lower = negated(s.interval->upper);
    r.interval->upper = negated(s.interval->lower);
  }
  return r;
}

StepVerdict step_verdict(double p_holm, double shift, double alpha) {
  if (p_holm > alpha || shift == 0.0) return StepVerdict::NoDifferenceFound;
  return shift > 0.0 ? StepVerdict::Higher : StepVerdict::Lower;
}

// The step "higher > lower" from the metric's test of that pair, if the report has one.
std::optional<OrderingStep> step_of(const std::vector<PairTest>& tests, PairMetric metric,
                                    const std::string& higher, const std::string& lower,
                                    double alpha) {
  for (const PairTest& t : tests) {
    if (t.metric != metric) continue;
    const bool forward = t.a == higher && t.b == lower;
    if (!forward && !(t.a == lower && t.b == higher)) continue;
    OrderingStep s;
    s.higher = higher;
    s.lower = lower;
    s.test = &t;
    s.shift = forward ? t.shift : reversed(t.shift);
    s.a12 = forward ? t.a12 : 1.0 - t.a12;
    s.verdict = step_verdict(t.p_holm, s.shift.estimate, alpha);
    return s;
  }
  return std::nullopt;
}

}  // namespace

std::string_view verdict_name(StepVerdict v) {
  switch (v) {
    case StepVerdict::Higher:
      return "higher";
    case StepVerdict::NoDifferenceFound:
      return "no difference found";
    case StepVerdict::Lower:
      return "lower";
  }
  return "";
}

std::string_view verdict_name(OrderingVerdict v) {
  switch (v) {
    case OrderingVerdict::Holds:
      return "holds";
    case OrderingVerdict::NotShown:
      return "not shown";
    case OrderingVerdict::Contradicted:
      return "contradicted";
  }
  return "";
}

std::vector<OrderingReading> read_ordering(const std::vector<PairTest>& tests,
                                           const std::vector<std::string>& ordering, double alpha) {
  if (ordering.size() < 2) throw InternalError("read_ordering: an ordering needs two arms");
  std::vector<OrderingReading> readings;
  for (const PairMetric metric : {PairMetric::BestOfRun, PairMetric::Robust}) {
    OrderingReading r;
    r.metric = metric;
    for (std::size_t i = 0; i + 1 < ordering.size(); ++i) {
      std::optional<OrderingStep> s = step_of(tests, metric, ordering[i], ordering[i + 1], alpha);
      if (!s) break;
      r.steps.push_back(std::move(*s));
    }
    if (r.steps.size() + 1 != ordering.size()) continue;
    const auto is = [&](StepVerdict v) {
      return [v](const OrderingStep& s) { return s.verdict == v; };
    };
    r.verdict = std::any_of(r.steps.begin(), r.steps.end(), is(StepVerdict::Lower))
                    ? OrderingVerdict::Contradicted
                : std::all_of(r.steps.begin(), r.steps.end(), is(StepVerdict::Higher))
                    ? OrderingVerdict::Holds
                    : OrderingVerdict::NotShown;
    readings.push_back(std::move(r));
  }
  return readings;
}

std::vector<std::string> parse_ordering(const std::string& text) {
  const auto fail = [&](const std::string& what) {
    throw InputError("--ordering \"" + excerpt(text) + "\": " + what +
                     "; give two or more arm names, highest first, e.g. "
                     "--ordering " +
                     ordering_text(kPaperOrdering, ","));
  };
  std::vector<std::string> names;
  std::string name;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != ',' && text[i] != '>') {
      name += text[i];
      continue;
    }
    const auto first = name.find_first_not_of(' ');
    name = first == std::string::npos ? ""
                                      : name.substr(first, name.find_last_not_of(' ') - first + 1);
    if (name.empty()) fail("an empty arm name");
    if (std::find(names.begin(), names.end(), name) != names.end())
      fail("arm \"" + excerpt(name) + "\" is named twice");
    names.push_back(name);
    name.clear();
  }
  if (names.size() < 2) fail("one arm is no ordering");
  return names;
}

std::string ordering_text(const std::vector<std::string>& ordering, std::string_view separator) {
  std::string s;
  for (std::size_t i = 0; i < ordering.size(); ++i) {
    if (i > 0) s += separator;
    s += ordering[i];
  }
  return s;
}

}  // namespace snakebot::report
