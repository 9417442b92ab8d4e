// The paper's question read off the pairwise tests: each step's verdict from Holm's p and the
// shift's sign, a pair tested in either order, the ordering's verdict, and --ordering's text.
#include "report/paper_question.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/base/errors.hpp"

namespace snakebot::report {
namespace {

// A test of a − b on `metric` with the given Holm p and shift estimate [lower, upper].
void add_test(std::vector<PairTest>& tests, PairMetric metric, const std::string& a,
              const std::string& b, double p_holm, double shift, double lower, double upper,
              double a12) {
  PairTest& t = tests.emplace_back();
  t.metric = metric;
  t.a = a;
  t.b = b;
  t.n_a = t.n_b = 38;
  t.p_value = p_holm / 3;
  t.p_holm = p_holm;
  t.a12 = a12;
  t.shift.estimate = shift;
  t.shift.interval = ShiftInterval{lower, upper, 0.951, 12};
}

TEST(PaperQuestion, TheOrderingHoldsWhenEveryStepIsSignificantAndPositive) {
  std::vector<PairTest> tests;
  tests.reserve(8);
  add_test(tests, PairMetric::BestOfRun, "canonical", "seeding", 0.01, -12.0, -20.0, -4.0, 0.3);
  add_test(tests, PairMetric::BestOfRun, "seeding", "gt", 0.05, -6.0, -11.0, -1.0, 0.35);
  add_test(tests, PairMetric::BestOfRun, "canonical", "gt", 0.001, -18.0, -25.0, -9.0, 0.2);
  const std::vector<OrderingReading> r = read_ordering(tests, kPaperOrdering);
  ASSERT_EQ(r.size(), 1u);  // no robust tests: best-of-run only
  EXPECT_EQ(r[0].metric, PairMetric::BestOfRun);
  EXPECT_EQ(r[0].verdict, OrderingVerdict::Holds);
  ASSERT_EQ(r[0].steps.size(), 2u);
  // Tested as seeding − gt: read as gt − seeding, the interval negated and its ends swapped.
  const OrderingStep& top = r[0].steps[0];
  EXPECT_EQ(top.higher, "gt");
  EXPECT_EQ(top.lower, "seeding");
  EXPECT_EQ(top.test, &tests[1]);
  EXPECT_DOUBLE_EQ(top.shift.estimate, 6.0);
  ASSERT_TRUE(top.shift.interval.has_value());
  EXPECT_DOUBLE_EQ(top.shift.interval->lower, 1.0);
  EXPECT_DOUBLE_EQ(top.shift.interval->upper, 11.0);
  EXPECT_DOUBLE_EQ(top.a12, 0.65);
  EXPECT_EQ(top.verdict, StepVerdict::Higher);  // p (Holm) = alpha counts
  EXPECT_EQ(r[0].steps[1].higher, "seeding");
  EXPECT_EQ(r[0].steps[1].lower, "canonical");
  EXPECT_DOUBLE_EQ(r[0].steps[1].shift.estimate, 12.0);
}

TEST(PaperQuestion, AStepAboveAlphaLeavesTheOrderingNotShownAndAReverseContradictsIt) {
  std::vector<PairTest> tests;
  tests.reserve(8);
  add_test(tests, PairMetric::BestOfRun, "gt", "seeding", 0.2, 3.0, -5.0, 10.0, 0.55);
  add_test(tests, PairMetric::BestOfRun, "seeding", "canonical", 0.001, 15.0, 8.0, 22.0, 0.8);
  add_test(tests, PairMetric::Robust, "gt", "seeding", 0.01, -9.0, -15.0, -2.0, 0.3);
  add_test(tests, PairMetric::Robust, "seeding", "canonical", 0.3, 2.0, -3.0, 7.0, 0.55);
  // Another family: not a step of the ordering.
  add_test(tests, PairMetric::RobustAgainstSeed, "gt", "stage1", 0.001, 20.0, 10.0, 30.0, 0.9);
  const std::vector<OrderingReading> r = read_ordering(tests, kPaperOrdering);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].verdict, OrderingVerdict::NotShown);
  EXPECT_EQ(r[0].steps[0].verdict, StepVerdict::NoDifferenceFound);
  EXPECT_EQ(r[0].steps[1].verdict, StepVerdict::Higher);
  EXPECT_EQ(r[1].metric, PairMetric::Robust);
  EXPECT_EQ(r[1].verdict, OrderingVerdict::Contradicted);
  EXPECT_EQ(r[1].steps[0].verdict, StepVerdict::Lower);
  EXPECT_EQ(r[1].steps[1].verdict, StepVerdict::NoDifferenceFound);
}

TEST(PaperQuestion, AMetricWithoutATestOfEveryStepIsNotRead) {
  std::vector<PairTest> tests;
  tests.reserve(4);
  add_test(tests, PairMetric::BestOfRun, "gt", "seeding", 0.01, 3.0, 1.0, 10.0, 0.6);
  add_test(tests, PairMetric::Robust, "gt", "seeding", 0.01, 3.0, 1.0, 10.0, 0.6);
  add_test(tests, PairMetric::Robust, "seeding", "canonical", 0.01, 3.0, 1.0, 10.0, 0.6);
  const std::vector<OrderingReading> r = read_ordering(tests, kPaperOrdering);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].metric, PairMetric::Robust);
  EXPECT_EQ(r[0].verdict, OrderingVerdict::Holds);
  EXPECT_TRUE(read_ordering(tests, {"gt-literal", "seeding", "canonical"}).empty());
  // A zero shift is no difference, whatever p says; turned round it stays +0 (not −0, which
  // prints as "-0.0").
  tests[0].shift.estimate = 0.0;
  tests[0].shift.interval = ShiftInterval{-3.0, 0.0, 0.951, 12};
  const OrderingStep zero = read_ordering(tests, {"seeding", "gt"})[0].steps[0];
  EXPECT_EQ(zero.verdict, StepVerdict::NoDifferenceFound);
  EXPECT_FALSE(std::signbit(zero.shift.estimate));
  EXPECT_FALSE(std::signbit(zero.shift.interval->lower));
  EXPECT_DOUBLE_EQ(zero.shift.interval->upper, 3.0);
}

TEST(PaperQuestion, OrderingTextIsArmNamesHighestFirst) {
  EXPECT_EQ(parse_ordering("gt,seeding,canonical"), kPaperOrdering);
  EXPECT_EQ(parse_ordering("gt > seeding > canonical"), kPaperOrdering);
  EXPECT_EQ(parse_ordering("gt-literal,gt"), (std::vector<std::string>{"gt-literal", "gt"}));
  EXPECT_EQ(ordering_text(kPaperOrdering, ","), "gt,seeding,canonical");
  EXPECT_EQ(ordering_text(kPaperOrdering, " > "), "gt > seeding > canonical");
  EXPECT_EQ(parse_ordering(ordering_text(kPaperOrdering, " > ")), kPaperOrdering);
  for (const char* bad : {"gt", "", "gt,,canonical", "gt,seeding,gt", "gt>", " , "}) {
    try {
      parse_ordering(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--ordering"), std::string::npos) << what;
      EXPECT_NE(what.find("e.g. --ordering gt,seeding,canonical"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace snakebot::report
